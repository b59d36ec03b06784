// Where the real imaging data lives for tests (../shared/data beside the checkout, or the
// PHASECAST_DATA_DIR environment variable), and a skip for when it is absent.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

namespace phasecast::test {

inline std::filesystem::path dataDir() {
    if (const char* env = std::getenv("PHASECAST_DATA_DIR")) return env;
    return PHASECAST_TEST_DATA_DIR;
}

// A scratch folder for one test, emptied first. Per process: ctest runs the tests of one suite
// in parallel processes (gtest_discover_tests), which would otherwise empty each other's folders.
inline std::filesystem::path scratchDir(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / "phasecast-tests" / std::to_string(::getpid()) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace phasecast::test

// Skips the current test with a message when a data file or folder is missing.
#define PHASECAST_REQUIRE_DATA(relative)                                                         \
    do {                                                                                        \
        if (!std::filesystem::exists(::phasecast::test::dataDir() / (relative)))                \
            GTEST_SKIP() << "real data not found: " << (::phasecast::test::dataDir() / (relative)) \
                         << " (set PHASECAST_DATA_DIR)";                                        \
    } while (0)
