// Landmark pairs as text, one pair per line: "mrX mrY mrZ usX usY usZ [fit|test]" (commas or
// spaces between numbers, '#' starts a comment). Pairs marked "test" are held out of the fit
// and give the target registration error. Coordinates in mm, LPS, each in its modality's world.
#pragma once

#include "fusion/Landmarks.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace phasecast::io {

// The bounds of every landmark file phasecast reads (pairs text, Slicer .mrk.json, any later
// landmark format): checked before the file is read (its size) and before points are stored
// (their count). Landmarks are placed by hand or by a feature detector, tens to hundreds of
// them; 10 000 points per file is far beyond any registration's need, and 16 MiB holds that many
// points even in Slicer's verbose JSON (~600 bytes a control point). Two 300 000-point markups
// files ran for minutes before these bounds.
inline constexpr std::size_t MaxLandmarkPoints = 10000;
inline constexpr std::uintmax_t MaxLandmarkFileBytes = 16u << 20;

// The text of a landmark file, refused (InputError) when it is not a regular file or is larger
// than MaxLandmarkFileBytes, before a byte is read.
std::string readLandmarkFileText(const std::filesystem::path& file);

struct LandmarkFile {
    fusion::LandmarkPairs fit;
    fusion::LandmarkPairs heldOut;
};

// Throws InputError naming the line for a malformed file (at most MaxLandmarkPoints pairs).
LandmarkFile readLandmarkPairs(const std::filesystem::path& file);
LandmarkFile parseLandmarkPairs(const std::string& text, const std::filesystem::path& file);

}  // namespace phasecast::io
