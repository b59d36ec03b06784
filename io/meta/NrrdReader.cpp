#include "io/meta/NrrdReader.h"

#include "io/GridGeometry.h"
#include "io/InputError.h"
#include "io/InputFiles.h"
#include "io/meta/NrrdFrameTimes.h"
#include "io/meta/SequenceTimestamps.h"
#include "io/TextFields.h"

#include <cstring>

namespace phasecast::io {

namespace {
// The rescale a phasecast export writes beside samples kept in their type (SequenceExport.h):
// physical = raw * slope + intercept.
void applyNrrdRescale(const NrrdHeader& h, fusion::VolumeSequence& seq, const std::filesystem::path& file) {
    if (const std::string* slope = h.keyValue(NrrdRescaleSlopeKey)) {
        seq.rescaleSlope = parseNumber(*slope, file, NrrdRescaleSlopeKey);
        if (seq.rescaleSlope == 0.0) throw InputError(file, NrrdRescaleSlopeKey, "expected a slope other than 0");
    }
    if (const std::string* intercept = h.keyValue(NrrdRescaleInterceptKey))
        seq.rescaleIntercept = parseNumber(*intercept, file, NrrdRescaleInterceptKey);
}
}  // namespace

using namespace fusion;

VolumeSequence readNrrd(const std::filesystem::path& file, const Progress& progress, NrrdHeader* headerOut) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) throw InputError(file, "", "no such file");
    const NrrdHeader h = readNrrdHeader(file);
    const NrrdLayout L = decodeNrrdHeader(h, file);

    PayloadSource src;
    src.compression = L.compression;
    if (L.dataFile.empty()) {
        src.file = file;
        src.offset = h.dataOffset;
    } else {
        src.file = resolveDetachedData(file, L.dataFile, "data file");
    }
    if (L.byteSkip > 0) src.offset += std::uint64_t(L.byteSkip);
    if (L.byteSkip == -1) {  // the data is the last dataBytes of the file
        const auto size = std::filesystem::file_size(src.file, ec);
        if (!ec && size >= L.dataBytes) src.offset = size - L.dataBytes;
    }
    if (progress) progress(0.0, "reading NRRD data");
    std::vector<std::string> notes;
    const std::vector<std::byte> data = toSceneSamples(readPayload(src, L.dataBytes, file, "sizes", &notes), L.type, L.bigEndian);

    ivec3 dims(1, 1, 1);
    for (std::size_t i = 0; i < L.spatialAxes.size(); ++i) dims[int(i)] = int(L.sizes[std::size_t(L.spatialAxes[i])]);
    VolumeSequence seq;
    seq.readReport.notes = std::move(notes);
    seq.geometry = gridGeometry(dims, L.axisSteps, L.origin, file, "space directions");
    seq.scalarType = sceneTypeOf(L.type);
    seq.components = L.componentAxis >= 0 ? int(L.sizes[std::size_t(L.componentAxis)]) : 1;
    const std::size_t frames = L.frameAxis >= 0 ? std::size_t(L.sizes[std::size_t(L.frameAxis)]) : 1;

    // Gather each frame into x-fastest order with interleaved components, whatever the
    // order of the axes in the file.
    const std::size_t bps = bytesPerScalar(seq.scalarType);
    std::vector<std::size_t> stride(L.sizes.size());
    std::size_t s = 1;
    for (std::size_t a = 0; a < L.sizes.size(); ++a) {
        stride[a] = s;
        s *= std::size_t(L.sizes[a]);
    }
    const std::size_t sx = stride[std::size_t(L.spatialAxes[0])], sy = stride[std::size_t(L.spatialAxes[1])];
    const std::size_t sz = L.spatialAxes.size() > 2 ? stride[std::size_t(L.spatialAxes[2])] : 0;
    const std::size_t sc = L.componentAxis >= 0 ? stride[std::size_t(L.componentAxis)] : 0;
    const std::size_t sf = L.frameAxis >= 0 ? stride[std::size_t(L.frameAxis)] : 0;
    const int comps = seq.components;
    const bool contiguous = sx == std::size_t(comps) && (comps == 1 || sc == 1) &&
                            sy == sx * std::size_t(dims.x) && (dims.z == 1 || sz == sy * std::size_t(dims.y)) &&
                            (frames == 1 || sf == sy * std::size_t(dims.y) * std::size_t(dims.z));
    const std::size_t frameSamples = std::size_t(dims.x) * std::size_t(dims.y) * std::size_t(dims.z) * std::size_t(comps);
    for (std::size_t f = 0; f < frames; ++f) {
        auto out = std::make_shared<std::vector<std::byte>>(frameSamples * bps);
        if (contiguous) {
            std::memcpy(out->data(), data.data() + f * frameSamples * bps, frameSamples * bps);
        } else {
            std::byte* dst = out->data();
            for (int z = 0; z < dims.z; ++z)
                for (int y = 0; y < dims.y; ++y)
                    for (int x = 0; x < dims.x; ++x)
                        for (int c = 0; c < comps; ++c) {
                            const std::size_t si = f * sf + std::size_t(z) * sz + std::size_t(y) * sy + std::size_t(x) * sx + std::size_t(c) * sc;
                            std::memcpy(dst, data.data() + si * bps, bps);
                            dst += bps;
                        }
        }
        seq.frames.push_back(std::move(out));
        if (progress) progress(double(f + 1) / double(frames), "splitting frames");
    }
    seq.setEvenPhases();
    applyNrrdRescale(h, seq, file);
    applyNrrdFrameTimes(h, L, seq, file);
    if (L.frameAxis >= 0) applySequenceTimestamps(seq, sequenceTimestamps(h.keyValues, frames, file));  // PLUS's NRRD
    seq.readReport.path = std::string("NRRD (") + (L.compression == Compression::None ? "raw" : "gzip") +
                          (L.dataFile.empty() ? "" : ", detached") + ")" +
                          (L.frameAxis >= 0 ? ", frames on axis " + std::to_string(L.frameAxis) + " (" +
                                                  (L.kinds[std::size_t(L.frameAxis)].empty() ? "no kind" : L.kinds[std::size_t(L.frameAxis)]) + ")"
                                            : "");
    // The measurement frame orients vector and tensor values; phasecast holds scalars (and
    // colour), whose values do not turn with it.
    if (h.field("measurement frame")) seq.readReport.notes.push_back("measurement frame ignored (scalar data)");
    validateRead(seq, file);
    if (headerOut) *headerOut = h;
    return seq;
}

}  // namespace phasecast::io
