// The colour maps as the items of a Dear ImGui combo box: fusion/ColourMap.h's names in the
// enum's order, each ended by a NUL, so that the combo's index is the fusion::ColorMap.
#pragma once

#include "fusion/ColourMap.h"

#include <string>

namespace phasecast::app {

inline const char* colourMapComboItems() {
    static const std::string items = [] {
        std::string s;
        for (const fusion::ColourMapInfo& m : fusion::ColourMaps) s.append(m.name).push_back('\0');
        return s;  // c_str() adds the NUL that ends the list
    }();
    return items.c_str();
}

}  // namespace phasecast::app
