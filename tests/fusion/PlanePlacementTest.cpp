// Placing a plane its file does not place (fusion/PlanePlacement.h): the fan's centre lands on
// the cursor, the pose is rigid, and each echo view has the geometry it is named for, laid out
// from a short-axis stack with an oblique, left-handed sform as ACDC's.
#include "fusion/PlanePlacement.h"
#include "fusion/Scene.h"

#include <gtest/gtest.h>

using namespace phasecast;

namespace {

// A short-axis stack: thick slices (10 mm) along an oblique long axis, as ACDC's sforms are
// (left-handed: the slice axis is the negated cross product of the in-plane axes).
fusion::VolumeGeometry shortAxisStack() {
    fusion::VolumeGeometry g;
    g.dims = {100, 95, 7};
    g.spacing = {1.5, 1.5, 10.0};
    const dvec3 longAxis = glm::normalize(dvec3(-0.6, 0.5, 0.62));  // towards the base: right, posterior, superior
    const dvec3 columns = glm::normalize(glm::cross(longAxis, dvec3(0.0, 0.0, 1.0)));
    const dvec3 rows = glm::cross(longAxis, columns);
    g.direction = dmat3(columns, rows, -longAxis);  // left-handed, the slices run towards the apex
    g.origin = {-40.0, 12.0, 30.0};
    return g;
}

fusion::VolumeGeometry echoImage() {
    fusion::VolumeGeometry g;
    g.dims = {600, 430, 1};
    g.spacing = {0.372, 0.372, 1.0};
    return g;
}

void expectRigid(const dmat3& m) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(glm::dot(m[i], m[j]), i == j ? 1.0 : 0.0, 1e-12) << i << "," << j;
    EXPECT_NEAR(glm::determinant(m), 1.0, 1e-12);
}

}  // namespace

TEST(PlanePlacement, TheFanCentreLandsOnTheCursorAndThePoseIsRigid) {
    const fusion::VolumeGeometry mr = shortAxisStack(), image = echoImage();
    fusion::Sector fan;
    fan.apexPixel = {300.0, 3.5};
    fan.halfAngleDegrees = 40.0;
    fan.nearMm = 0.0;
    fan.farMm = 353.0 * 0.372;
    const dvec3 cursor(12.0, -30.0, 55.0);
    for (fusion::EchoView view : fusion::kEchoViews) {
        const dmat4 pose = fusion::placePlane(image, &fan, mr, cursor, view);
        expectRigid(dmat3(pose));
        // The middle of the fan's axis, halfway to its far arc: 176.5 pixels below the apex.
        const dvec3 centre = transformPoint(pose, dvec3(300.0 * 0.372, (3.5 + 176.5) * 0.372, 0.0));
        EXPECT_LT(glm::distance(centre, cursor), 1e-9) << fusion::echoViewName(view);
        // Without a fan: the image's centre.
        const dmat4 plain = fusion::placePlane(image, nullptr, mr, cursor, view);
        EXPECT_LT(glm::distance(transformPoint(plain, dvec3(299.5 * 0.372, 214.5 * 0.372, 0.0)), cursor), 1e-9);
        EXPECT_EQ(fusion::parseEchoView(fusion::echoViewName(view)), view);
    }
    EXPECT_FALSE(fusion::parseEchoView("apical"));
}

