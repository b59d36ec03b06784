// The viewer's landmark pairs go into the session (scene.landmarks, by modality name) and come
// back from it: a save replaces the edited modality's pairs and keeps another modality's.
#include "viewer/Landmarking.h"

#include <gtest/gtest.h>

using namespace phasecast;

namespace {

fusion::Scene namedScene() {
    fusion::Scene s;
    for (const char* n : {"mr", "us3d"}) {
        fusion::VolumeLayer v;
        v.name = n;
        s.volumes.push_back(v);
    }
    fusion::PlaneLayer p;
    p.name = "echo";
    s.planes.push_back(p);
    return s;
}

}  // namespace

TEST(LandmarkSession, PairsGoIntoTheSceneByNameAndComeBack) {
    fusion::Scene scene = namedScene();
    scene.landmarks = {{"us3d", 0.5, {9, 9, 9}, {8, 8, 8}, false}};
    app::Landmarking edited;
    edited.modality = 2;  // the echo plane (volumes first, then planes)
    edited.pairs = {{0.25, {1, 2, 3}, {4, 5, 6}, false}, {0.25, {7, 8, 9}, {1, 1, 1}, true}};
    app::storeLandmarks(edited, scene);
    ASSERT_EQ(scene.landmarks.size(), 3u);
    EXPECT_EQ(scene.landmarks[0].modality, "us3d");  // kept
    EXPECT_EQ(scene.landmarks[1].modality, "echo");
    EXPECT_EQ(scene.landmarks[2].moving, dvec3(1, 1, 1));
    EXPECT_TRUE(scene.landmarks[2].target);
    // Saving again replaces the echo's pairs instead of adding to them.
    edited.pairs.pop_back();
    app::storeLandmarks(edited, scene);
    EXPECT_EQ(scene.landmarks.size(), 2u);

    // Loading takes the first modality with pairs (us3d here) and selects it.
    app::Landmarking loaded;
    app::loadLandmarks(loaded, scene);
    EXPECT_EQ(loaded.modality, 1u);
    ASSERT_EQ(loaded.pairs.size(), 1u);
    EXPECT_EQ(loaded.pairs[0].phase, 0.5);
    EXPECT_EQ(loaded.pairs[0].reference, dvec3(9, 9, 9));
    EXPECT_EQ(loaded.pairs[0].modality, dvec3(8, 8, 8));
}
