// The per-item record DIR/<id>/done.json: what was read (each input's size and modification
// time), with which settings, by which phasecast and GL renderer, and what was written (each
// output's size and SHA-256). --resume trusts an item only when its record matches the cohort's
// settings and inputs now and every output hashes as recorded.
#pragma once

#include "batch/Cohort.h"

#include "fusion/Scene.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace phasecast::app::batch {

// The version string recorded in done.json (a different version redoes the item).
const char* phasecastVersion();

// SHA-256 of a file's bytes, lower-case hex (OpenSSL EVP). Throws io::InputError when unreadable.
std::string sha256File(const std::filesystem::path& file);
// The same of what is left to read from an open descriptor (`file` names it in errors).
std::string sha256Descriptor(int fd, const std::filesystem::path& file);

struct FileStamp {
    std::filesystem::path path;
    std::uintmax_t size = 0;
    std::int64_t mtimeNs = 0;
};
// Size and modification time of one file; nullopt when it is not a regular file.
std::optional<FileStamp> stampOf(const std::filesystem::path& file);

// Every file the item's rendering read: the input file (with an ACDC Info.cfg beside it, which
// the readers apply), every file of an input folder, a scene's modality sources and tracking
// calibrations. A scene's registration files are not kept in fusion::Scene and so not listed.
std::vector<FileStamp> inputStamps(const CohortItem& item, const fusion::Scene& scene);

struct RenderProvenance {
    std::string renderer;    // GL_RENDERER
    std::string glVersion;   // GL_VERSION
    std::string context;     // how the headless context was made
    double loadSeconds = 0, uploadSeconds = 0, renderSeconds = 0;
};

// The record of a finished item whose outputs lie in itemDir (paths recorded relative to it).
nlohmann::ordered_json makeDoneRecord(const CohortItem& item, const std::vector<FileStamp>& inputs,
                                      const std::filesystem::path& itemDir, const RenderProvenance& provenance);

// Why the item in itemDir must be (re)done; nullopt when its done.json matches the item and
// its inputs now and every output is present with the recorded size and SHA-256. Files the
// record does not list (the user's) do not count. Every path of the record is checked before
// any is used: inputs absolute without "..", outputs below itemDir (ItemFolder.h), and only
// regular files reached without a link are opened; an input is only stat'ed, never opened.
std::optional<std::string> whyNotDone(const CohortItem& item, const std::filesystem::path& itemDir);

}  // namespace phasecast::app::batch
