// Undo and redo of the viewer's measurement edits (apps/viewer/MeasuringTool.h): each edit
// keeps the list as it was, undo puts it back and redo replays it, a new edit forgets what could
// be redone, and only the last Limit edits are kept.
#include "viewer/MeasuringTool.h"

#include <gtest/gtest.h>

using namespace phasecast;
using app::MeasurementHistory;
using fusion::Measurement;
using fusion::MeasurementKind;

namespace {
Measurement line(const std::string& name, double length) {
    return {name, MeasurementKind::Distance, false, {{0.0, {{0, 0, 0}, {length, 0, 0}}}}};
}
}  // namespace

TEST(MeasurementHistory, UndoRedoAndANewEditForgetsTheRedo) {
    MeasurementHistory h;
    std::vector<Measurement> list;
    EXPECT_FALSE(h.undo(list));
    auto before = list;
    list.push_back(line("D1", 40));
    h.record(before, "measure D1");
    before = list;
    list.push_back(line("D2", 27));
    h.record(before, "measure D2");
    EXPECT_EQ(h.undoName(), "measure D2");
    ASSERT_TRUE(h.undo(list));
    EXPECT_EQ(list, std::vector<Measurement>{line("D1", 40)});
    EXPECT_EQ(h.redoName(), "measure D2");
    ASSERT_TRUE(h.redo(list));
    EXPECT_EQ(list, (std::vector<Measurement>{line("D1", 40), line("D2", 27)}));
    ASSERT_TRUE(h.undo(list));
    ASSERT_TRUE(h.undo(list));
    EXPECT_TRUE(list.empty());
    EXPECT_FALSE(h.undo(list));
    ASSERT_TRUE(h.redo(list));
    before = list;
    list.clear();
    h.record(before, "delete D1");
    EXPECT_FALSE(h.canRedo()) << "a new edit forgets what could be redone";
    ASSERT_TRUE(h.undo(list));
    EXPECT_EQ(list, std::vector<Measurement>{line("D1", 40)});
}

TEST(MeasurementHistory, KeepsTheLastLimitEdits) {
    MeasurementHistory h;
    std::vector<Measurement> list;
    for (std::size_t i = 0; i < MeasurementHistory::Limit + 10; ++i) {
        auto before = list;
        list.push_back(line("D" + std::to_string(i + 1), 1.0 + double(i)));
        h.record(before, "measure D" + std::to_string(i + 1));
    }
    std::size_t undone = 0;
    while (h.undo(list)) ++undone;
    EXPECT_EQ(undone, MeasurementHistory::Limit);
    EXPECT_EQ(list.size(), 10u) << "the first 10 edits are beyond the history";
}
