#include "TestImages.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
#include <fstream>
#include <sstream>

namespace phasecast::test {

using namespace fusion;

VolumeSequence markedGrid(const ivec3& dims, const dvec3& spacing, const dvec3& origin, const dmat3& direction, int frames) {
    VolumeSequence s;
    s.geometry.dims = dims;
    s.geometry.spacing = spacing;
    s.geometry.origin = origin;
    s.geometry.direction = direction;
    s.scalarType = ScalarType::Int16;
    for (int f = 0; f < frames; ++f) {
        auto data = std::make_shared<std::vector<std::byte>>(s.geometry.voxelCount() * 2);
        std::size_t v = 0;
        for (int k = 0; k < dims.z; ++k)
            for (int j = 0; j < dims.y; ++j)
                for (int i = 0; i < dims.x; ++i, ++v) {
                    const std::int16_t value = std::int16_t(i + 10 * j + 100 * k + 1000 * f);
                    std::memcpy(data->data() + v * 2, &value, 2);
                }
        s.frames.push_back(data);
    }
    s.setEvenPhases();
    return s;
}

dmat3 rotation(double ax, double ay, double az) {
    const dmat4 r = glm::rotate(dmat4(1.0), az, dvec3(0, 0, 1)) * glm::rotate(dmat4(1.0), ay, dvec3(0, 1, 0)) *
                    glm::rotate(dmat4(1.0), ax, dvec3(1, 0, 0));
    return dmat3(r);
}

namespace {
std::string num(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}
std::string samples(const VolumeSequence& s, bool bigEndian) {
    std::string out;
    for (const auto& f : s.frames) out.append(reinterpret_cast<const char*>(f->data()), f->size());
    if (bigEndian)
        for (std::size_t i = 0; i + 1 < out.size(); i += 2) std::swap(out[i], out[i + 1]);
    return out;
}
}  // namespace

std::string deflateBytes(const std::string& data, bool gzip) {
    z_stream zs{};
    deflateInit2(&zs, 6, Z_DEFLATED, gzip ? 15 + 16 : 15, 8, Z_DEFAULT_STRATEGY);
    std::string out(deflateBound(&zs, uLong(data.size())) + 64, '\0');
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
    zs.avail_in = uInt(data.size());
    zs.next_out = reinterpret_cast<Bytef*>(out.data());
    zs.avail_out = uInt(out.size());
    deflate(&zs, Z_FINISH);
    out.resize(zs.total_out);
    deflateEnd(&zs);
    return out;
}

std::string readBytes(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeBytes(const std::filesystem::path& file, const std::string& data) {
    std::ofstream out(file, std::ios::binary);
    out << data;
}

void writeTestMetaImage(const VolumeSequence& s, const std::filesystem::path& file, const MetaOptions& o) {
    const auto& g = s.geometry;
    const bool seq = s.frameCount() > 1;
    const int n = seq ? 4 : 3;
    std::string data = samples(s, o.bigEndian);
    if (o.compressed) data = deflateBytes(data, false);
    std::ostringstream h;
    h << "ObjectType = Image\nNDims = " << n << "\nBinaryData = True\nBinaryDataByteOrderMSB = "
      << (o.bigEndian ? "True" : "False") << "\nCompressedData = " << (o.compressed ? "True" : "False") << "\n";
    if (o.compressed) h << "CompressedDataSize = " << data.size() << "\n";
    h << "TransformMatrix =";
    for (int c = 0; c < n; ++c)
        for (int r = 0; r < n; ++r) h << " " << num(c < 3 && r < 3 ? g.direction[c][r] : (c == r ? 1.0 : 0.0));
    h << "\nOffset = " << num(g.origin.x) << " " << num(g.origin.y) << " " << num(g.origin.z) << (seq ? " 0" : "") << "\n";
    h << "AnatomicalOrientation = RAI\nElementSpacing = " << num(g.spacing.x) << " " << num(g.spacing.y) << " " << num(g.spacing.z)
      << (seq ? " 1" : "") << "\n";
    h << "DimSize = " << g.dims.x << " " << g.dims.y << " " << g.dims.z;
    if (seq) h << " " << s.frameCount();
    h << "\nElementType = MET_SHORT\n" << o.extraHeader;
    if (o.separateRaw) {
        const auto raw = std::filesystem::path(file).replace_extension(o.compressed ? ".zraw" : ".raw");
        h << "ElementDataFile = " << raw.filename().string() << "\n";
        writeBytes(file, h.str());
        writeBytes(raw, data);
    } else {
        h << "ElementDataFile = LOCAL\n";
        writeBytes(file, h.str() + data);
    }
}

void writeTestNrrd(const VolumeSequence& s, const std::filesystem::path& file, const NrrdOptions& o) {
    const auto& g = s.geometry;
    const bool seq = s.frameCount() > 1;
    const dvec3 flip = o.space == "right-anterior-superior" ? dvec3(-1, -1, 1) : dvec3(1, 1, 1);
    std::string data = samples(s, o.bigEndian);
    if (o.gzip) data = deflateBytes(data, true);
    std::ostringstream h;
    h << "NRRD0004\n# written by phasecast tests\ntype: short\ndimension: " << (seq ? 4 : 3) << "\nspace: " << o.space
      << "\nsizes: " << g.dims.x << " " << g.dims.y << " " << g.dims.z;
    if (seq) h << " " << s.frameCount();
    h << "\nspace directions:";
    for (int c = 0; c < 3; ++c) {
        const dvec3 v = g.direction[c] * g.spacing[c] * flip;
        h << " (" << num(v.x) << "," << num(v.y) << "," << num(v.z) << ")";
    }
    if (seq) h << " none";
    h << "\nkinds: domain domain domain" << (seq ? " list" : "") << "\nendian: " << (o.bigEndian ? "big" : "little")
      << "\nencoding: " << (o.gzip ? "gzip" : "raw") << "\n";
    const dvec3 org = g.origin * flip;
    h << "space origin: (" << num(org.x) << "," << num(org.y) << "," << num(org.z) << ")\n";
    h << "test key:=test value\n";
    if (o.detached) {
        const auto raw = std::filesystem::path(file).replace_extension(o.gzip ? ".raw.gz" : ".raw");
        h << "data file: " << raw.filename().string() << "\n";
        writeBytes(file, h.str());
        writeBytes(raw, data);
    } else {
        writeBytes(file, h.str() + "\n" + data);
    }
}

void writeTestVti(const VolumeSequence& s, const std::filesystem::path& file) {
    const auto& g = s.geometry;
    std::ostringstream x;
    const std::string extent = "0 " + std::to_string(g.dims.x - 1) + " 0 " + std::to_string(g.dims.y - 1) + " 0 " + std::to_string(g.dims.z - 1);
    x << "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "<ImageData WholeExtent=\"" << extent << "\" Origin=\"" << num(g.origin.x) << " " << num(g.origin.y) << " " << num(g.origin.z)
      << "\" Spacing=\"" << num(g.spacing.x) << " " << num(g.spacing.y) << " " << num(g.spacing.z) << "\" Direction=\"";
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) x << (r + c ? " " : "") << num(g.direction[c][r]);
    x << "\">\n<Piece Extent=\"" << extent << "\">\n<PointData Scalars=\"values\">\n"
      << "<DataArray type=\"Int16\" Name=\"values\" format=\"ascii\">\n";
    const auto* p = reinterpret_cast<const std::int16_t*>(s.frames[0]->data());
    for (std::size_t v = 0; v < g.voxelCount(); ++v) x << p[v] << ((v % 20 == 19) ? "\n" : " ");
    x << "\n</DataArray>\n</PointData>\n<CellData>\n</CellData>\n</Piece>\n</ImageData>\n</VTKFile>\n";
    writeBytes(file, x.str());
}

dvec3 worldOfMarker(const VolumeSequence& s, int marker, std::size_t frame) {
    const std::size_t n = s.geometry.voxelCount();
    for (std::size_t v = 0; v < n; ++v) {
        if (int(s.value(frame, v)) == marker) {
            const ivec3 d = s.geometry.dims;
            const dvec3 index(double(v % d.x), double((v / d.x) % d.y), double(v / (std::size_t(d.x) * d.y)));
            return transformPoint(s.geometry.worldFromIndex(), index);
        }
    }
    ADD_FAILURE() << "marker " << marker << " not found";
    return dvec3(0.0);
}

}  // namespace phasecast::test
