#include "io/nifti/NiftiVoxels.h"

#include "io/InputError.h"
#include "io/TrailingData.h"

#include <libdeflate.h>
#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <optional>
#include <limits>
#include <thread>
#include <type_traits>

namespace phasecast::io {

namespace {

// Whole file into memory with one read.
std::vector<unsigned char> slurp(const std::filesystem::path& file) {
    std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(file.string().c_str(), "rb"), &std::fclose);
    if (!f) throw InputError(file, "", "cannot open");
    std::error_code ec;
    const auto size = std::filesystem::file_size(file, ec);
    std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
    if (!bytes.empty() && std::fread(bytes.data(), 1, bytes.size(), f.get()) != bytes.size())
        throw InputError(file, "", "cannot read the file");
    return bytes;
}

// The uncompressed stream (header + voxels) of a .nii.gz: its first `needed` bytes, and how
// many more it holds (`extra`; `extraKnown` false when only "some" is known).
struct Inflated {
    std::vector<unsigned char> bytes;
    std::uint64_t extra = 0;
    bool extraKnown = true;
};

// One gzip member whose trailer vouches for the size: libdeflate, whole-buffer. Empty when the
// file is not that (several members, trailing bytes, a trailer that lies): stream it instead.
std::optional<Inflated> inflateSingleMember(const std::filesystem::path& file, const std::vector<unsigned char>& packed,
                                            std::uint64_t needed) {
    if (packed.size() < 18 || needed >= (1ull << 32)) return std::nullopt;
    const std::uint32_t isize = std::uint32_t(packed[packed.size() - 4]) | std::uint32_t(packed[packed.size() - 3]) << 8 |
                                std::uint32_t(packed[packed.size() - 2]) << 16 | std::uint32_t(packed[packed.size() - 1]) << 24;
    // Only the last member's size when there are several; never allocate on a trailer's word
    // beyond what the header needs plus a little.
    if (isize < needed) return std::nullopt;
    Inflated out;
    out.bytes.resize(std::min<std::uint64_t>(isize, needed + (1u << 20)));
    std::unique_ptr<libdeflate_decompressor, void (*)(libdeflate_decompressor*)> d(libdeflate_alloc_decompressor(),
                                                                               &libdeflate_free_decompressor);
    std::size_t inUsed = 0, outUsed = 0;
    const libdeflate_result r = libdeflate_gzip_decompress_ex(d.get(), packed.data(), packed.size(), out.bytes.data(),
                                                              out.bytes.size(), &inUsed, &outUsed);
    if (r == LIBDEFLATE_BAD_DATA) throw InputError(file, "data", "the gzip stream is corrupt or cut short");
    if (r != LIBDEFLATE_SUCCESS || inUsed != packed.size() || outUsed < needed) return std::nullopt;
    out.extra = outUsed - needed;
    out.bytes.resize(needed);
    return out;
}

// Any gzip file, streamed through zlib (which reads concatenated members as one stream). The
// buffer grows with the data actually inflated, so a header that lies costs no more memory
// than the stream holds.
Inflated inflateStreaming(const std::filesystem::path& file, std::uint64_t needed) {
    std::unique_ptr<gzFile_s, int (*)(gzFile)> gz(gzopen(file.string().c_str(), "rb"), &gzclose);
    if (!gz) throw InputError(file, "", "cannot open");
    Inflated out;
    std::uint64_t done = 0;
    while (done < needed) {
        const std::uint64_t chunk = std::min<std::uint64_t>(needed - done, 64u << 20);
        if (out.bytes.capacity() < done + chunk)
            out.bytes.reserve(std::size_t(std::min<std::uint64_t>(needed, std::max<std::uint64_t>(2 * out.bytes.capacity(), done + chunk))));
        out.bytes.resize(std::size_t(done + chunk));
        const int n = gzread(gz.get(), out.bytes.data() + done, unsigned(chunk));
        if (n <= 0) break;
        done += std::uint64_t(n);
    }
    int err = 0;
    const char* message = gzerror(gz.get(), &err);
    if (done < needed)
        throw InputError(file, "data", std::string("the gzip stream ends early or is corrupt") +
                                           (err < 0 && message ? std::string(" (") + message + ")" : ""));
    // Counted, not kept, and only so far: a long tail is "more bytes".
    unsigned char probe[1 << 16];
    for (int n; out.extra < (64u << 20) && (n = gzread(gz.get(), probe, sizeof probe)) > 0;) out.extra += std::uint64_t(n);
    out.extraKnown = out.extra < (64u << 20);
    return out;
}

template <typename T> T swapBytes(T v) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    std::reverse(b, b + sizeof(T));
    std::memcpy(&v, b, sizeof(T));
    return v;
}

