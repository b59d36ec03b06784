// Undo and redo of landmark edits: every kind of edit (add, move, target, delete, clear, a
// drag in the table) is one step; undo walks back through them, redo forward, and a new edit
// after an undo forgets what could have been redone.
#include "viewer/Landmarking.h"

#include <gtest/gtest.h>

using namespace phasecast;
using app::LandmarkPair;

namespace {

const LandmarkPair a{0.0, {1, 2, 3}, {4, 5, 6}, false};
const LandmarkPair b{0.25, {-7, 8.5, 9}, {0.125, 1, 1}, false};
const LandmarkPair c{0.5, {10, 10, 10}, {20, 20, 20}, false};

}  // namespace

TEST(LandmarkHistory, UndoAndRedoWalkEveryKindOfEdit) {
    app::Landmarking l;
    EXPECT_FALSE(l.undo());
    EXPECT_FALSE(l.redo());
    l.addPair(a);
    l.addPair(b);
    l.movePoint(0, true, {1.5, 2.25, 3.125});
    l.setTarget(1, true);
    l.erasePair(0);
    std::vector<LandmarkPair> afterAll = l.pairs;
    ASSERT_EQ(afterAll.size(), 1u);
    EXPECT_TRUE(afterAll[0].target);
    EXPECT_EQ(l.history.undoName(), "delete pair 1");

    // Undo back to the start, one edit at a time.
    ASSERT_TRUE(l.undo());  // the delete
    ASSERT_EQ(l.pairs.size(), 2u);
    EXPECT_EQ(l.pairs[0].reference, dvec3(1.5, 2.25, 3.125));
    ASSERT_TRUE(l.undo());  // the target
    EXPECT_FALSE(l.pairs[1].target);
    ASSERT_TRUE(l.undo());  // the move
    EXPECT_EQ(l.pairs[0], a);
    ASSERT_TRUE(l.undo());  // add b
    EXPECT_EQ(l.pairs, std::vector<LandmarkPair>{a});
    ASSERT_TRUE(l.undo());  // add a
    EXPECT_TRUE(l.pairs.empty());
    EXPECT_FALSE(l.undo());
    EXPECT_TRUE(l.pairs.empty());

    // Redo replays them all.
    for (int i = 0; i < 5; ++i) ASSERT_TRUE(l.redo()) << i;
    EXPECT_FALSE(l.redo());
    EXPECT_EQ(l.pairs, afterAll);

    // A new edit after an undo drops the redo branch.
    ASSERT_TRUE(l.undo());
    ASSERT_TRUE(l.undo());
    l.addPair(c);
    EXPECT_FALSE(l.history.canRedo());
    ASSERT_EQ(l.pairs.size(), 3u);
    EXPECT_EQ(l.pairs[2], c);
    EXPECT_FALSE(l.pairs[1].target);
}

TEST(LandmarkHistory, ClearAndTableDragsAreOneStepEachAndNoOpsAreNone) {
    app::Landmarking l;
    l.addPair(a);
    l.addPair(b);
    // A drag over several frames, as the table does: one step from its start to its end.
    l.beginEdit(l.pairs);
    l.pairs[1].modality.x += 0.1;
    l.pairs[1].modality.x += 0.1;
    l.endEdit("move pair 2");
    EXPECT_EQ(l.history.undoName(), "move pair 2");
    // Edits that change nothing are not steps.
    l.beginEdit(l.pairs);
    l.endEdit("move pair 1");
    l.setTarget(0, false);
    l.movePoint(0, false, a.modality);
    EXPECT_EQ(l.history.undoName(), "move pair 2");
    l.clearPairs();
    EXPECT_TRUE(l.pairs.empty());
    ASSERT_TRUE(l.undo());  // the clear
    ASSERT_EQ(l.pairs.size(), 2u);
    EXPECT_NEAR(l.pairs[1].modality.x, b.modality.x + 0.2, 1e-12);
    ASSERT_TRUE(l.undo());  // the drag, whole
    EXPECT_EQ(l.pairs[1], b);
    EXPECT_THROW(l.erasePair(5), std::out_of_range);
    EXPECT_THROW(l.movePoint(2, true, {}), std::out_of_range);
}

TEST(LandmarkHistory, KeepsTheLastEditsOnly) {
    app::Landmarking l;
    for (std::size_t i = 0; i < app::LandmarkHistory::Limit + 10; ++i) l.addPair(a);
    std::size_t undone = 0;
    while (l.undo()) ++undone;
    EXPECT_EQ(undone, app::LandmarkHistory::Limit);
    EXPECT_EQ(l.pairs.size(), 10u);
}

TEST(LandmarkHistory, SelectingAnotherModalityStoresAndLoadsItsPairs) {
    fusion::Scene scene;
    for (const char* n : {"mr", "us3d"}) {
        fusion::VolumeLayer v;
        v.name = n;
        scene.volumes.push_back(v);
    }
    fusion::PlaneLayer p;
    p.name = "echo";
    scene.planes.push_back(p);
    scene.landmarks = {{"echo", 0.5, {9, 9, 9}, {8, 8, 8}, true}};
    app::Landmarking l;
    l.modality = 1;
    l.addPair(a);
    app::selectLandmarkModality(l, scene, 2);  // to the echo: us3d's pair is kept in the scene
    ASSERT_EQ(l.pairs.size(), 1u);
    EXPECT_EQ(l.pairs[0].reference, dvec3(9, 9, 9));
    EXPECT_TRUE(l.pairs[0].target);
    EXPECT_FALSE(l.history.canUndo()) << "the history belongs to the other modality's pairs";
    app::selectLandmarkModality(l, scene, 1);
    EXPECT_EQ(l.pairs, std::vector<LandmarkPair>{a});
    ASSERT_EQ(scene.landmarks.size(), 2u);
}
