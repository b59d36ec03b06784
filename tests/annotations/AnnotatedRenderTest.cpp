// `phasecast render` with annotations (the default) and with --no-annotations: only the
// annotation boxes differ, and each of them does; on real ACDC MR the ED/ES tag shows on the
// Info.cfg frames only, and once a layout (its first view has the phase, tag and legend, the
// others their name); long legend names end in "..."; a scene file without a camera opens fitted to all its layers; a scene
// of planes only renders one picture per frame of its first plane.
#include "support/ImageCompare.h"
#include "support/RunCommand.h"
#include "support/TestData.h"

#include "annotations/AnnotationContent.h"
#include "annotations/AnnotationLayout.h"
#include "fusion/DefaultScene.h"
#include "fusion/SceneFrame.h"
#include "fusion/Views.h"
#include "io/VolumeReader.h"
#include "io/AcdcInfo.h"
#include "render/LayoutRenderer.h"
#include "io/video/PngWriter.h"
#include "io/scene/SceneFile.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

using namespace phasecast;
using namespace phasecast::annotations;
using test::quoted;
namespace fs = std::filesystem;

namespace {

fs::path phaseFile(const fs::path& dir, int k) {
    char name[32];
    std::snprintf(name, sizeof name, "phase_%03d.png", k);
    return dir / name;
}

fs::path renderPhases(const fs::path& input, const fs::path& out, const std::string& size, const std::string& phases,
                const std::string& extra = "") {
    const test::CommandResult r = test::runPhasecast("render " + quoted(input.string()) + " --out " + quoted(out.string()) + " --size " +
                                                     size + " --phases " + phases + " --quiet --overwrite " + extra);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return out;
}

int differingPixels(const fusion::RgbaImage& a, const fusion::RgbaImage& b, const Box& box) {
    int n = 0;
    for (int y = box.y; y < box.y + box.h; ++y)
        for (int x = box.x; x < box.x + box.w; ++x) n += std::memcmp(a.at(x, y), b.at(x, y), 3) != 0;
    return n;
}

// The tag's amber fill (255, 196, 40).
double amberFraction(const fusion::RgbaImage& image, const Box& box) {
    int n = 0;
    for (int y = box.y; y < box.y + box.h; ++y)
        for (int x = box.x; x < box.x + box.w; ++x) {
            const std::uint8_t* p = image.at(x, y);
            n += p[0] > 235 && p[1] > 176 && p[1] < 216 && p[2] < 70;
        }
    return double(n) / double(std::max(1, box.w * box.h));
}

nlohmann::json readJson(const fs::path& file) {
    std::ifstream in(file);
    return nlohmann::json::parse(in);
}

class AnnotatedRender : public ::testing::Test {
protected:
    static inline fs::path root, scene;
    static void SetUpTestSuite() {
        root = test::scratchDir("annotated-render");
        scene = root / "phantom" / "scene.json";
        const test::CommandResult r = test::runPhasecast("phantom --out " + quoted((root / "phantom").string()) + " --size 32 --phases 8");
        ASSERT_EQ(r.exitCode, 0) << r.output;
    }
};

}  // namespace

TEST_F(AnnotatedRender, NoAnnotationsChangesOnlyTheAnnotationBoxes) {
    const ivec2 size{320, 240};
    const fs::path with = renderPhases(scene, root / "with", "320x240", "2");
    const fs::path without = renderPhases(scene, root / "without", "320x240", "2", "--no-annotations");
    const fusion::RgbaImage a = io::readPng(phaseFile(with, 2)), b = io::readPng(phaseFile(without, 2));
    ASSERT_EQ(a.width, size.x);
    // The boxes the command used, from the same scene at the same phase.
    const fusion::Scene s = io::readScene(scene);
    const fusion::SceneFrame frame = fusion::frameAt(s, s.volumes[0].sequence->framePhases[2]);
    const AnnotationFonts fonts;
    const AnnotationLayout l = layoutAnnotations(fonts, size, {{0, 0}, size}, annotations3d(s, frame, s.camera));
    int outside = 0;
    for (int y = 0; y < size.y; ++y)
        for (int x = 0; x < size.x; ++x) {
            bool inBox = false;
            for (const Box& box : l.all()) inBox = inBox || box.contains(x, y);
            if (!inBox) outside += std::memcmp(a.at(x, y), b.at(x, y), 4) != 0;
        }
    EXPECT_EQ(outside, 0) << "outside the annotation boxes the pictures are the same: " << test::writeFailureImages("annotations", a, b);
    EXPECT_GT(differingPixels(a, b, l.timing), 100) << "phase and time";
    EXPECT_GT(differingPixels(a, b, l.marker), 100) << "orientation marker";
    EXPECT_GT(differingPixels(a, b, l.legend), 100) << "legend";
    EXPECT_EQ(differingPixels(a, b, l.tag), 0) << "the phantom has no ED/ES";
    EXPECT_GT(test::coveredFraction(b), 0.03) << "the heart is there";
}