template <typename T> float wideToFloat(const unsigned char* p, bool swap) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    if (swap) v = swapBytes(v);
    if constexpr (std::is_same_v<T, double>) {
        // Clamped as MetaImage's and NRRD's are: a double beyond float's range would be undefined
        // behaviour to convert.
        if (v != v) return std::numeric_limits<float>::quiet_NaN();
        return float(std::clamp(v, -double(std::numeric_limits<float>::max()), double(std::numeric_limits<float>::max())));
    }
    return float(v);
}

}  // namespace

std::vector<fusion::FrameData> readNiftiFrames(const std::filesystem::path& file, const NiftiVoxels& v, const Progress& progress,
                                               std::vector<std::string>* notes) {
    const NiftiHeaderSummary& h = v.header;
    const std::size_t voxelsPerFrame = std::size_t(v.dims.x) * v.dims.y * v.dims.z;
    const std::size_t storedBytesPerVoxel = std::size_t(h.bitpix / 8);
    const std::size_t storedFrameBytes = voxelsPerFrame * storedBytesPerVoxel;
    const std::size_t offset = std::size_t(h.voxOffset);
    const std::uint64_t needed = offset + std::uint64_t(storedFrameBytes) * std::uint64_t(v.frames);

    std::vector<unsigned char> stream;
    if (h.compressed) {
        if (progress) progress(0.05, "decompressing");
        std::vector<unsigned char> packed = slurp(file);
        std::optional<Inflated> inflated = inflateSingleMember(file, packed, needed);
        packed = {};
        if (!inflated) inflated = inflateStreaming(file, needed);
        noteTrailingData(notes, inflated->extra, inflated->extraKnown);
        stream = std::move(inflated->bytes);
    } else {
        if (progress) progress(0.05, "reading voxels");
        stream = slurp(file);
        if (stream.size() < needed) throw InputError(file, "dim", "the file is shorter than its header's dimensions need");
        noteTrailingData(notes, stream.size() - needed);
    }
    if (progress) progress(0.6, "splitting frames");

    // What each stored sample becomes.
    const bool wide = h.datatype == 8 || h.datatype == 768 || h.datatype == 1024 || h.datatype == 1280 || h.datatype == 16 || h.datatype == 64;
    const std::size_t keptBytesPerSample = wide ? 4 : storedBytesPerVoxel / std::size_t(v.components);
    const std::size_t keptFrameBytes = voxelsPerFrame * std::size_t(v.components) * keptBytesPerSample;
    const std::size_t sliceVoxels = std::size_t(v.dims.x) * v.dims.y;

    std::vector<fusion::FrameData> frames(std::size_t(v.frames));
    const auto makeFrame = [&](int f) {
        // Allocated by the worker (page faults in parallel); running out of memory is caught
        // below and rethrown to the caller, never a std::terminate inside a thread.
        auto data = std::make_shared<std::vector<std::byte>>(keptFrameBytes);
        const unsigned char* src = stream.data() + offset + std::size_t(f) * storedFrameBytes;
        auto* dst = reinterpret_cast<unsigned char*>(data->data());
        for (int z = 0; z < v.dims.z; ++z) {
            const unsigned char* s = src + std::size_t(z) * sliceVoxels * storedBytesPerVoxel;
            unsigned char* d = dst + std::size_t(z) * sliceVoxels * v.components * keptBytesPerSample;
            if (!wide && !(h.swapped && keptBytesPerSample > 1)) {
                std::memcpy(d, s, sliceVoxels * storedBytesPerVoxel);
                continue;
            }
            for (std::size_t i = 0; i < sliceVoxels; ++i) {
                const unsigned char* p = s + i * storedBytesPerVoxel;
                if (!wide) {  // byte-swapped 16-bit
                    d[2 * i] = p[1];
                    d[2 * i + 1] = p[0];
                    continue;
                }
                float value = 0.0f;
                switch (h.datatype) {
                case 8: value = wideToFloat<std::int32_t>(p, h.swapped); break;
                case 768: value = wideToFloat<std::uint32_t>(p, h.swapped); break;
                case 1024: value = wideToFloat<std::int64_t>(p, h.swapped); break;
                case 1280: value = wideToFloat<std::uint64_t>(p, h.swapped); break;
                case 16: value = wideToFloat<float>(p, h.swapped); break;
                case 64: value = wideToFloat<double>(p, h.swapped); break;
                }
                std::memcpy(d + 4 * i, &value, 4);
            }
        }
        frames[std::size_t(f)] = data;
    };
    const int threads = int(std::max(1u, std::min(8u, std::thread::hardware_concurrency())));
    std::vector<std::exception_ptr> failures(static_cast<std::size_t>(threads));
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            try {
                for (int f = t; f < v.frames; f += threads) makeFrame(f);
            } catch (...) {
                failures[std::size_t(t)] = std::current_exception();
            }
        });
    for (auto& th : pool) th.join();
    for (const auto& failure : failures)
        if (failure) std::rethrow_exception(failure);
    if (progress) progress(1.0, "read");
    return frames;
}

}  // namespace phasecast::io
