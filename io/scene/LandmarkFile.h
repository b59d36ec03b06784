// Landmark pairs as text, one pair per line: "mrX mrY mrZ usX usY usZ [fit|test]" (commas or
// spaces between numbers, '#' starts a comment). Pairs marked "test" are held out of the fit
// and give the target registration error. Coordinates in mm, LPS, each in its modality's world.
#pragma once

#include "fusion/Landmarks.h"

#include <filesystem>

namespace phasecast::io {

struct LandmarkFile {
    fusion::LandmarkPairs fit;
    fusion::LandmarkPairs heldOut;
};

// Throws InputError naming the line for a malformed file (at most 100000 pairs).
LandmarkFile readLandmarkPairs(const std::filesystem::path& file);
LandmarkFile parseLandmarkPairs(const std::string& text, const std::filesystem::path& file);

}  // namespace phasecast::io
