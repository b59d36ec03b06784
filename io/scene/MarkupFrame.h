// The coordinate frame of one markup of a 3D Slicer markups file (.mrk.json): its
// "coordinateSystem" (LPS or RAS; LPS when absent) and "coordinateUnits" (mm or um; mm when
// absent), read in one place for every markups reader (point lists: SlicerMarkups; lines and
// angles: MeasurementMarkups).
#pragma once

#include "io/JsonFields.h"

#include <filesystem>
#include <string>

namespace phasecast::io {

struct MarkupFrame {
    bool ras = false;         // Slicer's RAS: x and y negated against our LPS
    double mmPerUnit = 1.0;   // 0.001 for "um"

    dvec3 toLps(const dvec3& position) const {
        const dvec3 x = position * mmPerUnit;
        return ras ? dvec3(-x.x, -x.y, x.z) : x;
    }
};

// The string member `key` of `v`, "" when absent or not a string.
std::string markupText(const Json& v, const std::string& key);
// Throws InputError at the markup's pointer for another system or unit.
MarkupFrame readMarkupFrame(const Json& markup, const std::filesystem::path& file, const std::string& pointer);

}  // namespace phasecast::io
