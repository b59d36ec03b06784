// The sanitizer options of the ASan + UBSan build (-DPHASECAST_SANITIZE=ON; scripts/sanitize.sh
// builds it in build-asan/ and runs the whole suite in it), in one place. cmake/Sanitizers.cmake
// compiles this file into every executable of that build, so that the tests, the phasecast
// binary they start and a run by hand all behave alike. ASAN_OPTIONS, LSAN_OPTIONS and
// UBSAN_OPTIONS in the environment still override any of these, option by option.
//
// PHASECAST_LSAN_SUPPRESSIONS is the absolute path of cmake/sanitizers/lsan.supp (set by CMake).

#define PHASECAST_SANITIZER_HOOK extern "C" __attribute__((visibility("default"), used))

// detect_leaks=1                 LeakSanitizer at exit in every process (the default on x86-64
//                                Linux; said here because the suite relies on it).
// check_initialization_order=1   a global initialised from another file's not yet initialised
//                                global is an error (cheap; our code has such globals).
// max_allocation_size_mb=4096    with allocator_may_return_null=0 (the default), one request
//                                over 4 GiB is reported as an error: the tests' inputs are small,
//                                and a giant allocation from a bad header must be refused first.
// verify_asan_link_order=0       the fault tests start phasecast with LD_PRELOAD of their
//                                write-failure shim (tests/apps/WriteFailureShim.c), which puts
//                                the shim before gcc's shared ASan runtime in the library list
//                                (clang links the runtime statically: no effect there); the shim
//                                only wraps the write and sync calls, passing on to the next definition,
//                                so the order does not matter for what ASan checks.
// intercept_tls_get_addr=0       do not track the dynamic TLS blocks of dlopen()ed libraries:
//                                with this glibc (2.36) and LLVM 14's runtime, LeakSanitizer's
//                                thread scan at exit reads a stale block range (of Mesa's driver
//                                threads) and dies ("Tracer caught signal 11 ... DTLS"), a
//                                fatal error of the tool in about one run in two of a batch
//                                worker rendering a 2x2 layout. Those blocks are still reached
//                                through glibc's own heap-allocated thread vectors.
PHASECAST_SANITIZER_HOOK const char* __asan_default_options() {
    return "detect_leaks=1:check_initialization_order=1:max_allocation_size_mb=4096:verify_asan_link_order=0:"
           "intercept_tls_get_addr=0";
}

// suppressions=...               leaks of system libraries (Mesa, LLVM, X11, fontconfig, ...)
//                                that we cannot fix, each named there by library, never our own
//                                code; print_suppressions=0 keeps the matched list out of the
//                                tests' output.
PHASECAST_SANITIZER_HOOK const char* __lsan_default_options() {
    return "suppressions=" PHASECAST_LSAN_SUPPRESSIONS ":print_suppressions=0";
}

// print_stacktrace=1             where the undefined behaviour happened, not only the line.
// halt_on_error=1                stop at the first report (the build also passes
//                                -fno-sanitize-recover=undefined): UB in our code fails the test.
PHASECAST_SANITIZER_HOOK const char* __ubsan_default_options() { return "print_stacktrace=1:halt_on_error=1"; }

// Libraries stay loaded until exit in this build (cmake/Sanitizers.cmake exports this symbol, so
// that it takes the place of libc's for every library). LeakSanitizer looks for leaks at exit:
// memory that a library unloaded before then (Mesa's EGL unloads its GL driver) still pointed
// to from its globals is reported as leaked, from frames in an "<unknown module>" that no
// suppression by library can name. With the library still mapped, its globals are scanned as
// the roots they are, and a real leak in it is reported with its library's name.
PHASECAST_SANITIZER_HOOK int dlclose(void*) { return 0; }

// Mesa's on-disk shader cache is off in this build (unless MESA_SHADER_CACHE_DISABLE is set
// already). Mesa writes a new cache entry on a queue thread of its own; when a process exits
// with that write still in flight, LeakSanitizer reports the queued entry as a direct leak of
// swrast_dri.so (about 27 kB), so the result depended on whether an earlier run had filled
// ~/.cache/mesa_shader_cache: a new machine was red, a used one green (issue 25). Turning the
// cache off removes the race at its source, where a suppression of swrast_dri.so would hide
// every other leak report from Mesa's stacks too. tests/sanitize checks that a leak in our code
// is still reported and that GL work from an empty HOME is clean. This runs before main, before
// any GL library reads its environment (EGL loads the driver when a display is initialised).
#include <cstdlib>
__attribute__((constructor)) static void phasecastDisableMesaDiskCache() {
    setenv("MESA_SHADER_CACHE_DISABLE", "true", /*overwrite=*/0);
}
