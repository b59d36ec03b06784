// Landmark markers are drawn at the projected pixels in 3D and slice views: `phasecast render`
// of the phantom in a 2x2 layout (3D, axial, coronal, the short-axis plane) with known landmark
// pairs. The expected pixels are computed here from the camera's GL matrices (lookAt and
// perspective, not the ray basis the code projects with) and from each slice's screen axes; the
// markers' colours are asserted there, and where a landmark is more than half a slice off a
// view's plane (or behind the camera) the picture equals the one rendered with
// --no-annotations. The pure projection (fusion/LandmarkMarkers) is checked against the picking
// ray it inverts.
#include "support/ImageCompare.h"
#include "support/RunCommand.h"
#include "support/TestData.h"

#include "annotations/AnnotationContent.h"
#include "annotations/AnnotationLayout.h"
#include "fusion/LandmarkMarkers.h"
#include "fusion/RayPick.h"
#include "fusion/SceneFrame.h"
#include "fusion/Views.h"
#include "io/scene/SceneFile.h"
#include "io/video/PngWriter.h"
#include "render/LayoutRenderer.h"

#include <gtest/gtest.h>

#include <cstring>

using namespace phasecast;
using test::quoted;
namespace fs = std::filesystem;

namespace {

constexpr ivec2 PictureSize{800, 600};

struct Expected {
    const char* what;
    dvec2 pixel;  // in the whole picture, rows top-down
};

// Pixel (continuous) of a world point in a 3D view of `size` through the camera's GL matrices.
std::optional<dvec2> throughGlMatrices(const fusion::Camera& camera, ivec2 size, const dvec3& world) {
    const dvec4 clip = camera.clipFromView(double(size.x) / size.y) * camera.viewFromWorld() * dvec4(world, 1.0);
    if (clip.w <= 0.0) return std::nullopt;
    const dvec2 ndc = dvec2(clip) / clip.w;
    return dvec2((ndc.x + 1.0) * 0.5 * size.x, (1.0 - ndc.y) * 0.5 * size.y);
}

// The same without the test for the eye's side: where a point behind the camera would land if
// the projection forgot to leave it out (mirrored through the eye).
dvec2 mirroredThroughGlMatrices(const fusion::Camera& camera, ivec2 size, const dvec3& world) {
    const dvec4 clip = camera.clipFromView(double(size.x) / size.y) * camera.viewFromWorld() * dvec4(world, 1.0);
    const dvec2 ndc = dvec2(clip) / clip.w;
    return dvec2((ndc.x + 1.0) * 0.5 * size.x, (1.0 - ndc.y) * 0.5 * size.y);
}

// Pixel of a world point in a slice view from its screen axes: right and up in the world,
// the centre at the middle of the view, mmPerPixel.
dvec2 onSlice(const fusion::SliceGeometry& g, const dvec3& right, const dvec3& up, const dvec3& world) {
    const dvec3 d = world - g.centre;
    return 0.5 * dvec2(g.size) + dvec2(glm::dot(d, right), -glm::dot(d, up)) / g.mmPerPixel;
}

class LandmarkMarkers : public ::testing::Test {
protected:
    static inline fs::path root;
    static void SetUpTestSuite() {
        root = test::scratchDir("landmark-markers");
        const test::CommandResult r = test::runPhasecast("phantom --out " + quoted((root / "phantom").string()) + " --size 32 --phases 4");
        ASSERT_EQ(r.exitCode, 0) << r.output;
    }
    static fusion::RgbaImage render(const fs::path& scene, const std::string& name, const std::string& extra = "") {
        const fs::path out = root / name;
        const test::CommandResult r = test::runPhasecast("render " + quoted(scene.string()) + " --out " + quoted(out.string()) +
                                                         " --size 800x600 --phases 0 --quiet --overwrite " + extra);
        EXPECT_EQ(r.exitCode, 0) << r.output;
        return io::readPng(out / "phase_000.png");
    }
};

int maxChannelDifference(const std::uint8_t* p, const std::array<std::uint8_t, 3>& c) {
    return std::max({std::abs(p[0] - c[0]), std::abs(p[1] - c[1]), std::abs(p[2] - c[2])});
}

}  // namespace

