// 4x4 matrices as text: 16 numbers, row by row (translation in the last column), separated by
// spaces, commas or line breaks; '#' starts a comment. The form PLUS writes per frame and in
// its device-set XML, and a plain "matrix file" a user can type. Applied to column vectors.
#pragma once

#include "fusion/Math.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace phasecast::io {

// Parses 16 numbers into a matrix; requires an affine last row (0 0 0 1) and, with
// `requireInvertible`, a non-degenerate linear part. Throws InputError naming file and field.
dmat4 parseMatrix4(std::string_view text, const std::filesystem::path& file, const std::string& field,
                   bool requireInvertible = true);

// Checks that a matrix is affine and invertible; throws InputError otherwise.
void checkAffine(const dmat4& m, const std::filesystem::path& file, const std::string& field);

// A plain matrix file: the matrix as written, aFromB for whatever a and b its author meant.
dmat4 readMatrixFile(const std::filesystem::path& file);

// Formats a matrix the way parseMatrix4 reads it, full double precision, one row per line.
std::string formatMatrix4(const dmat4& m);

}  // namespace phasecast::io
