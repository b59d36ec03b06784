#include "io/scene/ItkTransformFile.h"

#include "io/InputError.h"
#include "io/InputFiles.h"
#include "io/MatrixText.h"
#include "io/TextFields.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace phasecast::io {

namespace {

dmat3 rotationX(double a) { const double c = std::cos(a), s = std::sin(a); return glm::transpose(dmat3(1, 0, 0, 0, c, -s, 0, s, c)); }
dmat3 rotationY(double a) { const double c = std::cos(a), s = std::sin(a); return glm::transpose(dmat3(c, 0, s, 0, 1, 0, -s, 0, c)); }
dmat3 rotationZ(double a) { const double c = std::cos(a), s = std::sin(a); return glm::transpose(dmat3(c, -s, 0, s, c, 0, 0, 0, 1)); }

// ITK's MatrixOffsetTransformBase: x' = M (x - c) + c + t.
dmat4 affine(const dmat3& m, const dvec3& t, const dvec3& c) {
    dmat4 out(m);
    out[3] = dvec4(t + c - m * c, 1.0);
    return out;
}

}  // namespace

ItkTransform parseItkTransform(std::string_view text, const std::filesystem::path& file) {
    if (text.size() > 1000000) throw InputError(file, "", "too long for a transform file");
    std::string type, parameters, fixed;
    int transforms = 0;
    bool sawParameters = false, sawFixed = false;
    std::size_t pos = 0;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        const std::string line = trimmed(text.substr(pos, end - pos));
        pos = end + 1;
        if (line.empty() || line[0] == '#') continue;
        const auto colon = line.find(':');
        if (colon == std::string::npos) throw InputError(file, "line", "expected 'Key: value', found '" + line.substr(0, 60) + "'");
        const std::string key = trimmed(std::string_view(line).substr(0, colon));
        const std::string value = trimmed(std::string_view(line).substr(colon + 1));
        if (key == "Transform") {
            if (startsWith(value, "CompositeTransform")) continue;  // a wrapper: its one member follows
            ++transforms;
            type = value;
        } else if (key == "Parameters") {
            parameters = value;
            sawParameters = true;
        } else if (key == "FixedParameters") {
            fixed = value;
            sawFixed = true;
        } else {
            throw InputError(file, key.substr(0, 40), "unknown key in an ITK transform file");
        }
    }
    if (transforms == 0) throw InputError(file, "Transform", "missing");
    if (transforms > 1) throw InputError(file, "Transform", "only one transform per file is supported (found " + std::to_string(transforms) + ")");
    if (!sawParameters) throw InputError(file, "Parameters", "missing");
    const auto p = parseNumbers(parameters, file, "Parameters");
    const auto fp = sawFixed ? parseNumbers(fixed, file, "FixedParameters") : std::vector<double>{};
    const auto centre = [&](std::size_t minimum, std::size_t maximum) {
        if (fp.size() < minimum || fp.size() > maximum)
            throw InputError(file, "FixedParameters", "expected " + std::to_string(minimum) + (maximum > minimum ? " or " + std::to_string(maximum) : "") +
                                                          " numbers, found " + std::to_string(fp.size()));
        return fp.size() >= 3 ? dvec3(fp[0], fp[1], fp[2]) : dvec3(0.0);
    };
    const auto expect = [&](std::size_t n) {
        if (p.size() != n) throw InputError(file, "Parameters", "a " + type + " has " + std::to_string(n) + " parameters, found " + std::to_string(p.size()));
    };

    ItkTransform out;
    out.type = type;
    const std::string base = type.substr(0, type.find('_'));
    const bool threeD = endsWith(type, "_3_3") || endsWith(type, "_3");
    if (!threeD) throw InputError(file, "Transform", "'" + type.substr(0, 60) + "': only 3D transforms are supported");
    if (base == "AffineTransform" || base == "MatrixOffsetTransformBase") {
        expect(12);
        const dvec3 c = centre(0, 3);
        dmat3 m;
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 3; ++k) m[k][r] = p[std::size_t(r * 3 + k)];
        out.movingFromFixed = affine(m, dvec3(p[9], p[10], p[11]), c);
    } else if (base == "Euler3DTransform") {
        expect(6);
        const dvec3 c = centre(3, 4);
        const bool zyx = fp.size() == 4 && fp[3] != 0.0;
        // ITK: R = Rz Rx Ry by default, Rz Ry Rx with ComputeZYX.
        const dmat3 r = zyx ? rotationZ(p[2]) * rotationY(p[1]) * rotationX(p[0]) : rotationZ(p[2]) * rotationX(p[0]) * rotationY(p[1]);
        out.movingFromFixed = affine(r, dvec3(p[3], p[4], p[5]), c);
    } else if (base == "VersorRigid3DTransform") {
        expect(6);
        const dvec3 c = centre(3, 3);
        const dvec3 v(p[0], p[1], p[2]);
        const double n2 = glm::dot(v, v);
        if (n2 > 1.0 + 1e-9) throw InputError(file, "Parameters", "the versor's length exceeds 1");
        const glm::dquat q(std::sqrt(std::max(0.0, 1.0 - n2)), v.x, v.y, v.z);
        out.movingFromFixed = affine(glm::mat3_cast(q), dvec3(p[3], p[4], p[5]), c);
    } else if (base == "TranslationTransform") {
        expect(3);
        out.movingFromFixed = glm::translate(dmat4(1.0), dvec3(p[0], p[1], p[2]));
    } else if (base == "IdentityTransform") {
        out.movingFromFixed = dmat4(1.0);
    } else {
        throw InputError(file, "Transform", "unsupported transform type '" + type.substr(0, 60) + "'");
    }
    checkAffine(out.movingFromFixed, file, "Parameters");
    return out;
}

