// Issue 24: every JSON file phasecast reads goes through io::parseJsonText, which refuses arrays
// and objects nested deeper than io::MaxJsonDepth while it parses. 150 000 levels crashed the
// batch manifest (a recursive copy and merge_patch after the parser); here every reader of a
// JSON file refuses that depth with an InputError naming the file, and the bound is exact.
#include "io/InputError.h"
#include "io/JsonFields.h"
#include "io/scene/PhaseTransformList.h"
#include "io/scene/PlanePosesFile.h"
#include "io/scene/SceneFile.h"
#include "io/scene/SlicerMarkups.h"
#include "io/scene/TransferFunctionFile.h"
#include "support/TestData.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>

using namespace phasecast;
namespace fs = std::filesystem;

namespace {
// {"k": [[[...]]]}: an object holding `arrays` nested arrays.
std::string nested(std::size_t arrays) { return "{\"k\": " + std::string(arrays, '[') + std::string(arrays, ']') + "}"; }
}  // namespace

TEST(JsonDepth, TheBoundIsExactAndNamesWhereItWasReached) {
    const fs::path file = "depth.json";
    EXPECT_NO_THROW(io::parseJsonText(nested(io::MaxJsonDepth - 1), file));  // the object and 63 arrays: 64 levels
    try {
        io::parseJsonText(nested(io::MaxJsonDepth), file);
        ADD_FAILURE() << "65 levels were accepted";
    } catch (const io::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("nested more than 64 levels"), std::string::npos) << e.what();
        EXPECT_EQ(e.field().rfind("/k/0/0/0", 0), 0u) << e.field();
    }
}

TEST(JsonDepth, EveryJsonReaderRefusesAHostileDepth) {
    const fs::path dir = test::scratchDir("json-depth");
    const fs::path file = dir / "deep.json";
    std::ofstream(file) << nested(150000);
    const std::vector<std::pair<const char*, std::function<void()>>> readers{
        {"scene", [&] { io::readScene(file); }},
        {"markups", [&] { io::readSlicerMarkups(file); }},
        {"plane poses", [&] { io::readPlanePoses(file); }},
        {"phase transform list", [&] { io::readPhaseTransformList(file); }},
        {"transfer function", [&] { io::readTransferFunctionFile(file); }},
    };
    for (const auto& [name, read] : readers) {
        try {
            read();
            ADD_FAILURE() << name << " accepted it";
        } catch (const io::InputError& e) {
            EXPECT_NE(std::string(e.what()).find("nested more than"), std::string::npos) << name << ": " << e.what();
            EXPECT_EQ(e.file(), file) << name;
        }
    }
}
