#include "io/MatrixText.h"

#include "io/InputError.h"
#include "io/InputFiles.h"
#include "io/TextFields.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace phasecast::io {

void checkAffine(const dmat4& m, const std::filesystem::path& file, const std::string& field) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) throw InputError(file, field, "the matrix has a non-finite element");
    if (std::abs(m[0][3]) > 1e-6 || std::abs(m[1][3]) > 1e-6 || std::abs(m[2][3]) > 1e-6 || std::abs(m[3][3] - 1.0) > 1e-6)
        throw InputError(file, field, "the last row must be 0 0 0 1 (an affine transform)");
    const dmat3 linear(m);
    // Relative to the matrix's scale: a calibration of 0.08 mm/pixel has a determinant of ~5e-4.
    double scale = 0.0;
    for (int c = 0; c < 3; ++c) scale = std::max(scale, glm::length(linear[c]));
    const double det = glm::determinant(linear);
    if (!(scale > 0.0) || !(std::abs(det) > 1e-9 * scale * scale * scale))
        throw InputError(file, field, "the matrix is not invertible");
}

dmat4 parseMatrix4(std::string_view text, const std::filesystem::path& file, const std::string& field, bool requireInvertible) {
    const auto v = parseNumbers(text, file, field, 16);
    dmat4 m(1.0);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m[c][r] = v[std::size_t(r * 4 + c)];
    if (requireInvertible) checkAffine(m, file, field);
    return m;
}

dmat4 readMatrixFile(const std::filesystem::path& file) {
    requireRegularFile(file);
    std::ifstream in(file);
    if (!in) throw InputError(file, "", "cannot open");
    std::string text, line;
    int lines = 0;
    while (std::getline(in, line)) {
        if (++lines > 1000 || text.size() > 100000) throw InputError(file, "", "too long for a matrix file");
        const auto hash = line.find('#');
        text += line.substr(0, hash) + "\n";
    }
    return parseMatrix4(text, file, "matrix");
}

std::string formatMatrix4(const dmat4& m) {
    std::ostringstream out;
    char buf[40];
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) {
            std::snprintf(buf, sizeof buf, "%.17g", m[c][r]);
            out << (c ? " " : "") << buf;
        }
        out << "\n";
    }
    return out.str();
}

}  // namespace phasecast::io