ItkTransform readItkTransform(const std::filesystem::path& file) {
    requireRegularFile(file);
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file, "", "cannot open");
    std::string text(1000001, '\0');
    in.read(text.data(), std::streamsize(text.size()));
    text.resize(std::size_t(in.gcount()));
    return parseItkTransform(text, file);
}

void requireRigid(const ItkTransform& transform, const std::filesystem::path& file, bool allowUniformScale) {
    const dmat3 m(transform.movingFromFixed);
    const dmat3 gram = glm::transpose(m) * m;  // the identity times scale^2 for a rotation (and scale)
    const double det = glm::determinant(m);
    const double scale2 = (gram[0][0] + gram[1][1] + gram[2][2]) / 3.0;
    double deviation = 0.0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) deviation = std::max(deviation, std::abs(gram[i][j] - (i == j ? scale2 : 0.0)));
    // 1e-5: the digits ITK and Slicer write (float transforms have 7) hold a rotation to ~1e-7.
    std::ostringstream axes;
    for (int i = 0; i < 3; ++i) axes << (i ? " " : "") << std::sqrt(gram[i][i]);
    if (!(det > 0.0))
        throw InputError(file, "Parameters", "the matrix mirrors (determinant " + std::to_string(det) +
                                                 "): a rigid start must be a rotation and a translation");
    if (!(deviation <= 1e-5 * scale2))
        throw InputError(file, "Parameters", "the matrix shears or scales the axes unequally (axis lengths " + axes.str() +
                                                 "): a rigid start must be a rotation and a translation");
    if (!allowUniformScale && !(std::abs(std::sqrt(scale2) - 1.0) <= 1e-5))
        throw InputError(file, "Parameters", "the matrix scales by " + std::to_string(std::sqrt(scale2)) +
                                                 ": a rigid start must be a rotation and a translation (--similarity allows one scale)");
}

bool isItkTransformFile(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) return false;  // never opens a FIFO; the reader says why
    std::ifstream in(file, std::ios::binary);
    std::string start(24, '\0');
    in.read(start.data(), std::streamsize(start.size()));
    return startsWith(start, "#Insight Transform File");
}

void writeItkTransform(const dmat4& m, const std::filesystem::path& file, Overwrite overwrite) {
    checkAffine(m, file, "matrix");
    std::ostringstream out;
    char buf[40];
    out << "#Insight Transform File V1.0\n#Transform 0\nTransform: AffineTransform_double_3_3\nParameters:";
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            std::snprintf(buf, sizeof buf, " %.17g", m[c][r]);
            out << buf;
        }
    for (int r = 0; r < 3; ++r) {
        std::snprintf(buf, sizeof buf, " %.17g", m[3][r]);
        out << buf;
    }
    out << "\nFixedParameters: 0 0 0\n";
    const std::string text = out.str();
    writeOutputFile(file, overwrite, text);
}

}  // namespace phasecast::io
