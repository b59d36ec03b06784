#include "io/meta/MetaImageReader.h"

#include "io/GridGeometry.h"
#include "io/InputFiles.h"
#include "io/meta/ImagePayload.h"
#include "io/meta/SequenceTimestamps.h"
#include "io/InputError.h"
#include "io/TextFields.h"

#include <map>

namespace phasecast::io {

using namespace fusion;

namespace {

StoredType storedTypeOf(const std::string& name, const std::filesystem::path& file) {
    static const std::map<std::string, StoredType> types = {
        {"MET_UCHAR", StoredType::UInt8},   {"MET_CHAR", StoredType::Int8},
        {"MET_USHORT", StoredType::UInt16}, {"MET_SHORT", StoredType::Int16},
        {"MET_UINT", StoredType::UInt32},   {"MET_INT", StoredType::Int32},
        {"MET_ULONG_LONG", StoredType::UInt64}, {"MET_LONG_LONG", StoredType::Int64},
        {"MET_FLOAT", StoredType::Float32}, {"MET_DOUBLE", StoredType::Float64},
    };
    const auto it = types.find(name);
    if (it == types.end())
        throw InputError(file, "ElementType", "unsupported element type '" + name.substr(0, 40) +
                                                  "' (expected MET_UCHAR, MET_CHAR, MET_USHORT, MET_SHORT, MET_UINT, MET_INT, "
                                                  "MET_LONG_LONG, MET_ULONG_LONG, MET_FLOAT or MET_DOUBLE)");
    return it->second;
}

bool isTrue(const std::string* v) { return v && (lowercase(*v) == "true" || *v == "1"); }

const std::string* findAny(const MetaHeader& h, std::initializer_list<const char*> keys, std::string& usedKey) {
    for (const char* k : keys)
        if (const std::string* v = h.find(k)) {
            usedKey = k;
            return v;
        }
    return nullptr;
}

bool hasSequenceFields(const MetaHeader& h) {
    for (const auto& [k, v] : h.fields)
        if (startsWith(k, "Seq_Frame")) return true;
    return false;
}

}  // namespace

VolumeSequence readMetaImage(const std::filesystem::path& file, const Progress& progress, MetaHeader* headerOut) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) throw InputError(file, "", "no such file");
    const MetaHeader h = readMetaHeader(file);

    if (const std::string* type = h.find("ObjectType"); type && lowercase(*type) != "image")
        throw InputError(file, "ObjectType", "expected Image, found '" + type->substr(0, 40) + "'");
    const std::string* ndimsText = h.find("NDims");
    if (!ndimsText) throw InputError(file, "NDims", "missing");
    const int ndims = int(parseInteger(*ndimsText, file, "NDims", 2, 4));
    const std::string* dimText = h.find("DimSize");
    if (!dimText) throw InputError(file, "DimSize", "missing");
    std::vector<std::uint64_t> sizes;
    for (double d : parseNumbers(*dimText, file, "DimSize", ndims)) {
        if (d < 1 || d != double(std::uint64_t(d)) || d > 1e12)
            throw InputError(file, "DimSize", "every size must be a whole number of at least 1");
        sizes.push_back(std::uint64_t(d));
    }

    // Which axes are space and which is time: NDims 4 is 3D+t; NDims 3 is 2D+t when it is a
    // sequence (Kinds ending in "list" and per-frame fields). PLUS's volume reconstructor also
    // writes "Kinds = domain domain list" on plain 3D volumes, so Kinds alone does not decide.
    bool listAxis = ndims == 4;
    if (ndims == 3)
        if (const std::string* kinds = h.find("Kinds")) {
            const auto k = tokens(lowercase(*kinds));
            listAxis = !k.empty() && k.back() == "list" && hasSequenceFields(h);
        }
    const int spatial = listAxis ? ndims - 1 : ndims;

    const StoredType stored = storedTypeOf(h.find("ElementType") ? *h.find("ElementType") : std::string("(missing)"), file);
    int channels = 1;
    if (const std::string* c = h.find("ElementNumberOfChannels")) channels = int(parseInteger(*c, file, "ElementNumberOfChannels", 1, 4));
    if (channels == 2 || (channels > 1 && stored != StoredType::UInt8))
        throw InputError(file, "ElementNumberOfChannels", "only 1 channel, or 3/4 channels (RGB/RGBA) of MET_UCHAR, are supported");

    std::vector<std::uint64_t> all = sizes;
    all.push_back(std::uint64_t(channels));
    const std::uint64_t bytes = checkedImageBytes(all, storedTypeSize(stored), file, "DimSize");

    // Geometry.
    std::string key;
    std::vector<double> spacing(std::size_t(ndims), 1.0);
    if (const std::string* s = findAny(h, {"ElementSpacing", "ElementSize"}, key)) spacing = parseNumbers(*s, file, key, ndims);
    for (int c = 0; c < spatial; ++c)
        if (!(spacing[std::size_t(c)] > 0.0))
            throw InputError(file, key.empty() ? "ElementSpacing" : key, "spacing must be positive, found " + std::to_string(spacing[std::size_t(c)]));
    std::vector<double> offset(std::size_t(ndims), 0.0);
    if (const std::string* s = findAny(h, {"Offset", "Position", "Origin"}, key)) offset = parseNumbers(*s, file, key, ndims);
    std::vector<double> matrix(std::size_t(ndims * ndims), 0.0);
    for (int c = 0; c < ndims; ++c) matrix[std::size_t(c * ndims + c)] = 1.0;
    std::string matrixKey = "TransformMatrix";
    if (const std::string* s = findAny(h, {"TransformMatrix", "Rotation", "Orientation"}, key)) {
        matrix = parseNumbers(*s, file, key, ndims * ndims);
        matrixKey = key;
    }
    // TransformMatrix lists, for each index axis in turn, its direction in world coordinates
    // (ITK's MetaImageIO: direction[:, i] = TransformMatrix[i * NDims .. i * NDims + NDims-1]).
    std::vector<dvec3> steps;
    const int worldDims = std::min(ndims, 3);
    for (int i = 0; i < spatial; ++i) {
        dvec3 axis(0.0);
        for (int j = 0; j < worldDims; ++j) axis[j] = matrix[std::size_t(i * ndims + j)];
        steps.push_back(axis * spacing[std::size_t(i)]);
    }
    dvec3 origin(0.0);
    for (int j = 0; j < worldDims; ++j) origin[j] = offset[std::size_t(j)];
    ivec3 dims(1, 1, 1);
    for (int c = 0; c < spatial; ++c) dims[c] = int(std::min<std::uint64_t>(sizes[std::size_t(c)], 1u << 30));
    const std::size_t frames = listAxis ? std::size_t(sizes.back()) : 1;

    VolumeSequence seq;
    seq.geometry = gridGeometry(dims, steps, origin, file, matrixKey);
    if (spatial == 2) seq.geometry.spacing.z = 1.0;
    seq.scalarType = sceneTypeOf(stored);
    seq.components = channels;

    // Data.
    const std::string* dataFile = h.find("ElementDataFile");
    PayloadSource src;
    const std::string df = dataFile ? *dataFile : std::string();
    if (lowercase(df) == "local") {
        src.file = file;
        src.offset = h.dataOffset;
    } else {
        if (df.empty() || lowercase(df).rfind("list", 0) == 0 || df.find('%') != std::string::npos)
            throw InputError(file, "ElementDataFile", "'" + df.substr(0, 60) + "': only LOCAL or a single data file is supported");
        src.file = resolveDetachedData(file, file.parent_path() / df, "ElementDataFile");
        if (const std::string* hs = h.find("HeaderSize")) {
            const long long skip = parseInteger(*hs, file, "HeaderSize", -1, 1ll << 50);
            if (skip == -1) {  // data at the end of the file
                const auto size = std::filesystem::file_size(src.file, ec);
                if (!ec && size >= bytes) src.offset = size - bytes;
            } else {
                src.offset = std::uint64_t(skip);
            }
        }
    }
    const bool compressed = isTrue(h.find("CompressedData"));
    if (compressed) {
        src.compression = Compression::Deflate;
        if (const std::string* cs = h.find("CompressedDataSize"))
            src.compressedBytes = std::uint64_t(parseInteger(*cs, file, "CompressedDataSize", 1, 1ll << 50));
    }
    const bool msb = isTrue(h.find("BinaryDataByteOrderMSB")) || isTrue(h.find("ElementByteOrderMSB"));
    if (const std::string* binary = h.find("BinaryData"); binary && !isTrue(binary))
        throw InputError(file, "BinaryData", "ASCII MetaImage data is not supported");

    if (progress) progress(0.0, "reading MetaImage data");
    std::vector<std::byte> data = toSceneSamples(readPayload(src, bytes, file, "DimSize", &seq.readReport.notes), stored, msb);
    if (progress) progress(0.9, "splitting frames");

    const std::size_t frameBytes = data.size() / frames;
    if (frames == 1) {
        seq.frames.push_back(std::make_shared<const std::vector<std::byte>>(std::move(data)));
    } else {
        for (std::size_t f = 0; f < frames; ++f)
            seq.frames.push_back(std::make_shared<const std::vector<std::byte>>(
                data.begin() + std::ptrdiff_t(f * frameBytes), data.begin() + std::ptrdiff_t((f + 1) * frameBytes)));
    }
    seq.setEvenPhases();
    // A PLUS sequence's frame times, read as a volume sequence as well as a tracked one.
    if (listAxis) applySequenceTimestamps(seq, sequenceTimestamps(h.fields, frames, file));
    validateRead(seq, file);
    if (headerOut) *headerOut = h;
    if (progress) progress(1.0, "read");
    return seq;
}

}  // namespace phasecast::io
