// The default camera (fusion/DefaultScene.h): a single image (one slice over time, a tracked
// ultrasound frame) is seen along its normal with rows down and columns right, as acquired, as
// a thick-slice stack is seen along its slice axis; the reference of a scene without a camera
// gets the same rule (a plane-only scene: its first frame's pose); a near-isotropic volume is
// seen from the anterior.
#include "fusion/DefaultScene.h"
#include "support/DefaultSceneVolumes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace phasecast;
using namespace phasecast::fusion;
using namespace phasecast::test;

TEST(DefaultView, ASingleImageIsSeenAlongItsNormalRowsDownColumnsRight) {
    // A cine slice (10 mm thick, 1 mm pixels) on an oblique plane, and a tracked ultrasound
    // frame as `render` reads it (1 mm everywhere, identity): both were seen edge-on.
    for (const auto& [direction, spacing] : {std::pair{obliqueDirection(35.0, {0.4, 1.0, 0.2}), dvec3(1.0, 1.0, 10.0)},
                                             std::pair{dmat3(1.0), dvec3(1.0)}}) {
        const auto seq = singleImage(direction, spacing);
        const Scene scene = sceneForVolume(seq);
        const ScreenAxes s = screenAxes(scene.camera);
        const VolumeGeometry& g = seq->geometry;
        EXPECT_GT(glm::dot(s.forward, glm::normalize(glm::cross(g.direction[0], g.direction[1]))), 1.0 - 1e-9)
            << "looks along the image normal (columns x rows: into the screen)";
        EXPECT_GT(glm::dot(s.right, g.direction[0]), 1.0 - 1e-9) << "columns run right";
        EXPECT_GT(glm::dot(s.up, -g.direction[1]), 1.0 - 1e-9) << "rows run down";
        // At the image's centre, and far enough for the whole image to fit.
        const auto [lo, hi] = g.worldBounds();
        EXPECT_LT(glm::distance(scene.camera.target, 0.5 * (lo + hi)), 1e-9);
        const double halfHeight = scene.camera.distance() * std::tan(glm::radians(scene.camera.fovYDegrees) * 0.5);
        EXPECT_GE(halfHeight, 0.5 * g.dims.x * g.spacing.x);
    }
}

TEST(DefaultView, AMirroredSingleImageStillShowsColumnsRightAndRowsDown) {
    // A left-handed grid (its third axis against columns x rows) is the same image: the view
    // must not flip it.
    dmat3 d = obliqueDirection(20.0, {1.0, 0.3, 0.0});
    d[2] = -d[2];
    const auto seq = singleImage(d, dvec3(0.8, 0.8, 6.0));
    const ScreenAxes s = screenAxes(sceneForVolume(seq).camera);
    EXPECT_GT(glm::dot(s.right, d[0]), 1.0 - 1e-9);
    EXPECT_GT(glm::dot(s.up, -d[1]), 1.0 - 1e-9);
}

TEST(DefaultView, SliceAxisOfEachKindOfGrid) {
    VolumeGeometry g;
    g.dims = {100, 95, 7};
    g.spacing = {1.5625, 1.5625, 10.0};  // ACDC: a stack of thick slices
    EXPECT_EQ(sliceAxis(g), 2);
    g.dims = {100, 95, 1};
    g.spacing = {1.0, 10.0, 1.0};  // one image, whatever its spacing says
    EXPECT_EQ(sliceAxis(g), 2);
    g.dims = {1, 95, 80};  // one sagittal image
    EXPECT_EQ(sliceAxis(g), 0);
    g.dims = {64, 64, 64};
    g.spacing = {0.4, 0.4, 0.5};  // a near-isotropic volume: no slice axis, the anterior view
    EXPECT_EQ(sliceAxis(g), std::nullopt);
    g.spacing = {0.4, 2.0, 0.5};
    EXPECT_EQ(sliceAxis(g), 1);
}

