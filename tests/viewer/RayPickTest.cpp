// fusion/RayPick: the pixel ray follows the renderer's convention (rows top-down), the first
// opaque hit lies on the surface the transfer function makes opaque, clip planes and crop box
// move it, transparent layers and rays that miss give nothing, planes are hit where they lie.
#include "fusion/RayPick.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace phasecast;
using namespace phasecast::fusion;

namespace {

// A 40^3 uint16 volume centred on the origin (1 mm voxels): 40000 inside a sphere of radius
// 10 mm, 0 outside; the transfer function steps from transparent to opaque at 20000, so the
// opaque surface is the sphere.
Scene sphereScene() {
    auto seq = std::make_shared<VolumeSequence>();
    seq->geometry.dims = {40, 40, 40};
    seq->geometry.origin = dvec3(-19.5);
    seq->scalarType = ScalarType::UInt16;
    auto data = std::make_shared<std::vector<std::byte>>(40 * 40 * 40 * 2);
    auto* v = reinterpret_cast<std::uint16_t*>(data->data());
    for (int z = 0; z < 40; ++z)
        for (int y = 0; y < 40; ++y)
            for (int x = 0; x < 40; ++x)
                v[(z * 40 + y) * 40 + x] = glm::length(dvec3(x, y, z) - dvec3(19.5)) < 10.0 ? 40000 : 0;
    seq->frames.push_back(data);
    seq->setEvenPhases();
    Scene scene;
    VolumeLayer layer;
    layer.name = "sphere";
    layer.sequence = seq;
    layer.transferFunction.points = {{0, {1, 1, 1, 0}}, {19999, {1, 1, 1, 0}}, {20001, {1, 1, 1, 1}}, {40000, {1, 1, 1, 1}}};
    scene.volumes.push_back(layer);
    scene.camera.eye = {0, -100, 0};
    scene.camera.target = {0, 0, 0};
    scene.camera.up = {0, 0, 1};
    return scene;
}

constexpr ivec2 Viewport{101, 101};
const dvec2 Centre{50, 50};

}  // namespace

TEST(RayPick, CentrePixelRayRunsFromTheEyeToTheTarget) {
    const Scene scene = sphereScene();
    const PickRay ray = rayThroughPixel(scene.camera, Viewport, Centre);
    EXPECT_NEAR(glm::length(ray.origin - scene.camera.eye), 0.0, 1e-12);
    EXPECT_NEAR(ray.direction.y, 1.0, 1e-12);
    // Rows run top-down: a row above the centre looks up (+z, superior), a column to the right
    // looks to the camera's right (facing the patient from the front: +x, the patient's left).
    EXPECT_GT(rayThroughPixel(scene.camera, Viewport, {50, 20}).direction.z, 0.0);
    EXPECT_GT(rayThroughPixel(scene.camera, Viewport, {80, 50}).direction.x, 0.0);
}

TEST(RayPick, FirstOpaqueHitIsOnTheSphereSurface) {
    const Scene scene = sphereScene();
    const SceneFrame frame = frameAt(scene, 0.0);
    const auto hit = pickVolume(scene, frame, 0, rayThroughPixel(scene.camera, Viewport, Centre));
    ASSERT_TRUE(hit);
    // Within a ray step (0.5 mm) and half a voxel of trilinear blur of the surface at y = -10.
    EXPECT_NEAR(hit->world.y, -10.0, 1.0);
    EXPECT_NEAR(hit->world.x, 0.0, 1e-9);
    EXPECT_NEAR(hit->distanceMm, 90.0, 1.0);
    for (const dvec2 pixel : {dvec2{50, 44}, dvec2{55, 47}, dvec2{47, 53}}) {
        const auto off = pickVolume(scene, frame, 0, rayThroughPixel(scene.camera, Viewport, pixel));
        ASSERT_TRUE(off);
        EXPECT_NEAR(glm::length(off->world), 10.0, 1.0);
    }
}

TEST(RayPick, ClipPlaneAndCropBoxMoveTheHit) {
    Scene scene = sphereScene();
    scene.clipPlanes.push_back({{0, -5, 0}, {0, 1, 0}, true});
    const PickRay ray = rayThroughPixel(scene.camera, Viewport, Centre);
    auto hit = pickVolume(scene, frameAt(scene, 0.0), 0, ray);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->world.y, -5.0, 0.6);
    scene.clipPlanes.clear();
    scene.cropBox = {{-20, 2, -20}, {20, 20, 20}, true};
    hit = pickVolume(scene, frameAt(scene, 0.0), 0, ray);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->world.y, 2.0, 0.6);
}

TEST(RayPick, ALayersOwnClippingMovesItsHitAsTheRendererCutsIt) {
    Scene scene = sphereScene();
    scene.volumes[0].clipping.planes.push_back({{0, -5, 0}, {0, 1, 0}, true});
    const PickRay ray = rayThroughPixel(scene.camera, Viewport, Centre);
    auto hit = pickVolume(scene, frameAt(scene, 0.0), 0, ray);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->world.y, -5.0, 0.6);
    scene.volumes[0].clipping.planes.clear();
    scene.volumes[0].clipping.cropBox = {{-20, 3, -20}, {20, 20, 20}, true};
    hit = pickVolume(scene, frameAt(scene, 0.0), 0, ray);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->world.y, 3.0, 0.6);
}

TEST(RayPick, MissesAndTransparentLayersGiveNothing) {
    Scene scene = sphereScene();
    EXPECT_FALSE(pickVolume(scene, frameAt(scene, 0.0), 0, rayThroughPixel(scene.camera, Viewport, {0, 0})));
    scene.volumes[0].opacity = 0.0;
    EXPECT_FALSE(pickVolume(scene, frameAt(scene, 0.0), 0, rayThroughPixel(scene.camera, Viewport, Centre)));
    scene.volumes[0].opacity = 1.0;
    scene.volumes[0].visible = false;
    EXPECT_FALSE(pickVolume(scene, frameAt(scene, 0.0), 0, rayThroughPixel(scene.camera, Viewport, Centre)));
}

TEST(RayPick, PlaneIsHitWhereItLies) {
    Scene scene = sphereScene();
    // A 20 x 20 mm frame in the plane y = 30, facing the camera.
    auto images = std::make_shared<VolumeSequence>();
    images->geometry.dims = {20, 20, 1};
    images->geometry.origin = {-9.5, 30, -9.5};
    images->geometry.direction = dmat3(dvec3(1, 0, 0), dvec3(0, 0, 1), dvec3(0, -1, 0));
    images->frames.push_back(std::make_shared<std::vector<std::byte>>(400, std::byte{200}));
    images->setEvenPhases();
    PlaneLayer plane;
    plane.name = "plane";
    plane.images = images;
    scene.planes.push_back(plane);
    const SceneFrame frame = frameAt(scene, 0.0);
    const auto hit = pickPlane(scene, frame, 0, rayThroughPixel(scene.camera, Viewport, {52, 48}));
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->world.y, 30.0, 1e-6);
    EXPECT_NEAR(hit->distanceMm, 130.0, 0.5);
    // Outside the frame's rectangle: no hit.
    EXPECT_FALSE(pickPlane(scene, frame, 0, rayThroughPixel(scene.camera, Viewport, {0, 0})));
}
