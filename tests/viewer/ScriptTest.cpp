// The viewer's script syntax: commands split on ';' and new lines, arguments checked by count,
// unknown commands refused with a usage error (exit 2) before a window opens.
#include "Options.h"
#include "viewer/Landmarking.h"
#include "viewer/Script.h"

#include <gtest/gtest.h>

using namespace phasecast;
using namespace phasecast::app;

TEST(ViewerScript, SplitsCommandsAndArguments) {
    const auto cmds = parseScript("pause; phase 0.25;opacity 1 0.5\nstep +1 ;; save out.json overwrite");
    ASSERT_EQ(cmds.size(), 5u);
    EXPECT_EQ(cmds[0].name, "pause");
    EXPECT_EQ(cmds[1].name, "phase");
    ASSERT_EQ(cmds[2].args.size(), 2u);
    EXPECT_EQ(cmds[2].args[1], "0.5");
    EXPECT_EQ(cmds[3].args[0], "+1");
    EXPECT_EQ(cmds[4].args[1], "overwrite");
}

TEST(ViewerScript, RefusesUnknownCommandsAndWrongArity) {
    EXPECT_THROW(parseScript("pause; fly 3"), UsageError);
    EXPECT_THROW(parseScript("opacity 1"), UsageError);
    EXPECT_THROW(parseScript("pause now"), UsageError);
    EXPECT_NO_THROW(parseScript(""));
    EXPECT_FALSE(scriptCommandHelp().empty());
}

// One table holds each command's name, word counts, help and handler: the parser refuses with
// its usage line, the help lists every entry once, sorted by name.
TEST(ViewerScript, OneTableForNamesCountsHelpAndHandlers) {
    const auto& table = scriptCommands();
    const auto& help = scriptCommandHelp();
    ASSERT_EQ(help.size(), table.size());
    for (const ScriptCommandEntry& e : table) {
        EXPECT_EQ(findScriptCommand(e.name), &e) << e.name;
        EXPECT_NE(e.run, nullptr) << e.name;
        EXPECT_LE(e.minArgs, e.maxArgs) << e.name;
        EXPECT_EQ(std::string(e.usage).rfind(std::string(e.name) + " ", 0), 0u) << e.usage;
    }
    for (std::size_t i = 1; i < help.size(); ++i)
        EXPECT_LT(help[i - 1].substr(0, help[i - 1].find(' ')), help[i].substr(0, help[i].find(' ')));
    EXPECT_EQ(findScriptCommand("fly"), nullptr);
    try {
        parseScript("pause; fly 3");
        ADD_FAILURE() << "fly was accepted";
    } catch (const UsageError& e) {
        EXPECT_STREQ(e.what(), "--script: unknown command 'fly' (see docs/USER_GUIDE.md)");
    }
    try {
        parseScript("opacity 1");
        ADD_FAILURE() << "opacity with one word was accepted";
    } catch (const UsageError& e) {
        EXPECT_STREQ(e.what(), "--script: 'opacity 1': expected opacity M X               opacity of modality M (index or name) to X");
    }
}

TEST(ViewerLandmarks, FitRecoversAKnownShiftWithHeldOutTargets) {
    Landmarking l;
    const dvec3 shift{3, -2, 5};
    const dvec3 points[] = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {0, 0, 10}, {5, 5, 5}};
    for (int i = 0; i < 5; ++i) l.pairs.push_back({0.0, points[i] + shift, points[i], i == 4});
    ASSERT_TRUE(l.fit()) << l.message;
    EXPECT_NEAR(l.freMm, 0.0, 1e-9);
    EXPECT_NEAR(l.treMm, 0.0, 1e-9);
    EXPECT_NEAR(glm::length(transformPoint(l.fitted->at(0.3), {1, 2, 3}) - (dvec3{1, 2, 3} + shift)), 0.0, 1e-9);
    // A wrong target shows in the TRE only.
    l.pairs[4].reference += dvec3(0, 0, 2);
    ASSERT_TRUE(l.fit());
    EXPECT_NEAR(l.freMm, 0.0, 1e-9);
    EXPECT_NEAR(l.treMm, 2.0, 1e-9);
    l.pairs.resize(2);
    EXPECT_FALSE(l.fit());
    EXPECT_FALSE(l.message.empty());
}