TEST(AcdcAnnotations, EdEsTagOnTheInfoCfgFramesOnly) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient001/patient001_4d.nii.gz");
    const fs::path patient = test::dataDir() / "mr-4d-acdc" / "patient001";
    const io::AcdcInfo info = io::readAcdcInfo(patient / "Info.cfg");
    const int ed = info.endDiastole - 1, es = info.endSystole - 1, middle = (ed + es) / 2;
    ASSERT_NE(middle, ed);
    ASSERT_NE(middle, es);
    const fs::path out = test::scratchDir("acdc-annotations");
    const fs::path nii = patient / "patient001_4d.nii.gz";
    const std::string phases = std::to_string(ed) + "," + std::to_string(es) + "," + std::to_string(middle);
    renderPhases(nii, out / "with", "256x256", phases);
    renderPhases(nii, out / "without", "256x256", std::to_string(middle), "--no-annotations");
    const AnnotationFonts fonts;
    const Box tag = layoutAnnotations(fonts, {256, 256}, {{0, 0}, {256, 256}}, {}).tag;  // placed by the size alone
    const fusion::RgbaImage edPicture = io::readPng(phaseFile(out / "with", ed));
    const fusion::RgbaImage esPicture = io::readPng(phaseFile(out / "with", es));
    const fusion::RgbaImage middlePicture = io::readPng(phaseFile(out / "with", middle));
    EXPECT_GT(amberFraction(edPicture, tag), 0.4) << "ED tag on frame " << ed;
    EXPECT_GT(amberFraction(esPicture, tag), 0.4) << "ES tag on frame " << es;
    EXPECT_GT(differingPixels(edPicture, esPicture, tag), 20) << "the tags read differently (ED, ES)";
    EXPECT_EQ(amberFraction(middlePicture, tag), 0.0);
    EXPECT_EQ(differingPixels(middlePicture, io::readPng(phaseFile(out / "without", middle)), tag), 0)
        << "frame " << middle << " is neither ED nor ES: no tag";
}

