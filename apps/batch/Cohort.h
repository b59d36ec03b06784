// A cohort manifest for `phasecast batch`: the items to render, each naming its input (a scene
// file, a volume file, a DICOM folder, ...) and what to make of it, with defaults for the whole
// cohort. JSON ({"defaults": {...}, "items": [...] or "items.csv"}) or CSV (a header row of
// the same field names); docs/BATCH.md describes both. Errors name the file, the item and the
// field (exit 3).
#pragma once

#include "fusion/Math.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace phasecast::app::batch {

struct MovieSettings {
    double cycles = 1.0;
    double fps = 25.0;
    std::string format = "mp4";  // mp4 or avi
};

struct CohortItem {
    std::string id;               // DIR/<id>/ holds its outputs
    std::filesystem::path input;  // absolute, or relative to the current folder
    std::string phases = "all";   // pictures of these phases; "none" for a movie alone
    ivec2 size{256, 256};
    std::string view;             // standard anatomical view; empty = the scene's camera
    std::string layout;           // issue 8's layouts; empty = the 3D view
    std::vector<std::string> views;
    bool annotations = true;   // burnt into pictures and movies unless the item says false
    std::optional<bool> jitter;   // empty: the scene's setting
    std::optional<MovieSettings> movie;

    bool pictures() const { return phases != "none"; }
    // The settings that decide the outputs, as recorded in done.json and compared on --resume.
    nlohmann::ordered_json settings() const;
};

struct Cohort {
    std::filesystem::path file;
    std::vector<CohortItem> items;  // in manifest order: shards and summaries index into it
};

// Reads a .json or .csv manifest; throws io::InputError.
Cohort readCohort(const std::filesystem::path& file);

}  // namespace phasecast::app::batch
