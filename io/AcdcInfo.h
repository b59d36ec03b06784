// The ACDC challenge's Info.cfg beside each patient's cine: end-diastole and end-systole
// frames (1-based), group, height, weight and NbFrame.
#pragma once

#include "fusion/VolumeSequence.h"

#include <filesystem>
#include <optional>
#include <string>

namespace phasecast::io {

struct AcdcInfo {
    int endDiastole = 0;  // 1-based as in the file
    int endSystole = 0;
    int frameCount = 0;
    std::string group;
    double heightCm = 0.0, weightKg = 0.0;
};

// Parses an Info.cfg; throws InputError naming the key on a malformed or missing field.
AcdcInfo readAcdcInfo(const std::filesystem::path& file);
// Applies an Info.cfg that sits beside `imageFile`, if any: checks NbFrame against the frame
// count and records ED/ES. Returns whether one was applied.
bool applyAcdcInfoBeside(const std::filesystem::path& imageFile, fusion::VolumeSequence& sequence);

}  // namespace phasecast::io