// A 2x2 layout of a real ACDC frame at ED: the phase, the modalities' frames, the ED tag and the
// legend once, in the first (3D) view; the three slice views carry their name where the first
// has the phase, and no tag or legend (each view still has its orientation marker).
TEST(AcdcAnnotations, LayoutShowsPhaseTagAndLegendOnceInItsFirstView) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient001/patient001_4d.nii.gz");
    const fs::path patient = test::dataDir() / "mr-4d-acdc" / "patient001";
    const int ed = io::readAcdcInfo(patient / "Info.cfg").endDiastole - 1;
    const fs::path out = test::scratchDir("acdc-layout-annotations");
    const fs::path nii = patient / "patient001_4d.nii.gz";
    const ivec2 size{640, 480};
    renderPhases(nii, out / "with", "640x480", std::to_string(ed), "--layout 2x2");
    renderPhases(nii, out / "without", "640x480", std::to_string(ed), "--layout 2x2 --no-annotations");
    const fusion::RgbaImage a = io::readPng(phaseFile(out / "with", ed)), b = io::readPng(phaseFile(out / "without", ed));
    const AnnotationFonts fonts;
    const std::vector<render::ViewRect> rects = render::layoutViewRects(fusion::LayoutKind::TwoByTwo, size);
    ASSERT_EQ(rects.size(), 4u);
    ViewAnnotations full;  // what a view with every annotation would place (three modality lines)
    full.frames.resize(1);
    full.legend = {{"MR", "transfer function", {}}};
    for (std::size_t i = 0; i < rects.size(); ++i) {
        SCOPED_TRACE("view " + std::to_string(i));
        const AnnotationLayout l = layoutAnnotations(fonts, size, rects[i], full);
        const float f = l.fontPixels;
        // The legend's colour swatches and the timing box's second line (the first modality's frame).
        const Box swatches{l.legend.x, l.legend.y, int(3.5f * f), l.legend.h};
        const Box frameLine{l.timing.x, l.timing.y + l.timing.h / 2, l.timing.w, l.timing.h / 2};
        EXPECT_GT(differingPixels(a, b, l.marker), 100) << "orientation marker";
        if (i == 0) {
            EXPECT_GT(amberFraction(a, l.tag), 0.4) << "ED tag";
            EXPECT_GT(differingPixels(a, b, swatches), 50) << "legend";
            EXPECT_GT(differingPixels(a, b, frameLine), 20) << "the modality's frame under the phase";
        } else {
            EXPECT_EQ(amberFraction(a, l.tag), 0.0) << "no second ED tag";
            EXPECT_EQ(differingPixels(a, b, l.tag), 0);
            EXPECT_EQ(differingPixels(a, b, swatches), 0) << "no second legend";
            EXPECT_EQ(differingPixels(a, b, frameLine), 0) << "one line: the view's name";
            const Box title{l.timing.x, l.timing.y, l.timing.w, l.timing.h / 2};
            EXPECT_GT(differingPixels(a, b, title), 20) << "the view's name";
        }
    }
}

// At 640x400, the smallest size the batch offers for a layout (issue 22): in 2x2 and 1+3 of
// real ACDC MR at ED, the first view keeps its phase line with the frame and its legend, every
// view's text is at least 12 px (1+3's view names were 9 px), and a box that lies over a slice's
// data (the slice views fill their boxes) lets it through: within the part of the box over the
// data, most pixels are as without annotations (a backdrop or disc there darkens them all). The
// content rectangles are computed here from the scene (the box the slices fit, projected on each
// view's slice), the boxes from the annotation layout, as drawn.
TEST(AcdcAnnotations, AtSixFortyByFourHundredTheAnnotationsLeaveTheSlicesVisible) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient001/patient001_4d.nii.gz");
    const fs::path patient = test::dataDir() / "mr-4d-acdc" / "patient001";
    const fs::path nii = patient / "patient001_4d.nii.gz";
    const int ed = io::readAcdcInfo(patient / "Info.cfg").endDiastole - 1;
    const ivec2 size{640, 400};
    fusion::Scene opened = fusion::sceneForVolume(std::make_shared<fusion::VolumeSequence>(io::readVolumeSequence(nii)), "MR");
    const AnnotationFonts fonts;
    int overData = 0;
    for (const fusion::LayoutKind layout : {fusion::LayoutKind::TwoByTwo, fusion::LayoutKind::OnePlusThree}) {
        const std::string name = fusion::layoutName(layout);
        SCOPED_TRACE(name);
        const fs::path out = test::scratchDir("acdc-annotations-640x400-" + std::string(layout == fusion::LayoutKind::TwoByTwo ? "2x2" : "1p3"));
        renderPhases(nii, out / "with", "640x400", std::to_string(ed), "--layout " + name);
        renderPhases(nii, out / "without", "640x400", std::to_string(ed), "--layout " + name + " --no-annotations");
        const fusion::RgbaImage with = io::readPng(phaseFile(out / "with", ed)), without = io::readPng(phaseFile(out / "without", ed));
        fusion::Scene scene = opened;
        fusion::applyLayout(scene, layout);
        const fusion::SceneFrame frame = fusion::frameAt(scene, scene.volumes[0].sequence->framePhases[std::size_t(ed)]);
        const std::vector<render::ViewRect> rects = render::layoutViewRects(layout, size);
        const std::vector<fusion::ViewState> views = fusion::slotViews(scene.workspace, 0);
        ASSERT_EQ(rects.size(), views.size());
        for (std::size_t i = 0; i < rects.size(); ++i) {
            SCOPED_TRACE("view " + views[i].spec.name());
            ViewAnnotations a = annotations3d(scene, frame, scene.camera);
            if (views[i].spec.isSlice()) {
                const fusion::SliceGeometry g = fusion::sliceGeometry(scene, frame, views[i], fusion::centredCursor(scene), rects[i].size);
                a = annotationsForSlice(scene, frame, g.right, g.up, g.mmPerPixel);
                a.content = sliceContentRect(scene, frame, views[i].spec, g);
                ASSERT_TRUE(a.content);
            }
            if (i > 0) asSecondaryView(a, viewTitle(scene, views[i].spec));
            const AnnotationLayout l = layoutAnnotations(fonts, size, rects[i], a);
            EXPECT_GE(l.fontPixels, 12.0f) << "readable";
            if (i == 0 && layout == fusion::LayoutKind::TwoByTwo) {
                ASSERT_FALSE(l.timingLines.empty());
                EXPECT_TRUE(std::any_of(l.timingLines.begin(), l.timingLines.end(),
                                        [](const std::string& t) { return t.find("frame 1 / 30") != std::string::npos ||
                                                                          t.find(" frame ") != std::string::npos; }))
                    << "the phase block keeps the frame: " << l.timingLines[0];
                EXPECT_FALSE(l.legend.empty()) << "the legend stays";
            }
            for (const Box& box : {l.timing, l.marker, l.scaleBar, l.legend}) {
                if (!l.overContent(box)) continue;
                ++overData;
                const Box& c = l.content;
                const int x0 = std::max(box.x, c.x), x1 = std::min(box.x + box.w, c.x + c.w);
                const int y0 = std::max(box.y, c.y), y1 = std::min(box.y + box.h, c.y + c.h);
                int changed = 0, lit = 0;
                for (int y = y0; y < y1; ++y)
                    for (int x = x0; x < x1; ++x) {
                        const std::uint8_t *p = with.at(x, y), *q = without.at(x, y);
                        if (std::max({q[0], q[1], q[2]}) < 40) continue;  // dark data: a backdrop would not show
                        ++lit;
                        changed += std::abs(int(p[0]) - q[0]) + std::abs(int(p[1]) - q[1]) + std::abs(int(p[2]) - q[2]) > 24;
                    }
                if (lit >= 20) EXPECT_LE(changed, lit / 2) << "box at " << box.x << "," << box.y << " " << box.w << "x" << box.h
                                                           << ": " << changed << " of " << lit << " data pixels covered";
            }
        }
    }
    EXPECT_GT(overData, 0) << "the slices fill their boxes: some annotation lies over data";
}

