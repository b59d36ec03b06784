#include "io/nifti/NiftiVoxels.h"

#include "io/InputError.h"
#include "io/nifti/GzipStream.h"
#include "io/TrailingData.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <limits>
#include <type_traits>

namespace phasecast::io {

namespace {

// Where the voxel bytes come from: the file itself, or its gzip stream. Reads exactly what is
// asked or says how much there was.
class VoxelSource {
public:
    VoxelSource(const std::filesystem::path& file, bool compressed) : file_(file), plain_(nullptr, &std::fclose) {
        if (compressed) {
            gzip_.emplace(file);
        } else {
            plain_.reset(std::fopen(file.string().c_str(), "rb"));
            if (!plain_) throw InputError(file, "", "cannot open");
        }
    }
    std::size_t read(void* dst, std::size_t size) {
        if (gzip_) return gzip_->read(dst, size);
        const std::size_t n = std::fread(dst, 1, size, plain_.get());
        if (n < size && std::ferror(plain_.get())) throw InputError(file_, "", "cannot read the file");
        return n;
    }
    // What is left after the data, counted up to `limit`.
    std::uint64_t rest(std::uint64_t limit) {
        if (gzip_) return gzip_->skip(limit);
        std::error_code ec;
        const std::uint64_t size = std::filesystem::file_size(file_, ec);
        const long at = std::ftell(plain_.get());
        return ec || at < 0 || size <= std::uint64_t(at) ? 0 : size - std::uint64_t(at);
    }
    bool compressed() const { return gzip_.has_value(); }

private:
    std::filesystem::path file_;
    std::optional<GzipStream> gzip_;
    std::unique_ptr<FILE, int (*)(FILE*)> plain_;
};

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

// One frame of stored samples into kept ones: 16-bit byte-swapped, wide types to float32.
void convertFrame(const NiftiHeaderSummary& h, const unsigned char* s, unsigned char* d, std::size_t voxels) {
    const std::size_t storedBytesPerVoxel = std::size_t(h.bitpix / 8);
    const bool wide = h.datatype == 8 || h.datatype == 768 || h.datatype == 1024 || h.datatype == 1280 || h.datatype == 16 || h.datatype == 64;
    if (!wide) {  // byte-swapped 16-bit samples (a colour type is bytes: never swapped)
        for (std::size_t i = 0; i < voxels * storedBytesPerVoxel; i += 2) {
            d[i] = s[i + 1];
            d[i + 1] = s[i];
        }
        return;
    }
    for (std::size_t i = 0; i < voxels; ++i) {
        const unsigned char* p = s + i * storedBytesPerVoxel;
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

}  // namespace

void readNiftiFrames(const std::filesystem::path& file, const NiftiVoxels& v, const NiftiFrameSink& sink, const Progress& progress,
                     std::vector<std::string>* notes, const fusion::FrameBufferSource& buffers) {
    const NiftiHeaderSummary& h = v.header;
    const std::size_t voxelsPerFrame = std::size_t(v.dims.x) * v.dims.y * v.dims.z;
    const std::size_t storedBytesPerVoxel = std::size_t(h.bitpix / 8);
    const std::size_t storedFrameBytes = voxelsPerFrame * storedBytesPerVoxel;
    // What each stored sample becomes: stored bytes kept as they are unless they must be swapped
    // or widened, in which case one frame of stored bytes is read first and converted.
    const bool wide = h.datatype == 8 || h.datatype == 768 || h.datatype == 1024 || h.datatype == 1280 || h.datatype == 16 || h.datatype == 64;
    const std::size_t keptBytesPerSample = wide ? 4 : storedBytesPerVoxel / std::size_t(v.components);
    const std::size_t keptFrameBytes = voxelsPerFrame * std::size_t(v.components) * keptBytesPerSample;
    const bool asStored = !wide && !(h.swapped && keptBytesPerSample > 1);

    VoxelSource source(file, h.compressed);
    const auto shortData = [&] {
        if (source.compressed()) return InputError(file, "data", "the gzip stream ends early or is corrupt");
        return InputError(file, "dim", "the file is shorter than its header's dimensions need");
    };
    // The header and its extensions, up to vox_offset.
    {
        std::vector<unsigned char> head(std::size_t(h.voxOffset));
        if (source.read(head.data(), head.size()) != head.size()) throw shortData();
    }
    if (progress) progress(0.05, source.compressed() ? "decompressing" : "reading voxels");
    std::vector<unsigned char> stored(asStored ? 0 : storedFrameBytes);
    for (int f = 0; f < v.frames; ++f) {
        // Every byte of the buffer is written below (read whole, or converted whole).
        std::shared_ptr<std::vector<std::byte>> data = buffers ? buffers(keptFrameBytes) : nullptr;
        if (!data || data->size() != keptFrameBytes) data = std::make_shared<std::vector<std::byte>>(keptFrameBytes);
        auto* dst = reinterpret_cast<unsigned char*>(data->data());
        unsigned char* into = asStored ? dst : stored.data();
        if (source.read(into, storedFrameBytes) != storedFrameBytes) throw shortData();
        if (!asStored) convertFrame(h, stored.data(), dst, voxelsPerFrame);
        sink(std::size_t(f), std::move(data));
        if (progress) progress(0.05 + 0.95 * double(f + 1) / v.frames, source.compressed() ? "decompressing" : "reading voxels");
    }
    // Counted, not kept, and only so far: a long tail is "more bytes".
    const std::uint64_t extra = source.rest(64u << 20);
    noteTrailingData(notes, extra, !source.compressed() || extra < (64u << 20));
    if (progress) progress(1.0, "read");
}

std::vector<fusion::FrameData> readNiftiFrames(const std::filesystem::path& file, const NiftiVoxels& v, const Progress& progress,
                                               std::vector<std::string>* notes) {
    std::vector<fusion::FrameData> frames(std::size_t(v.frames));
    readNiftiFrames(file, v, [&](std::size_t k, fusion::FrameData d) { frames[k] = std::move(d); }, progress, notes);
    return frames;
}

}  // namespace phasecast::io
