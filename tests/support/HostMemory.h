// Host memory of the test process for the soak tests: the resident size (/proc/self/statm) and
// the live heap (glibc's count, or the ASan allocator's in a sanitized build). Under ASan the
// resident size also holds the quarantine of freed blocks, which fills over a long run by
// design, so there the live heap is what stays flat when nothing leaks (LSan checks at exit).
#pragma once

#include <cstddef>
#include <fstream>

#include <malloc.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#define PHASECAST_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PHASECAST_TEST_ASAN 1
#endif
#endif
#ifdef PHASECAST_TEST_ASAN
#include <sanitizer/allocator_interface.h>
#endif

namespace phasecast::test {

#ifdef PHASECAST_TEST_ASAN
inline constexpr bool AddressSanitized = true;
#else
inline constexpr bool AddressSanitized = false;
#endif

inline std::size_t residentBytes() {
    std::ifstream statm("/proc/self/statm");
    std::size_t size = 0, resident = 0;
    statm >> size >> resident;
    return resident * std::size_t(::sysconf(_SC_PAGESIZE));
}

inline std::size_t liveHeapBytes() {
#ifdef PHASECAST_TEST_ASAN
    return __sanitizer_get_current_allocated_bytes();
#else
    const struct mallinfo2 m = ::mallinfo2();
    return m.uordblks + m.hblkhd;
#endif
}

}  // namespace phasecast::test
