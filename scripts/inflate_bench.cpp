// Gzip inflate of one .nii.gz, four ways, for docs/PERFORMANCE.md: libdeflate whole-buffer (the
// file read into memory, inflated into one output buffer), ISA-L streaming (1 MiB reads,
// inflated into one fresh output buffer chunk by chunk, as io/nifti/NiftiVoxels does into new
// frames), ISA-L streaming into two reused 32 MiB buffers (as it does into frames given back by
// apps/ProgressiveLoad) and zlib streaming (gzread). Prints seconds and MB/s of output for each,
// best of `repeats`.
// Build: g++ -O2 -std=c++20 scripts/inflate_bench.cpp -o /tmp/inflate_bench -ldeflate -lisal -lz
// Run:   /tmp/inflate_bench FILE.nii.gz [repeats] [way]   (way: a prefix of a name below, e.g.
//        "ISA-L igzip" alone right after dropping the page cache, for a cold figure)
#include <isa-l/igzip_lib.h>
#include <libdeflate.h>
#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
// CPU time of this process: on a shared machine, what the inflate itself cost.
double cpu() {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

std::vector<unsigned char> slurp(const char* path) {
    FILE* f = std::fopen(path, "rb");
    std::fseek(f, 0, SEEK_END);
    std::vector<unsigned char> b(std::size_t(std::ftell(f)));
    std::fseek(f, 0, SEEK_SET);
    if (std::fread(b.data(), 1, b.size(), f) != b.size()) std::abort();
    std::fclose(f);
    return b;
}

std::size_t isize(const std::vector<unsigned char>& p) {
    const std::size_t n = p.size();
    return std::size_t(p[n - 4]) | std::size_t(p[n - 3]) << 8 | std::size_t(p[n - 2]) << 16 | std::size_t(p[n - 1]) << 24;
}

double libdeflateWhole(const char* path, std::size_t& out) {
    const double t0 = now();
    std::vector<unsigned char> packed = slurp(path);
    std::vector<unsigned char> bytes(isize(packed));
    libdeflate_decompressor* d = libdeflate_alloc_decompressor();
    std::size_t got = 0;
    if (libdeflate_gzip_decompress(d, packed.data(), packed.size(), bytes.data(), bytes.size(), &got) != LIBDEFLATE_SUCCESS) std::abort();
    libdeflate_free_decompressor(d);
    out = got;
    return now() - t0;
}

// The next read of the compressed file into `in` for the inflate; false at its end.
bool refill(inflate_state& s, std::vector<unsigned char>& in, FILE* f) {
    const std::size_t n = std::fread(in.data(), 1, in.size(), f);
    s.next_in = in.data();
    s.avail_in = unsigned(n);
    return n > 0;
}

double isalStreaming(const char* path, std::size_t& out) {
    const double t0 = now();
    FILE* f = std::fopen(path, "rb");
    std::fseek(f, 0, SEEK_END);
    const long packedSize = std::ftell(f);
    std::fseek(f, 0, SEEK_SET);
    std::vector<unsigned char> in(1u << 20);
    std::vector<unsigned char> tail(8);
    std::fseek(f, packedSize - 4, SEEK_SET);
    if (std::fread(tail.data(), 1, 4, f) != 4) std::abort();
    std::fseek(f, 0, SEEK_SET);
    const std::size_t size = std::size_t(tail[0]) | std::size_t(tail[1]) << 8 | std::size_t(tail[2]) << 16 | std::size_t(tail[3]) << 24;
    std::vector<unsigned char> bytes(size);
    inflate_state s;
    isal_inflate_init(&s);
    s.crc_flag = ISAL_GZIP;
    s.next_out = bytes.data();
    s.avail_out = unsigned(bytes.size());
    while (s.block_state != ISAL_BLOCK_FINISH) {
        if (s.avail_in == 0 && !refill(s, in, f)) break;
        if (isal_inflate(&s) != ISAL_DECOMP_OK) std::abort();
    }
    std::fclose(f);
    out = s.total_out;
    return now() - t0;
}

// The same inflate into two 32 MiB buffers used in turn (a 256^3 int16 frame each), faulted in
// before the clock starts: what apps/ProgressiveLoad does once frames are given back for reuse,
// so the inflate without the first touch of fresh pages.
double isalStreamingReused(const char* path, std::size_t& out) {
    constexpr std::size_t Chunk = 32u << 20;
    static std::vector<unsigned char> buffers(2 * Chunk, 1);
    const double t0 = now();
    FILE* f = std::fopen(path, "rb");
    std::vector<unsigned char> in(1u << 20);
    inflate_state s;
    isal_inflate_init(&s);
    s.crc_flag = ISAL_GZIP;
    std::size_t total = 0, turn = 0;
    s.next_out = buffers.data();
    s.avail_out = unsigned(Chunk);
    while (s.block_state != ISAL_BLOCK_FINISH) {
        if (s.avail_out == 0) {
            total += Chunk;
            turn ^= 1;
            s.next_out = buffers.data() + turn * Chunk;
            s.avail_out = unsigned(Chunk);
        }
        if (s.avail_in == 0 && !refill(s, in, f)) break;
        if (isal_inflate(&s) != ISAL_DECOMP_OK) std::abort();
    }
    std::fclose(f);
    out = total + (Chunk - s.avail_out);
    return now() - t0;
}

double zlibStreaming(const char* path, std::size_t& out) {
    const double t0 = now();
    std::vector<unsigned char> tail(4);
    FILE* f = std::fopen(path, "rb");
    std::fseek(f, -4, SEEK_END);
    if (std::fread(tail.data(), 1, 4, f) != 4) std::abort();
    std::fclose(f);
    gzFile g = gzopen(path, "rb");
    gzbuffer(g, 1u << 20);
    std::vector<unsigned char> bytes(isize(tail) + 1);
    std::size_t done = 0;
    for (int n; (n = gzread(g, bytes.data() + done, unsigned(std::min<std::size_t>(64u << 20, bytes.size() - done)))) > 0;) done += std::size_t(n);
    gzclose(g);
    out = done;
    return now() - t0;
}
}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) return 2;
    const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
    struct Way { const char* name; double (*run)(const char*, std::size_t&); };
    for (const Way& w : {Way{"libdeflate, whole buffer", libdeflateWhole}, Way{"ISA-L igzip, streaming", isalStreaming},
                         Way{"ISA-L, 2 reused buffers", isalStreamingReused}, Way{"zlib gzread, streaming", zlibStreaming}}) {
        if (argc > 3 && std::string(w.name).rfind(argv[3], 0) != 0) continue;
        double best = 1e9, bestCpu = 1e9;
        std::size_t out = 0;
        for (int r = 0; r < repeats; ++r) {
            const double c0 = cpu();
            best = std::min(best, w.run(argv[1], out));
            bestCpu = std::min(bestCpu, cpu() - c0);
        }
        std::printf("%-28s wall %.3f s (%.0f MB/s of output), CPU %.3f s (%.0f MB/s), %zu bytes\n", w.name, best, out / best / 1e6,
                    bestCpu, out / bestCpu / 1e6, out);
    }
}
