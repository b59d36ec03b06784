// The layouts' orientation (issue 22, defect 3): a structure lies on the same side of the
// screen in the 3D view and in the slice view beside it, in every layout and for the default
// camera each layout gives (fusion::layoutCamera, applyLayout); a thick-slice stack is told
// apart from the grids whose reformats read (fusion::thickSliceStack). The 3D view's screen
// position is the camera's own perspective projection, the slice view's the pixel mapping the
// reslice pass and picking use (fusion::SliceGeometry), two computations.
#include "fusion/DefaultScene.h"
#include "fusion/SceneFrame.h"
#include "fusion/Views.h"
#include "support/DefaultSceneVolumes.h"

#include <gtest/gtest.h>

using namespace phasecast;
using namespace phasecast::fusion;
using namespace phasecast::test;

namespace {
// A cine short-axis stack as ACDC's headers place it: 10 mm slices over 1.5 mm pixels, rows
// running anterior (-y), a left-handed grid (its slices along +z, against columns x rows).
std::shared_ptr<VolumeSequence> shortAxisStack() {
    VolumeGeometry g;
    g.dims = {48, 40, 9};
    g.spacing = {1.5, 1.5, 10.0};
    g.direction = dmat3(dvec3(1, 0, 0), dvec3(0, -1, 0), dvec3(0, 0, 1));
    g.origin = {-30.0, 25.0, -40.0};
    return floatVolume(g, [](ivec3 i) { return 10.0 + i.x + i.y + i.z; }, 2);
}

// The sign of a world point's screen x (right) and y (up) against the view's centre.
ivec2 side(const dvec2& fromCentre) { return {fromCentre.x > 0 ? 1 : -1, fromCentre.y > 0 ? 1 : -1}; }

ivec2 sideIn3d(const Camera& c, const dvec3& p) {
    const ScreenAxes a = screenAxes(c);
    const dvec3 d = p - c.eye;
    const double depth = glm::dot(d, a.forward);
    EXPECT_GT(depth, 0.0) << "the point is in front of the camera";
    const dvec3 t = c.target - c.eye;  // the view's centre, as (0, 0)
    const double td = glm::dot(t, a.forward);
    return side({glm::dot(d, a.right) / depth - glm::dot(t, a.right) / td, glm::dot(d, a.up) / depth - glm::dot(t, a.up) / td});
}

ivec2 sideInSlice(const Scene& scene, ViewKind kind, const dvec3& p) {
    const ivec2 size(200, 160);
    const SliceGeometry g = sliceGeometry(scene, frameAt(scene, 0.0), ViewState{ViewSpec{kind}}, centredCursor(scene), size);
    const dvec2 pixel = g.pixelAt(p) - 0.5 * dvec2(size);
    return side({pixel.x, -pixel.y});  // pixel rows run down
}

// Points in the four quadrants around the stack's centre, off its mid-plane: the left
// ventricle's place and its mirror images.
std::vector<dvec3> markers(const VolumeSequence& s) {
    std::vector<dvec3> points;
    for (const ivec3 index : {ivec3(36, 10, 2), ivec3(10, 10, 6), ivec3(36, 30, 6), ivec3(10, 30, 2)})
        points.push_back(transformPoint(s.geometry.worldFromIndex(), dvec3(index)));
    return points;
}
}  // namespace

TEST(LayoutOrientation, TheThreeDViewAndTheSliceBesideItShowAStructureOnTheSameSide) {
    const auto seq = shortAxisStack();
    // The slice each layout's 3D view is compared with: the axial of the patient-axis layouts,
    // the acquired short axis of the others.
    const std::pair<LayoutKind, ViewKind> pairs[] = {{LayoutKind::TwoByTwo, ViewKind::Axial},
                                                     {LayoutKind::OnePlusThree, ViewKind::Axial},
                                                     {LayoutKind::Cardiac, ViewKind::Acquired},
                                                     {LayoutKind::OneByTwo, ViewKind::Acquired},
                                                     {LayoutKind::Single, ViewKind::Acquired}};
    for (const auto& [layout, slice] : pairs) {
        Scene scene = sceneForVolume(seq);
        applyLayout(scene, layout);
        for (const dvec3& p : markers(*seq)) {
            const ivec2 in3d = sideIn3d(scene.camera, p), inSlice = sideInSlice(scene, slice, p);
            EXPECT_EQ(in3d.x, inSlice.x) << layoutName(layout) << ": left/right of the 3D view and " << ViewSpec{slice}.name();
            EXPECT_EQ(in3d.y, inSlice.y) << layoutName(layout) << ": up/down of the 3D view and " << ViewSpec{slice}.name();
        }
    }
}

