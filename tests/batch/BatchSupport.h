// Helpers of the batch end-to-end tests: cohort manifests over the real ACDC patients, file
// bytes, and the SHA-256 of a file by coreutils' sha256sum (an implementation independent of
// the one done.json is written with).
#pragma once

#include "support/TestData.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace phasecast::test {

inline std::vector<std::filesystem::path> acdcPatients(std::size_t count) {
    std::vector<std::filesystem::path> out;
    const auto dir = dataDir() / "mr-4d-acdc";
    std::error_code ec;
    std::vector<std::filesystem::path> all;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec))
        if (e.is_directory()) {
            const auto nii = e.path() / (e.path().filename().string() + "_4d.nii.gz");
            if (std::filesystem::exists(nii)) all.push_back(nii);
        }
    std::sort(all.begin(), all.end());
    for (std::size_t i = 0; i < all.size() && i < count; ++i) out.push_back(all[i]);
    return out;
}

inline std::string fileBytes(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

inline nlohmann::json readJson(const std::filesystem::path& file) { return nlohmann::json::parse(fileBytes(file)); }

inline std::string sha256sum(const std::filesystem::path& file) {
    const std::string cmd = "sha256sum '" + file.string() + "'";
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) return "";
    char buf[128] = {};
    const std::size_t n = std::fread(buf, 1, 64, pipe);
    pclose(pipe);
    return std::string(buf, n);
}

// Every regular file under dir, relative, sorted.
inline std::vector<std::string> filesUnder(const std::filesystem::path& dir) {
    std::vector<std::string> out;
    std::error_code ec;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir, ec))
        if (e.is_regular_file()) out.push_back(std::filesystem::relative(e.path(), dir).generic_string());
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace phasecast::test
