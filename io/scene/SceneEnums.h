// The scene file's names of the scene's enums, each written once: nlohmann's enum mapping
// (NLOHMANN_JSON_SERIALIZE_ENUM) for the enums only scene files name, and the colour maps'
// table (fusion/ColourMap.h) for theirs, which scripts and the legend name too. Writers assign
// the enum (`o["sector"] = p.sector`); readers take it through readEnum, which refuses any other
// name with the list of those it accepts.
#pragma once

#include "fusion/ColourMap.h"
#include "fusion/Scene.h"
#include "io/JsonFields.h"

#include <initializer_list>
#include <string>
#include <vector>

namespace phasecast::fusion {

NLOHMANN_JSON_SERIALIZE_ENUM(RenderMode, {{RenderMode::Composite, "composite"},
                                          {RenderMode::MaximumIntensity, "mip"},
                                          {RenderMode::MinimumIntensity, "minip"}})
NLOHMANN_JSON_SERIALIZE_ENUM(OverlapMode, {{OverlapMode::Composite, "composite"}, {OverlapMode::MaxOpacity, "max-opacity"}})
NLOHMANN_JSON_SERIALIZE_ENUM(SectorMode, {{SectorMode::NonZero, "nonzero"}, {SectorMode::All, "all"}, {SectorMode::Fan, "fan"}})

// A colour map is written by its name and read by its name or alias (the table's).
// (The signatures of NLOHMANN_JSON_SERIALIZE_ENUM's, so that they win over nlohmann's integers.)
template <typename BasicJsonType>
inline void to_json(BasicJsonType& j, const ColorMap& map) {
    j = colourMapName(map);
}
template <typename BasicJsonType>
inline void from_json(const BasicJsonType& j, ColorMap& map) {
    map = parseColourMap(j.template get<std::string>()).value_or(ColorMap::Gray);
}

}  // namespace phasecast::fusion

namespace phasecast::io {

// The names of `values` in the order given (what an error lists).
template <typename Enum>
std::vector<std::string> enumNames(std::initializer_list<Enum> values) {
    std::vector<std::string> names;
    for (Enum v : values) names.push_back(Json(v).template get<std::string>());
    return names;
}

// The value `key` names, one of `values` (`fallback` when absent); InputError listing their
// names for any other.
template <typename Enum>
Enum readEnum(JsonObject& o, const std::string& key, Enum fallback, std::initializer_list<Enum> values) {
    return Json(o.choice(key, Json(fallback).template get<std::string>(), enumNames(values))).template get<Enum>();
}

// A colour map by any of its spellings; the error lists them all.
inline fusion::ColorMap readColourMap(JsonObject& o, const std::string& key, fusion::ColorMap fallback) {
    return *fusion::parseColourMap(o.choice(key, fusion::colourMapName(fallback), fusion::colourMapSpellings()));
}

}  // namespace phasecast::io