TEST(LayoutOrientation, TheShortAxisCutFollowsTheLayoutsCameraAndAMovedCameraStays) {
    const auto seq = shortAxisStack();
    const Scene opened = sceneForVolume(seq);
    ASSERT_EQ(opened.volumes[0].clipping.planes.size(), 1u) << "a short-axis stack opens cut at its middle slice";
    Scene scene = opened;
    applyLayout(scene, LayoutKind::TwoByTwo);
    const ScreenAxes axes = screenAxes(scene.camera);
    EXPECT_NEAR(axes.up.y, -1.0, 1e-9) << "anterior up, as the axial slice";
    EXPECT_NEAR(axes.right.x, 1.0, 1e-9) << "the patient's left on the right, as the axial slice";
    ASSERT_EQ(scene.volumes[0].clipping.planes.size(), 1u);
    const ClipPlane& cut = scene.volumes[0].clipping.planes[0];
    EXPECT_GT(glm::dot(glm::normalize(cut.normal), axes.forward), 1.0 - 1e-9) << "the cut keeps the far side of the new camera";
    EXPECT_NEAR(glm::dot(cut.point - opened.volumes[0].clipping.planes[0].point, axes.forward), 0.0, 1e-9) << "at the same slice";
    applyLayout(scene, LayoutKind::Cardiac);
    EXPECT_EQ(scene.camera, opened.camera) << "back to the acquired view";
    EXPECT_EQ(scene.volumes[0].clipping, opened.volumes[0].clipping);
    // A camera the user turned, and its cut, are the user's.
    scene.camera.orbit(30.0, 10.0);
    const Scene turned = scene;
    applyLayout(scene, LayoutKind::TwoByTwo);
    EXPECT_EQ(scene.camera, turned.camera);
    EXPECT_EQ(scene.volumes[0].clipping, turned.volumes[0].clipping);
    EXPECT_EQ(scene.workspace.layout, LayoutKind::TwoByTwo);
}

TEST(LayoutOrientation, ThickSliceStacksAreToldApartFromGridsWhoseReformatsRead) {
    EXPECT_TRUE(thickSliceStack(*shortAxisStack()));
    VolumeGeometry g;
    g.dims = {32, 32, 24};
    g.spacing = {1.0, 1.0, 2.5};  // anisotropic, but its reformats read
    EXPECT_FALSE(thickSliceStack(*floatVolume(g, [](ivec3) { return 1.0; })));
    g.spacing = {1.0, 1.0, 1.0};
    EXPECT_FALSE(thickSliceStack(*floatVolume(g, [](ivec3) { return 1.0; })));
    EXPECT_FALSE(thickSliceStack(*singleImage(dmat3(1.0), {1.0, 1.0, 10.0}))) << "a single image opens in a slice view";
    EXPECT_TRUE(hasThickSliceReference(sceneForVolume(shortAxisStack())));
    // The cardiac workspace: 3D and the acquired short axis, side by side.
    const std::vector<ViewSpec> views = defaultLayoutViews(LayoutKind::Cardiac, 0);
    ASSERT_EQ(views.size(), 2u);
    EXPECT_EQ(views[0].kind, ViewKind::ThreeD);
    EXPECT_EQ(views[1].kind, ViewKind::Acquired);
    EXPECT_EQ(parseLayout("cardiac"), LayoutKind::Cardiac);
    EXPECT_EQ(layoutRects(LayoutKind::Cardiac, {640, 400}).size(), 2u);
}