TEST_F(LandmarkMarkers, AreDrawnAtTheProjectedPixelsIn3dAndSliceViews) {
    fusion::Scene scene = io::readScene(root / "phantom" / "scene.json");
    ASSERT_EQ(scene.planes.size(), 2u);
    ASSERT_EQ(scene.planes[1].name, "short axis");
    const fusion::VolumeGeometry& grid = scene.volumes[0].sequence->geometry;
    ASSERT_EQ(grid.direction, dmat3(1.0)) << "the expected slice thickness below assumes an axis-aligned MR";
    const double sz = grid.spacing.z, sy = grid.spacing.y;

    // The short-axis plane's own pose, then moved by a registration the markers must follow.
    const dvec3 shift(4.0, -3.0, 2.5);
    const fusion::SceneFrame unregistered = fusion::frameAt(scene, 0.0);
    const dmat4 ownWorldFromTexture = unregistered.planes.at(1).worldFromTexture;
    scene.planes[1].registration = {{0.0}, {glm::translate(dmat4(1.0), shift)}};
    const auto ownPoint = [&](double u, double v) { return transformPoint(ownWorldFromTexture, dvec3(u, v, 0.5)); };

    const dvec3 c = fusion::centredCursor(scene).world;
    scene.workspace.layout = fusion::LayoutKind::TwoByTwo;
    scene.workspace.views.clear();
    for (const char* v : {"3d", "axial", "coronal", "plane:1"}) scene.workspace.views.push_back({*fusion::ViewSpec::parse(v)});
    scene.workspace.cursor = fusion::WorldCursor{c};
    scene.playback.playing = false;
    scene.playback.phase = 0.0;
    const double otherPhase = scene.volumes[0].sequence->framePhases.at(2);
    // Close enough that 20 mm are tens of pixels in the 3D view, from an oblique side.
    const auto [lo, hi] = grid.worldBounds();
    scene.camera = fusion::Camera::standardView(fusion::AnatomicalView::Anterior, lo, hi);
    scene.camera.orbit(-30.0, 40.0);
    scene.camera.zoom(1.8);
    const fusion::Camera& cam = scene.camera;
    const dvec3 forward = glm::normalize(cam.target - cam.eye);
    const dvec3 behind = cam.eye - 40.0 * forward - 8.0 * glm::normalize(glm::cross(forward, cam.up));
    const std::string name = "short axis";
    scene.landmarks = {
        {name, 0.0, c + dvec3(20, 0, 0.3 * sz), ownPoint(0.40, 0.55), false},   // 1: 0.3 slice off the axial plane
        {name, 0.0, c + dvec3(-20, 0, 0.7 * sz), ownPoint(0.62, 0.40), false},  // 2: 0.7 slice off the axial plane
        {name, 0.0, c + dvec3(0, -20, 0), ownPoint(0.55, 0.68), true},          // 3: a target
        {name, otherPhase, c + dvec3(0, 0, 20), ownPoint(0.3, 0.3), false},     // 4: placed at another phase
        {name, 0.0, behind, ownPoint(0.7, 0.7), false},                         // 5: behind the camera
    };
    const fs::path file = root / "phantom" / "landmarks.json";
    io::writeScene(scene, file, io::Overwrite::Yes);

    const fusion::RgbaImage with = render(file, "with"), without = render(file, "without", "--no-annotations");
    ASSERT_EQ(with.width, PictureSize.x);
    ASSERT_EQ(with.height, PictureSize.y);

    const fusion::SceneFrame frame = fusion::frameAt(scene, 0.0);
    const std::vector<render::ViewRect> rects = render::layoutViewRects(scene.workspace.layout, PictureSize);
    ASSERT_EQ(rects.size(), 4u);
    const auto toPicture = [&](int view, dvec2 p) {
        const render::ViewRect& r = rects[view];
        return dvec2(r.origin.x + p.x, PictureSize.y - (r.origin.y + r.size.y) + p.y);
    };
    const auto slice = [&](int view) { return fusion::sliceGeometry(scene, frame, scene.workspace.views[view], {c}, rects[view].size); };
    const fusion::SliceGeometry axial = slice(1), coronal = slice(2), plane = slice(3);
    const dvec3 world[5] = {scene.landmarks[0].reference, scene.landmarks[1].reference, scene.landmarks[2].reference,
                            scene.landmarks[3].reference, behind};
    const dvec3 moving[3] = {ownPoint(0.40, 0.55) + shift, ownPoint(0.62, 0.40) + shift, ownPoint(0.55, 0.68) + shift};

    // Drawn: reference points (red) and the moving modality's (blue), at their pixels.
    std::vector<Expected> reference, movingDrawn, absent;
    for (int i = 0; i < 3; ++i) {
        const auto p = throughGlMatrices(cam, rects[0].size, world[i]);
        ASSERT_TRUE(p);
        reference.push_back({"3d reference", toPicture(0, *p)});
    }
    const auto m3d = throughGlMatrices(cam, rects[0].size, moving[0]);
    ASSERT_TRUE(m3d);
    movingDrawn.push_back({"3d moving 1", toPicture(0, *m3d)});
    // Axial: seen from the feet, screen right = +x (patient left), up = -y (anterior).
    const dvec3 axialRight(1, 0, 0), axialUp(0, -1, 0), coronalRight(1, 0, 0), coronalUp(0, 0, 1);
    reference.push_back({"axial 1 (0.3 slice off)", toPicture(1, onSlice(axial, axialRight, axialUp, world[0]))});
    reference.push_back({"axial 3 (target)", toPicture(1, onSlice(axial, axialRight, axialUp, world[2]))});
    absent.push_back({"axial 2 (0.7 slice off)", toPicture(1, onSlice(axial, axialRight, axialUp, world[1]))});
    absent.push_back({"axial 4 (20 mm off)", toPicture(1, onSlice(axial, axialRight, axialUp, world[3]))});
    // Coronal: from the front, right = +x, up = +z; pairs 1, 2 lie on it, 3 is 20 mm in front.
    reference.push_back({"coronal 1", toPicture(2, onSlice(coronal, coronalRight, coronalUp, world[0]))});
    reference.push_back({"coronal 2", toPicture(2, onSlice(coronal, coronalRight, coronalUp, world[1]))});
    ASSERT_GT(20.0, 0.5 * sy);
    absent.push_back({"coronal 3 (20 mm off)", toPicture(2, onSlice(coronal, coronalRight, coronalUp, world[2]))});
    // The plane view: the plane's own axes (image columns right, rows down), moved by the shift.
    const dvec3 planeRight = glm::normalize(dvec3(ownWorldFromTexture[0]));
    const dvec3 planeDown = dvec3(ownWorldFromTexture[1]);
    const dvec3 planeUp = -glm::normalize(planeDown - glm::dot(planeDown, planeRight) * planeRight);
    for (int i = 0; i < 3; ++i)
        movingDrawn.push_back({"plane moving", toPicture(3, onSlice(plane, planeRight, planeUp, moving[i]))});
    // Behind the eye: where a projection that forgot the eye's side would put it.
    ASSERT_FALSE(throughGlMatrices(cam, rects[0].size, behind));
    const dvec2 mirrored = mirroredThroughGlMatrices(cam, rects[0].size, behind);
    ASSERT_TRUE(mirrored.x > 0 && mirrored.y > 0 && mirrored.x < rects[0].size.x && mirrored.y < rects[0].size.y);
    absent.push_back({"3d behind the camera", toPicture(0, mirrored)});

    // The test's own geometry: markers apart (a label or a disc would hide another) and clear of
    // the annotation boxes drawn over them.
    const annotations::AnnotationFonts fonts;
    std::vector<annotations::Box> boxes;
    for (std::size_t v = 0; v < rects.size(); ++v) {
        const annotations::AnnotationLayout l = annotations::layoutAnnotations(fonts, PictureSize, rects[v], annotations::sceneAnnotations(scene, frame));
        for (const annotations::Box& b : l.all()) boxes.push_back(b);
    }
    std::vector<Expected> all = reference;
    all.insert(all.end(), movingDrawn.begin(), movingDrawn.end());
    all.insert(all.end(), absent.begin(), absent.end());
    for (std::size_t i = 0; i < all.size(); ++i) {
        for (const annotations::Box& b : boxes) ASSERT_FALSE(b.contains(int(all[i].pixel.x), int(all[i].pixel.y))) << all[i].what;
        for (std::size_t j = i + 1; j < all.size(); ++j)
            ASSERT_GT(glm::length(all[i].pixel - all[j].pixel), 20.0) << all[i].what << " at " << all[i].pixel.x << ", " << all[i].pixel.y << " / " << all[j].what << " at " << all[j].pixel.x << ", " << all[j].pixel.y;
    }

    const auto at = [](const fusion::RgbaImage& image, dvec2 p) { return image.at(int(std::floor(p.x)), int(std::floor(p.y))); };
    for (const Expected& e : reference)
        EXPECT_LE(maxChannelDifference(at(with, e.pixel), annotations::ReferenceLandmarkColour), 8)
            << e.what << " at " << e.pixel.x << ", " << e.pixel.y << ": " << test::writeFailureImages("landmark-markers", with, without);
    for (const Expected& e : movingDrawn)
        EXPECT_LE(maxChannelDifference(at(with, e.pixel), annotations::MovingLandmarkColour), 8) << e.what;
    for (const Expected& e : absent) EXPECT_EQ(std::memcmp(at(with, e.pixel), at(without, e.pixel), 3), 0) << e.what << " is not drawn";

    // Pair 4 was placed at another phase: a ring, its centre left as it was, its rim drawn.
    const dvec2 ring = toPicture(2, onSlice(coronal, coronalRight, coronalUp, world[3]));
    EXPECT_EQ(std::memcmp(at(with, ring), at(without, ring), 3), 0) << "the ring's centre";
    const float r = annotations::landmarkMarkerRadius(annotations::layoutAnnotations(fonts, PictureSize, rects[2], {}).fontPixels);
    int rim = 0;
    for (int k = 0; k < 16; ++k) {
        const double a = k * 3.14159265358979 / 8.0;
        const dvec2 q = ring + (r + 0.5) * dvec2(std::cos(a), std::sin(a));
        rim += std::memcmp(at(with, q), at(without, q), 3) != 0;
    }
    EXPECT_GE(rim, 12) << "the ring's rim";
}

