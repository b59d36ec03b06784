// The scene file's workspace (format version 2): layout, views, cursor and slice styles survive
// a write and a read; a version 1 file (no workspace) loads with the defaults; wrong values
// point at their JSON path.
#include "SceneTestFiles.h"
#include "support/TestData.h"

#include "io/InputError.h"
#include "io/scene/SceneFile.h"

#include <gtest/gtest.h>

using namespace phasecast;
using namespace phasecast::fusion;
namespace fs = std::filesystem;

namespace {

Scene twoLayerScene(const fs::path& dir) {
    Scene s;
    VolumeLayer mr;
    mr.source = test::writeTinyVolume(dir / "mr.nii.gz", ivec3(5, 4, 3), 2).string();
    mr.sequence = std::make_shared<VolumeSequence>(test::tinySequence(ivec3(5, 4, 3), 2));
    mr.transferFunction = TransferFunction::cardiacMr(0.0, 100.0);
    s.volumes.push_back(mr);
    PlaneLayer p;
    p.source = test::writeTinyVolume(dir / "plane.nii.gz", ivec3(6, 4, 1), 2).string();
    p.images = std::make_shared<VolumeSequence>(test::tinySequence(ivec3(6, 4, 1), 2));
    s.planes.push_back(p);
    return s;
}

std::string sceneText(const std::string& workspace) {
    return R"({"format": "phasecast-scene", "version": 2, "modalities": [
      {"kind": "volume", "source": "mr.nii.gz"}, {"kind": "plane", "source": "plane.nii.gz"}],
      "workspace": )" + workspace + "}";
}

}  // namespace

TEST(SceneWorkspace, RoundTripsLayoutViewsCursorAndStyles) {
    const fs::path dir = test::scratchDir("workspace-roundtrip");
    Scene s = twoLayerScene(dir);
    Workspace& w = s.workspace;
    w.layout = LayoutKind::OnePlusThree;
    ViewState oblique;
    oblique.spec = {ViewKind::Oblique, 0};
    oblique.zoom = 1.75;
    oblique.panMm = {3.5, -2.0};
    oblique.obliqueNormal = glm::normalize(dvec3(1, 2, 3));
    oblique.obliqueUp = {0, 1, 0};
    ViewState plane;
    plane.spec = {ViewKind::Plane, 0};
    w.views = {ViewState{}, plane, oblique};
    w.cursor = WorldCursor{{1.25, -3.5, 7.0}};
    w.crosshair = false;
    LayerSliceStyle& mr = editVolumeStyle(w, 0);
    mr.window = 300.0;
    mr.level = 120.0;
    mr.colorMap = ColorMap::Cool;
    LayerSliceStyle& us = editPlaneStyle(w, 0);
    us.mode = OverlayMode::Checkerboard;
    us.checkerMm = 12.5;
    us.opacity = 0.3;
    io::writeScene(s, dir / "scene.json");
    const std::string text = io::sceneToJsonText(s, dir / "scene.json");
    EXPECT_NE(text.find("\"version\": 2"), std::string::npos);

    const Scene back = io::readScene(dir / "scene.json");
    const Workspace& b = back.workspace;
    EXPECT_EQ(b.layout, LayoutKind::OnePlusThree);
    ASSERT_EQ(b.views.size(), 3u);
    EXPECT_EQ(b.views[1].spec, plane.spec);
    EXPECT_EQ(b.views[2].spec, oblique.spec);
    EXPECT_EQ(b.views[2].zoom, 1.75);
    EXPECT_EQ(b.views[2].panMm, oblique.panMm);
    EXPECT_NEAR(glm::length(b.views[2].obliqueNormal - oblique.obliqueNormal), 0.0, 1e-15);
    ASSERT_TRUE(b.cursor);
    EXPECT_EQ(b.cursor->world, w.cursor->world);
    EXPECT_FALSE(b.crosshair);
    EXPECT_TRUE(b.intersectionLines);
    EXPECT_EQ(volumeStyle(b, 0), mr);
    EXPECT_EQ(planeStyle(b, 0), us);
}

TEST(SceneWorkspace, VersionOneFilesLoadWithTheDefaults) {
    const fs::path dir = test::scratchDir("workspace-v1");
    twoLayerScene(dir);
    test::writeText(dir / "scene.json", R"({"format": "phasecast-scene", "version": 1, "modalities": [
      {"kind": "volume", "source": "mr.nii.gz"}, {"kind": "plane", "source": "plane.nii.gz"}]})");
    const Scene s = io::readScene(dir / "scene.json");
    EXPECT_EQ(s.workspace.layout, LayoutKind::Single);
    EXPECT_TRUE(s.workspace.views.empty());
    EXPECT_FALSE(s.workspace.cursor);
    EXPECT_EQ(volumeStyle(s.workspace, 0), LayerSliceStyle{});
}

TEST(SceneWorkspace, WrongValuesPointAtTheirJsonPath) {
    struct Case {
        std::string workspace, field, says;
    };
    const std::vector<Case> cases = {
        {R"({"layout": "3x3"})", "/workspace/layout", "\"2x2\""},
        {R"({"views": [{"view": "top"}]})", "/workspace/views/0/view", "axial"},
        {R"({"views": [{"view": "plane:1"}]})", "/workspace/views/0/view", "1 plane"},
        {R"({"layout": "1", "views": [{"view": "3d"}, {"view": "axial"}]})", "/workspace/views", "at most 1"},
        {R"({"views": [{"view": "axial", "zoom": 0}]})", "/workspace/views/0/zoom", "expected a number"},
        {R"({"views": [{"view": "axial", "panMm": [1]}]})", "/workspace/views/0/panMm", "two numbers"},
        {R"({"cursor": [1, 2]})", "/workspace/cursor", "3 numbers"},
        {R"({"planeStyles": [{"overlay": "xor"}]})", "/workspace/planeStyles/0/overlay", "\"checkerboard\""},
        {R"({"volumeStyles": [{}, {}]})", "/workspace/volumeStyles", "one per volume"},
        {R"({"volumeStyles": [{"opacity": 2}]})", "/workspace/volumeStyles/0/opacity", "[0,1]"},
        {R"({"planeStyles": [{"checkerMm": 0}]})", "/workspace/planeStyles/0/checkerMm", "expected a number"},
        {R"({"zoom": 2})", "/workspace/zoom", "unknown key"},
    };
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const fs::path dir = test::scratchDir("workspace-error-" + std::to_string(i));
        twoLayerScene(dir);
        test::writeText(dir / "scene.json", sceneText(cases[i].workspace));
        try {
            io::readScene(dir / "scene.json");
            ADD_FAILURE() << cases[i].workspace << ": no error";
        } catch (const io::InputError& e) {
            EXPECT_EQ(e.field(), cases[i].field) << cases[i].workspace << ": " << e.what();
            EXPECT_NE(std::string(e.what()).find(cases[i].says), std::string::npos) << cases[i].workspace << ": " << e.what();
        }
    }
}