TEST(PlanePlacement, EachEchoViewHasTheGeometryItIsNamedFor) {
    const fusion::VolumeGeometry mr = shortAxisStack();
    const dvec3 slice = glm::normalize(mr.direction[2]);
    const dvec3 baseward = -slice;  // the stack runs towards the apex
    const auto axes = [&](fusion::EchoView v) { return fusion::echoViewAxes(mr, v); };
    for (fusion::EchoView v : fusion::kEchoViews) expectRigid(axes(v));
    // Acquired: the MR's own rows and columns.
    EXPECT_NEAR(glm::dot(axes(fusion::EchoView::Acquired)[0], mr.direction[0]), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(axes(fusion::EchoView::Acquired)[1], mr.direction[1]), 1.0, 1e-12);
    // Parasternal short axis: the slice plane, depth towards posterior, the patient's left on the right.
    const dmat3 psax = axes(fusion::EchoView::ParasternalShort);
    EXPECT_NEAR(std::abs(glm::dot(psax[2], slice)), 1.0, 1e-12);
    EXPECT_GT(psax[1].y, 0.0) << "depth runs posterior";
    EXPECT_GT(psax[0].x, 0.0) << "the patient's left on the right";
    // Long-axis views hold the long axis.
    const dmat3 plax = axes(fusion::EchoView::ParasternalLong), a4c = axes(fusion::EchoView::Apical4),
                a2c = axes(fusion::EchoView::Apical2);
    EXPECT_NEAR(glm::dot(plax[0], baseward), 1.0, 1e-12) << "parasternal long axis: the base on the right";
    EXPECT_GT(plax[1].y, 0.0) << "parasternal long axis: depth runs posterior";
    EXPECT_NEAR(glm::dot(a4c[1], baseward), 1.0, 1e-12) << "apical: depth from the apex to the base";
    EXPECT_NEAR(glm::dot(a2c[1], baseward), 1.0, 1e-12);
    // The two apical planes are square to each other; the four-chamber one holds the line from
    // the right ventricle (right, anterior) to the left one, the left ventricle on the right.
    EXPECT_NEAR(glm::dot(a4c[2], a2c[2]), 0.0, 1e-12);
    const dvec3 rvToLv = glm::normalize(dvec3(1.0, 1.0, 0.0));
    const dvec3 inShortAxis = glm::normalize(rvToLv - glm::dot(rvToLv, slice) * slice);
    EXPECT_NEAR(glm::dot(a4c[0], inShortAxis), 1.0, 1e-12);
    EXPECT_LT(a2c[0].y, 0.0) << "apical two-chamber: the anterior wall on the right";
}

TEST(PlanePlacement, OnlyPlanesWithoutAPoseOrAPlaceOfTheirOwnArePlaced) {
    fusion::Scene scene;
    fusion::VolumeLayer mr;
    auto seq = std::make_shared<fusion::VolumeSequence>();
    seq->geometry = shortAxisStack();
    seq->frames = {std::make_shared<const std::vector<std::byte>>(seq->geometry.voxelCount())};
    seq->framePhases = {0.0};
    mr.sequence = seq;
    scene.volumes.push_back(mr);
    fusion::PlaneLayer echo;
    auto images = std::make_shared<fusion::VolumeSequence>();
    images->geometry = echoImage();
    images->frames = {std::make_shared<const std::vector<std::byte>>(images->geometry.voxelCount())};
    images->framePhases = {0.0};
    echo.images = images;
    scene.planes.push_back(echo);
    EXPECT_TRUE(fusion::needsPlacement(scene.planes[0]));
    fusion::placePlaneAtCursor(scene, 0, fusion::EchoView::Apical4);
    ASSERT_EQ(scene.planes[0].worldFromImage.size(), 1u);
    EXPECT_FALSE(fusion::needsPlacement(scene.planes[0])) << "it has a pose now";
    // The cursor unset: the reference grid's centre.
    const auto [lo, hi] = mr.sequence->geometry.worldBounds();
    const dvec3 centre = transformPoint(scene.planes[0].worldFromImage[0], dvec3(299.5 * 0.372, 214.5 * 0.372, 0.0));
    EXPECT_LT(glm::distance(centre, 0.5 * (lo + hi)), 1e-9);
    // An image its file places (an oblique NIfTI plane) keeps its own geometry.
    auto placed = std::make_shared<fusion::VolumeSequence>(*images);
    placed->geometry.origin = {1.0, 2.0, 3.0};
    fusion::PlaneLayer own;
    own.images = placed;
    EXPECT_FALSE(fusion::needsPlacement(own));
    own.images = images;
    own.tracking.enabled = true;
    EXPECT_FALSE(fusion::needsPlacement(own)) << "a tracked plane is placed by its tracking";
    own.tracking.enabled = false;
    EXPECT_TRUE(fusion::needsPlacement(own));
    own.registration.phases = {0.0};
    own.registration.referenceFromModality = {glm::translate(dmat4(1.0), dvec3(130.0, 100.0, 0.0))};
    EXPECT_FALSE(fusion::needsPlacement(own)) << "an older session's nudges place it";
}