TEST(DefaultView, ASceneWithoutACameraLooksAlongItsReferenceStack) {
    // ACDC-like short-axis stack (7 thick slices) with a plane beside it: the reference's slice
    // axis, not the anterior view (which shows the stack as a slab); fitted to both layers.
    VolumeGeometry g;
    g.dims = {40, 38, 7};
    g.spacing = {1.5, 1.5, 10.0};
    g.direction = obliqueDirection(25.0, {0.0, 1.0, 1.0});
    Scene scene;
    VolumeLayer mr;
    mr.sequence = floatVolume(g, [](ivec3 i) { return 100.0 + i.x; });
    scene.volumes.push_back(mr);
    PlaneLayer echo;
    echo.images = singleImage(dmat3(1.0), dvec3(0.3, 0.3, 1.0));
    echo.worldFromImage = {glm::translate(dmat4(1.0), dvec3(30.0, 0.0, 0.0))};
    scene.planes.push_back(echo);
    const Camera c = defaultCamera(scene);
    const ScreenAxes s = screenAxes(c);
    EXPECT_GT(glm::dot(s.forward, g.direction[2]), 1.0 - 1e-9);
    EXPECT_GT(glm::dot(s.up, -g.direction[1]), 1.0 - 1e-9);
    const auto [lo, hi] = scene.worldBounds();
    EXPECT_LT(glm::distance(c.target, 0.5 * (lo + hi)), 1e-9) << "fitted to every layer";
    // The same rule as the volume opened on its own.
    const Camera alone = sceneForVolume(mr.sequence).camera;
    EXPECT_LT(glm::distance(screenAxes(alone).forward, s.forward), 1e-12);
    EXPECT_LT(glm::distance(screenAxes(alone).up, s.up), 1e-12);
}

TEST(DefaultView, APlaneOnlySceneIsSeenAlongItsFirstFramesPose) {
    // A tracked sweep: every frame has its own pose. The first frame is seen face-on.
    Scene scene;
    PlaneLayer sweep;
    sweep.images = singleImage(dmat3(1.0), dvec3(0.08, 0.08, 1.0), 4);
    for (int k = 0; k < 4; ++k)
        sweep.worldFromImage.push_back(glm::translate(dmat4(1.0), dvec3(0.0, 0.0, 3.0 * k)) *
                                       glm::rotate(dmat4(1.0), glm::radians(60.0 + 10.0 * k), glm::normalize(dvec3(1.0, 0.2, 0.4))));
    scene.planes.push_back(sweep);
    const ScreenAxes s = screenAxes(defaultCamera(scene));
    const dmat3 first(sweep.worldFromImage[0]);
    EXPECT_GT(glm::dot(s.forward, first[2]), 1.0 - 1e-9);
    EXPECT_GT(glm::dot(s.right, first[0]), 1.0 - 1e-9);
    EXPECT_GT(glm::dot(s.up, -first[1]), 1.0 - 1e-9);
}

TEST(DefaultView, ANearIsotropicVolumeIsSeenFromTheAnterior) {
    VolumeGeometry g;
    g.dims = {30, 30, 30};
    g.spacing = {1.0, 1.0, 1.2};
    const Scene scene = sceneForVolume(floatVolume(g, [](ivec3 i) { return 1.0 + i.x; }));
    EXPECT_GT(glm::dot(screenAxes(scene.camera).forward, dvec3(0.0, 1.0, 0.0)), 1.0 - 1e-12);  // LPS: anterior looks along +y
    EXPECT_GT(glm::dot(screenAxes(scene.camera).up, dvec3(0.0, 0.0, 1.0)), 1.0 - 1e-12);
}


TEST(DefaultView, EverySliceAxisShowsColumnsRightAndRowsDown) {
    // Thick slices across each index axis in turn (axial, sagittal, coronal stacks): the two
    // in-plane axes, the first as columns, the second as rows.
    for (int axis = 0; axis < 3; ++axis) {
        VolumeGeometry g;
        g.dims = {24, 22, 20};
        g.spacing = dvec3(1.2);
        g.spacing[axis] = 8.0;
        g.direction = obliqueDirection(15.0 + 10.0 * axis, {1.0, 0.5, -0.3});
        const ScreenAxes s = screenAxes(sceneForVolume(floatVolume(g, [](ivec3 i) { return 1.0 + i.x; })).camera);
        const int columns = axis == 0 ? 1 : 0, rows = axis == 2 ? 1 : 2;
        EXPECT_GT(std::abs(glm::dot(s.forward, g.direction[axis])), 1.0 - 1e-9) << "axis " << axis;
        EXPECT_GT(glm::dot(s.right, g.direction[columns]), 1.0 - 1e-9) << "axis " << axis;
        EXPECT_GT(glm::dot(s.up, -g.direction[rows]), 1.0 - 1e-9) << "axis " << axis;
    }
}