TEST(LandmarkProjection, InvertsThePickingRayAndTakesHalfASlice) {
    fusion::Camera camera;
    camera.eye = {30, -400, 50};
    camera.target = {5, 10, -8};
    const ivec2 size{300, 200};
    for (const dvec2 pixel : {dvec2(0, 0), dvec2(17, 150), dvec2(299, 199), dvec2(150, 100)}) {
        const fusion::PickRay ray = fusion::rayThroughPixel(camera, size, pixel);
        const auto back = fusion::projectToPicture(camera, size, ray.origin + 123.0 * ray.direction);
        ASSERT_TRUE(back);
        // The ray goes through the pixel's centre.
        EXPECT_NEAR(back->x, pixel.x + 0.5, 1e-9);
        EXPECT_NEAR(back->y, pixel.y + 0.5, 1e-9);
    }
    EXPECT_FALSE(fusion::projectToPicture(camera, size, camera.eye - (camera.target - camera.eye)));

    // In a slice view: within half a slice drawn at pixelAt, beyond it not.
    fusion::Scene scene;
    fusion::VolumeLayer v;
    v.name = "mr";
    auto seq = std::make_shared<fusion::VolumeSequence>();
    seq->geometry.dims = {10, 10, 10};
    seq->geometry.spacing = {1.0, 1.5, 4.0};
    seq->frames = {std::make_shared<const std::vector<std::byte>>(1000)};
    seq->framePhases = {0.0};
    v.sequence = seq;
    scene.volumes.push_back(v);
    const fusion::SceneFrame frame = fusion::frameAt(scene, 0.0);
    fusion::ViewState axial{*fusion::ViewSpec::parse("axial")};
    const fusion::SliceGeometry g = fusion::sliceGeometry(scene, frame, axial, {{4.5, 6.75, 18.0}}, {100, 100});
    EXPECT_DOUBLE_EQ(fusion::sliceSpacingMm(scene, frame, g.normal()), 4.0);
    // Reference points only (no modality of that name: no moving points).
    scene.landmarks = {{"echo", 0.0, {9.0, 9.0, 18.0 - 2.1}, {0, 0, 0}, false}, {"echo", 0.0, {3.0, 5.0, 18.0 + 1.9}, {0, 0, 0}, false}};
    const std::vector<fusion::LandmarkMarker> m = fusion::landmarkMarkers(scene, frame, camera, g, g.size);
    ASSERT_EQ(m.size(), 1u) << "1.9 mm off is on the 4 mm slice, 2.1 mm is not";
    EXPECT_TRUE(m[0].reference);
    EXPECT_EQ(m[0].number, 2);
    EXPECT_NEAR(glm::length(m[0].pixel - g.pixelAt(m[0].world)), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(g.worldAt(m[0].pixel) - dvec3(3.0, 5.0, 18.0)), 0.0, 1e-9) << "picking there gives the point back";
}