TEST(AnnotationLayout, LongLegendNamesEndInAnEllipsisInsideTheirBox) {
    const AnnotationFonts fonts;
    ViewAnnotations a;
    a.legend = {{"a-very-long-modality-name-from-a-file.nii.gz", "transfer function", {}}, {"US", "grey", {}}};
    const AnnotationLayout l = layoutAnnotations(fonts, {320, 240}, {{0, 0}, {320, 240}}, a);
    ASSERT_EQ(l.legendLines.size(), 2u);
    const ImFont* font = fonts.font(l.fontPixels);
    const float room = float(l.legend.w) - 2.0f * std::round(0.4f * l.fontPixels) - 3.5f * l.fontPixels;
    const std::string& cut = l.legendLines[0];
    ASSERT_GE(cut.size(), 4u);
    EXPECT_EQ(cut.substr(cut.size() - 3), "...") << cut;
    EXPECT_EQ(cut.compare(0, cut.size() - 3, a.legend[0].name, 0, cut.size() - 3), 0) << "a prefix of the name: " << cut;
    EXPECT_LE(font->CalcTextSizeA(font->FontSize, 1e9f, 0.0f, cut.c_str()).x, room);
    EXPECT_EQ(l.legendLines[1], "US  grey") << "what fits stays whole";
}

