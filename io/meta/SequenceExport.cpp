#include "io/meta/SequenceExport.h"

#include "io/InputError.h"
#include "io/meta/NrrdHeader.h"

#include <libdeflate.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>

namespace phasecast::io {

using namespace fusion;

namespace {

std::string num(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

// The samples as they will be written: as stored, or float32 physical values when rescaled.
struct Samples {
    ScalarType type;
    std::vector<std::vector<std::byte>> frames;  // only filled when converted
    const std::vector<std::byte>& frame(const VolumeSequence& s, std::size_t f) const { return frames.empty() ? *s.frames[f] : frames[f]; }
};

Samples samplesOf(const VolumeSequence& s) {
    Samples out{s.scalarType, {}};
    if (s.rescaleSlope == 1.0 && s.rescaleIntercept == 0.0) return out;
    out.type = ScalarType::Float32;
    const std::size_t n = s.geometry.voxelCount() * std::size_t(s.components);
    for (std::size_t f = 0; f < s.frameCount(); ++f) {
        std::vector<std::byte> data(n * 4);
        for (std::size_t i = 0; i < n; ++i) {
            const float v = float(s.value(f, i / std::size_t(s.components), int(i % std::size_t(s.components))));
            std::memcpy(data.data() + 4 * i, &v, 4);
        }
        out.frames.push_back(std::move(data));
    }
    return out;
}

const char* nrrdType(ScalarType t) {
    switch (t) {
    case ScalarType::UInt8: return "uchar";
    case ScalarType::Int8: return "signed char";
    case ScalarType::UInt16: return "ushort";
    case ScalarType::Int16: return "short";
    case ScalarType::Float32: return "float";
    }
    return "uchar";
}

const char* metaType(ScalarType t) {
    switch (t) {
    case ScalarType::UInt8: return "MET_UCHAR";
    case ScalarType::Int8: return "MET_CHAR";
    case ScalarType::UInt16: return "MET_USHORT";
    case ScalarType::Int16: return "MET_SHORT";
    case ScalarType::Float32: return "MET_FLOAT";
    }
    return "MET_UCHAR";
}

enum class Wrapper { Gzip, Zlib };

std::string compress(const std::vector<std::byte>& data, Wrapper wrapper) {
    std::unique_ptr<libdeflate_compressor, void (*)(libdeflate_compressor*)> c(libdeflate_alloc_compressor(6), &libdeflate_free_compressor);
    const std::size_t bound = wrapper == Wrapper::Gzip ? libdeflate_gzip_compress_bound(c.get(), data.size())
                                                       : libdeflate_zlib_compress_bound(c.get(), data.size());
    std::string out(bound, '\0');
    const std::size_t n = wrapper == Wrapper::Gzip ? libdeflate_gzip_compress(c.get(), data.data(), data.size(), out.data(), out.size())
                                                   : libdeflate_zlib_compress(c.get(), data.data(), data.size(), out.data(), out.size());
    out.resize(n);
    return out;
}

// Header then data, streamed through the output module (temporary file, checked writes, sync,
// rename): a refusal or a failed write is OutputError (exit 5) and leaves the target as it was.
void writeText(const std::filesystem::path& file, Overwrite overwrite, const std::string& header, const std::string& data) {
    OutputFile out(file, overwrite);
    out.write(header);
    out.write(data);
    out.commit();
}

}  // namespace

void writeSlicerSequence(const VolumeSequence& s, const std::filesystem::path& file, double cycleMs, Overwrite overwrite) {
    // The samples as stored (int16 stays int16, half the size of float32, issue 22); a rescale
    // travels beside them as key/value pairs (NRRD has no field for it), which readNrrd applies.
    const Samples samples{s.scalarType, {}};
    const bool rescaled = s.rescaleSlope != 1.0 || s.rescaleIntercept != 0.0;
    const std::size_t frames = s.frameCount(), voxels = s.geometry.voxelCount(), comps = std::size_t(s.components);
    const std::size_t bytes = bytesPerScalar(samples.type);
    // Slicer's layout: the list axis first (fastest), then the components, then space.
    std::vector<std::byte> interleaved(frames * voxels * comps * bytes);
    for (std::size_t f = 0; f < frames; ++f) {
        const std::vector<std::byte>& src = samples.frame(s, f);
        for (std::size_t v = 0; v < voxels * comps; ++v)
            std::memcpy(interleaved.data() + (v * frames + f) * bytes, src.data() + v * bytes, bytes);
    }
    const VolumeGeometry& g = s.geometry;
    std::ostringstream h;
    h << "NRRD0004\n# phasecast export: a Slicer volume sequence\ntype: " << nrrdType(samples.type) << "\ndimension: "
      << (comps > 1 ? 5 : 4) << "\nspace: left-posterior-superior\nsizes: " << frames << (comps > 1 ? " " + std::to_string(comps) : "")
      << " " << g.dims.x << " " << g.dims.y << " " << g.dims.z << "\nspace directions: none" << (comps > 1 ? " none" : "");
    for (int c = 0; c < 3; ++c) {
        const dvec3 step = g.direction[c] * g.spacing[c];
        h << " (" << num(step.x) << "," << num(step.y) << "," << num(step.z) << ")";
    }
    h << "\nkinds: list" << (comps == 3 ? " RGB-color" : comps == 4 ? " RGBA-color" : "") << " domain domain domain\n"
      << "endian: little\nencoding: gzip\nspace origin: (" << num(g.origin.x) << "," << num(g.origin.y) << "," << num(g.origin.z) << ")\n";
    h << "axis 0 index type:=numeric\naxis 0 index values:=";
    for (std::size_t f = 0; f < frames; ++f) h << (f ? " " : "") << num(s.framePhases[f] * cycleMs);
    h << "\naxis 0 quantity:=time\naxis 0 unit:=ms\nDataNodeClassName:=vtkMRMLScalarVolumeNode\n";
    if (rescaled) h << NrrdRescaleSlopeKey << ":=" << num(s.rescaleSlope) << "\n" << NrrdRescaleInterceptKey << ":=" << num(s.rescaleIntercept) << "\n";
    h << "sequence name:=" << file.stem().stem().string() << "\n\n";
    writeText(file, overwrite, h.str(), compress(interleaved, Wrapper::Gzip));
}

void writePlusSequence(const VolumeSequence& images, const std::vector<dmat4>& worldFromImage, const std::filesystem::path& file,
                       double cycleMs, Overwrite overwrite) {
    if (!images.isPlanar()) throw InputError(file, "DimSize", "a PLUS sequence holds 2D frames");
    if (worldFromImage.size() != 1 && worldFromImage.size() != images.frameCount())
        throw InputError(file, "ImageToReferenceTransform", "expected one pose for all frames or one per frame");
    const Samples samples = samplesOf(images);
    std::vector<std::byte> data;
    for (std::size_t f = 0; f < images.frameCount(); ++f) {
        const auto& frame = samples.frame(images, f);
        data.insert(data.end(), frame.begin(), frame.end());
    }
    const std::string packed = compress(data, Wrapper::Zlib);
    const VolumeGeometry& g = images.geometry;
    std::ostringstream h;
    h << "ObjectType = Image\nNDims = 3\nAnatomicalOrientation = RAI\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
      << "CenterOfRotation = 0 0 0\nCompressedData = True\nCompressedDataSize = " << packed.size() << "\nDimSize = " << g.dims.x << " "
      << g.dims.y << " " << images.frameCount() << "\n";
    if (images.components > 1) h << "ElementNumberOfChannels = " << images.components << "\n";
    // The Image frame is PLUS's: pixel column, row, 0 (spacing 1, identity); the pixel size and
    // the image's own placement live in the transforms.
    h << "ElementSpacing = 1 1 1\nElementType = " << metaType(samples.type) << "\nKinds = domain domain list\nOffset = 0 0 0\n"
      << "TransformMatrix = 1 0 0 0 1 0 0 0 1\nUltrasoundImageOrientation = MF\nUltrasoundImageType = BRIGHTNESS\n";
    char frame[32];
    for (std::size_t f = 0; f < images.frameCount(); ++f) {
        std::snprintf(frame, sizeof frame, "Seq_Frame%04zu_", f);
        const dmat4 m = worldFromImage[worldFromImage.size() == 1 ? 0 : f] * g.worldFromIndex();
        h << frame << "ImageToReferenceTransform =";
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) h << " " << num(m[c][r]);
        h << "\n" << frame << "ImageToReferenceTransformStatus = OK\n"
          << frame << "Timestamp = " << num(images.framePhases[f] * cycleMs / 1000.0) << "\n"
          << frame << "ImageStatus = OK\n";
    }
    h << "ElementDataFile = LOCAL\n";
    writeText(file, overwrite, h.str(), packed);
}

}  // namespace phasecast::io
