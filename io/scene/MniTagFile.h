// MNI Tag Point Files (.tag), the landmark files of MINC, IBIS and CustusX, and of the RESECT
// and BITE data sets: a header ("MNI Tag Point File", "Volumes = 1;" or "Volumes = 2;", '%'
// comment lines), then "Points =" and one point per line — x y z of the first volume, with two
// volumes x y z of the second, then optionally a weight, a structure id, a patient id and a
// quoted label — the last one ending with ';'. Coordinates are world mm in RAS (the MINC and
// NIfTI convention); phasecast's world is LPS, so x and y are negated on the way in and out.
// With two volumes each row is a landmark pair: the first volume's point (the MR of RESECT) and
// the second's (the ultrasound).
#pragma once

#include "io/output/OutputFile.h"
#include "io/scene/LandmarkFile.h"

#include <filesystem>
#include "io/scene/LandmarkFile.h"

#include <string>
#include <vector>

namespace phasecast::io {

struct MniTagPoints {
    int volumes = 2;                   // 1 or 2
    std::vector<dvec3> first, second;  // LPS mm; second is empty with one volume
    std::vector<std::string> labels;   // one per point, "" where the file gives none
};

// Limits checked before anything is kept: the file's size and the number of points, the same
// for every landmark file a user hands over (io/scene/LandmarkFile.h says why these).
inline constexpr std::size_t kMaxTagFileBytes = MaxLandmarkFileBytes;
inline constexpr std::size_t kMaxTagPoints = MaxLandmarkPoints;

// Throws InputError naming the file and the line for a malformed file: a missing or other first
// line, a volume count other than 1 or 2, a point with the wrong count of numbers, a number that
// is not finite, an unterminated label, text after the closing ';', too many points.
MniTagPoints parseMniTagFile(const std::string& text, const std::filesystem::path& file);
MniTagPoints readMniTagFile(const std::filesystem::path& file);
// The file's text: RAS on disk (x and y of the LPS points negated), 6 decimals (a micrometre).
std::string formatMniTagFile(const MniTagPoints& points, const std::string& comment = {});
void writeMniTagFile(const MniTagPoints& points, const std::filesystem::path& file, Overwrite overwrite,
                     const std::string& comment = {});

// A two-volume file's rows as landmark pairs (a = the first volume's point, b = the second's),
// every pair fitted: a .tag file marks no held-out targets. Throws InputError for a one-volume
// file or fewer than 3 pairs.
LandmarkFile mniTagPairs(const MniTagPoints& points, const std::filesystem::path& file);
// Whether the file name ends in .tag (any case).
bool isMniTagFile(const std::filesystem::path& file);

}  // namespace phasecast::io