TEST_F(AnnotatedRender, SceneWithoutACameraOpensFittedToAllLayers) {
    nlohmann::json j = readJson(scene);
    ASSERT_TRUE(j.contains("camera"));
    j.erase("camera");
    const fs::path noCamera = root / "phantom" / "no-camera.json";
    std::ofstream(noCamera) << j.dump(2);
    const fusion::Scene s = io::readScene(noCamera);
    // Every corner of every layer, at every frame of the reference, projects inside the picture.
    const double aspect = 320.0 / 240.0;
    const dmat4 clipFromWorld = s.camera.clipFromView(aspect) * s.camera.viewFromWorld();
    int corners = 0;
    double reach = 0.0;  // how far out the farthest corner lands: a fitted view is filled
    double unfittedReach = 0.0;  // the same through the default camera a scene file had before
    const dmat4 unfittedClipFromWorld = fusion::Camera{}.clipFromView(aspect) * fusion::Camera{}.viewFromWorld();
    for (double phi : s.volumes[0].sequence->framePhases) {
        const fusion::SceneFrame f = fusion::frameAt(s, phi);
        std::vector<dmat4> worldFromTexture;
        for (const auto& v : f.volumes) worldFromTexture.push_back(glm::inverse(v.textureFromWorld));
        for (const auto& p : f.planes) worldFromTexture.push_back(p.worldFromTexture);
        for (const dmat4& m : worldFromTexture)
            for (int i = 0; i < 8; ++i) {
                const dvec4 q = clipFromWorld * dvec4(transformPoint(m, dvec3(i & 1, (i >> 1) & 1, (i >> 2) & 1)), 1.0);
                ASSERT_GT(q.w, 0.0) << "in front of the camera";
                EXPECT_LE(std::abs(q.x / q.w), 1.0);
                EXPECT_LE(std::abs(q.y / q.w), 1.0);
                reach = std::max({reach, std::abs(q.x / q.w), std::abs(q.y / q.w)});
                const dvec4 u = unfittedClipFromWorld * dvec4(transformPoint(m, dvec3(i & 1, (i >> 1) & 1, (i >> 2) & 1)), 1.0);
                unfittedReach = std::max({unfittedReach, std::abs(u.x / u.w), std::abs(u.y / u.w)});
                ++corners;
            }
    }
    EXPECT_EQ(corners, 8 * 8 * 4) << "8 frames x 4 layers x 8 corners";
    // Fitted, not merely inside: the bounding sphere fills the field of view, so the box's
    // corners reach past half of it, farther out than through the unfitted default camera.
    EXPECT_GT(reach, 0.5);
    EXPECT_GT(reach, 1.2 * unfittedReach) << "unfitted: " << unfittedReach;
    // And the picture shows the heart with nothing reaching its edges.
    const fusion::RgbaImage picture = io::readPng(phaseFile(renderPhases(noCamera, root / "fitted", "320x240", "0", "--no-annotations"), 0));
    EXPECT_GT(test::coveredFraction(picture), 0.03);
    for (int x = 0; x < picture.width; ++x)
        for (int y : {0, picture.height - 1}) ASSERT_LE(picture.at(x, y)[0] + picture.at(x, y)[1] + picture.at(x, y)[2], 3 * 8);
    for (int y = 0; y < picture.height; ++y)
        for (int x : {0, picture.width - 1}) ASSERT_LE(picture.at(x, y)[0] + picture.at(x, y)[1] + picture.at(x, y)[2], 3 * 8);
}

TEST_F(AnnotatedRender, PlaneOnlySceneCountsItsOwnFrames) {
    nlohmann::json j = readJson(scene);
    nlohmann::json planes = nlohmann::json::array();
    for (const auto& m : j["modalities"])
        if (m["kind"] == "plane") planes.push_back(m);
    ASSERT_FALSE(planes.empty());
    j["modalities"] = nlohmann::json::array({planes[0]});
    // The phantom's workspace styles each modality; only the remaining plane's may stay.
    j.erase("workspace");
    const fs::path planeOnly = root / "phantom" / "plane-only.json";
    std::ofstream(planeOnly) << j.dump(2);
    const std::size_t frames = io::readScene(planeOnly).planes[0].images->frameCount();
    ASSERT_GT(frames, 8u) << "the plane has its own frame count, unlike the MR's 8";
    const fs::path out = renderPhases(planeOnly, root / "plane-only", "48x32", "all");
    std::size_t pngs = 0;
    for (const auto& f : fs::directory_iterator(out)) pngs += f.path().extension() == ".png";
    EXPECT_EQ(pngs, frames);
    EXPECT_TRUE(fs::exists(phaseFile(out, int(frames) - 1)));
}
