// The time label counts in the cycle the data gives: the real cine MR (16 frames, Frame Time
// 69.47 ms, no heart rate, nominal interval or trigger time) reads "347 ms of 1112 ms" at frame
// 6 and says that the clip is taken as one cycle (it read "313 ms of 1000 ms", the 60 bpm
// default); a stated cycle needs no note; data without timing keeps 60 bpm; a heart rate the
// user sets wins and drops the note.
#include "support/TestData.h"

#include "annotations/AnnotationContent.h"
#include "annotations/AnnotationLayout.h"
#include "fusion/DefaultScene.h"
#include "fusion/SceneFrame.h"
#include "io/VolumeReader.h"
#include "render/LayoutRenderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

using namespace phasecast;
using namespace phasecast::annotations;

namespace {
const char* const Dot = "\xC2\xB7";  // the label's middle dot, as AnnotationLayout writes it

std::vector<std::string> timingLines(const fusion::Scene& scene, std::size_t frame) {
    const AnnotationFonts fonts;
    const ivec2 size{480, 480};
    const fusion::SceneFrame f = fusion::frameAt(scene, scene.referenceSequence()->framePhases[frame]);
    return layoutAnnotations(fonts, size, {{0, 0}, size}, annotations3d(scene, f, scene.camera)).timingLines;
}

std::string label(const std::string& percent, const std::string& ms, const std::string& of) {
    return "phase " + percent + " %  " + Dot + "  " + ms + " ms of " + of + " ms";
}

std::shared_ptr<fusion::VolumeSequence> tinyCine(int frames) {
    auto s = std::make_shared<fusion::VolumeSequence>();
    s->geometry.dims = {8, 6, 1};
    s->scalarType = fusion::ScalarType::UInt8;
    for (int f = 0; f < frames; ++f) s->frames.push_back(std::make_shared<std::vector<std::byte>>(48, std::byte(10 + f)));
    s->setEvenPhases();
    return s;
}
}  // namespace

TEST(CycleLabel, TheCineMrCountsInItsFrameTimeAndSaysTheCycleIsAssumed) {
    PHASECAST_REQUIRE_DATA("mr-2dt-cine/MR-MONO2-8-16x-heart.dcm");
    const auto seq = std::make_shared<fusion::VolumeSequence>(
        io::readVolumeSequence(test::dataDir() / "mr-2dt-cine/MR-MONO2-8-16x-heart.dcm"));
    fusion::Scene scene = fusion::sceneForVolume(seq);
    // The playback runs one clip per beat: 60000 / (16 x 69.47 ms) = 53.98 bpm.
    EXPECT_NEAR(scene.playback.bpm, 60000.0 / (16 * 69.47), 1e-9);
    const std::vector<std::string> lines = timingLines(scene, 5);
    ASSERT_GE(lines.size(), 3u);
    EXPECT_EQ(lines[0], label("31", "347", "1112")) << "frame 6 starts 5 x 69.47 ms in";
    EXPECT_EQ(lines[1], "clip taken as one cycle");
    EXPECT_EQ(timingLines(scene, 0)[0], label("0", "0", "1112"));
    // A heart rate the user gives is the cycle, and nothing is assumed any more.
    scene.playback.bpm = 72.0;
    const std::vector<std::string> user = timingLines(scene, 5);
    EXPECT_EQ(user[0], label("31", "260", "833"));
    EXPECT_EQ(user[1].find("clip"), std::string::npos);
}

TEST(CycleLabel, AStatedCycleNeedsNoNoteAndNoTimingKeeps60Bpm) {
    auto stated = tinyCine(8);
    stated->phaseSource = fusion::PhaseSource::TriggerTime;
    stated->cycleMs = 800.0;
    const fusion::Scene a = fusion::sceneForVolume(stated);
    EXPECT_DOUBLE_EQ(a.playback.bpm, 75.0);
    const std::vector<std::string> la = timingLines(a, 2);
    EXPECT_EQ(la[0], label("25", "200", "800"));
    EXPECT_EQ(la[1].find("clip"), std::string::npos);
    // No timing (ACDC's NIfTI: pixdim[4] is no frame time): 60 bpm, as before, with no note.
    const fusion::Scene b = fusion::sceneForVolume(tinyCine(8));
    EXPECT_DOUBLE_EQ(b.playback.bpm, 60.0);
    const std::vector<std::string> lb = timingLines(b, 2);
    EXPECT_EQ(lb[0], label("25", "250", "1000"));
    EXPECT_EQ(lb[1].find("clip"), std::string::npos);
}

// A frame the file did not give (a 4D file cut short, issue 22): the layer is left out of the
// scene frame at its phases, with nothing standing in for it, and the picture says so, in a
// small view too; the frames that were read are drawn and labelled as before.
TEST(CycleLabel, AFrameNotInTheFileIsNotDrawnAndThePictureSaysSo) {
    auto cine = tinyCine(6);
    for (std::size_t k = 3; k < 6; ++k) {
        cine->frames[k].reset();
        cine->missingFrames.push_back(k);
    }
    cine->missingReason = "the gzip stream ends early";
    const fusion::Scene scene = fusion::sceneForVolume(cine);
    const double missingPhase = cine->framePhases[4];
    EXPECT_TRUE(fusion::frameAt(scene, missingPhase).volumes.empty()) << "no stand-in frame for frame 5";
    ASSERT_EQ(fusion::missingFramesAt(scene, missingPhase).size(), 1u);
    EXPECT_EQ(fusion::missingFramesAt(scene, missingPhase)[0].frame, 4u);
    ASSERT_EQ(fusion::frameAt(scene, cine->framePhases[2]).volumes.size(), 1u);
    EXPECT_TRUE(fusion::missingFramesAt(scene, cine->framePhases[2]).empty());
    // Blending frame 3 (read) towards frame 4 (missing) shows frame 3 alone.
    fusion::Scene blended = scene;
    blended.volumes[0].interpolateTime = true;
    const fusion::SceneFrame between = fusion::frameAt(blended, 0.5 * (cine->framePhases[2] + cine->framePhases[3]) - 0.01);
    ASSERT_EQ(between.volumes.size(), 1u);
    EXPECT_EQ(between.volumes[0].frames.weight, 0.0);
    EXPECT_EQ(between.volumes[0].frames.a, 2u);

    const std::string name = scene.volumes[0].name;
    const std::vector<std::string> lines = timingLines(scene, 4);
    EXPECT_NE(std::find(lines.begin(), lines.end(), name + "  frame 5 / 6 not in the file"), lines.end()) << lines.size();
    const AnnotationFonts fonts;
    const ivec2 small{200, 150};
    const auto compact = layoutAnnotations(fonts, small, {{0, 0}, small},
                                           annotations3d(scene, fusion::frameAt(scene, missingPhase), scene.camera)).timingLines;
    ASSERT_GE(compact.size(), 2u);
    EXPECT_EQ(compact[1], "frame 5/6 not in file");
    EXPECT_EQ(timingLines(scene, 2)[1], name + "  frame 3 / 6");
}

// A single-frame volume (issue 22) has no cardiac phase: no "phase 0 %  ·  0 ms of 1000 ms", no
// "frame 1 / 1", and no timing box at all; two frames keep the label.
TEST(CycleLabel, ASingleFrameVolumeSaysNoPhase) {
    const fusion::Scene one = fusion::sceneForVolume(tinyCine(1));
    EXPECT_TRUE(timingLines(one, 0).empty());
    const AnnotationFonts fonts;
    const ivec2 size{480, 480};
    EXPECT_TRUE(layoutAnnotations(fonts, size, {{0, 0}, size}, annotations3d(one, fusion::frameAt(one, 0.0), one.camera)).timing.empty());
    EXPECT_EQ(timingLines(fusion::sceneForVolume(tinyCine(2)), 0)[0], label("0", "0", "1000"));
}

// At 640x400, the smallest picture the guide's batch examples take, in every layout (issue 22):
// every annotation box lies inside its view and no two overlap; the first view keeps the frame of
// each modality and the legend (the 2x2 view of 319x199 lost both), and its text is 12 px at
// least.
TEST(CycleLabel, AnnotationsStayInsideTheirViewsAt640x400InEveryLayout) {
    const fusion::Scene scene = fusion::sceneForVolume(tinyCine(8));
    const fusion::SceneFrame frame = fusion::frameAt(scene, scene.referenceSequence()->framePhases[3]);
    ViewAnnotations full = annotations3d(scene, frame, scene.camera);
    full.frames.push_back({"US apical", 2, 20});
    full.legend.push_back({"US apical", "grey", {}});
    full.mmPerPixel = 0.5;
    const AnnotationFonts fonts;
    const ivec2 size{640, 400};
    for (fusion::LayoutKind kind : {fusion::LayoutKind::Single, fusion::LayoutKind::OneByTwo, fusion::LayoutKind::TwoByTwo,
                                    fusion::LayoutKind::OnePlusThree, fusion::LayoutKind::PlaneCheck}) {
        SCOPED_TRACE(fusion::layoutName(kind));
        const std::vector<render::ViewRect> rects = render::layoutViewRects(kind, size);
        for (std::size_t i = 0; i < rects.size(); ++i) {
            ViewAnnotations a = full;
            if (i > 0) asSecondaryView(a, "axial");
            const AnnotationLayout l = layoutAnnotations(fonts, size, rects[i], a);
            EXPECT_GE(l.fontPixels, 12.0f);
            const std::vector<Box> boxes = l.all();
            for (std::size_t b = 0; b < boxes.size(); ++b) {
                if (boxes[b].empty()) continue;
                EXPECT_TRUE(l.view.contains(boxes[b].x, boxes[b].y) && l.view.contains(boxes[b].x + boxes[b].w - 1, boxes[b].y + boxes[b].h - 1))
                    << "view " << i << " box " << b;
                for (std::size_t c = b + 1; c < boxes.size(); ++c) {
                    if (boxes[c].empty()) continue;
                    const bool apart = boxes[b].x + boxes[b].w <= boxes[c].x || boxes[c].x + boxes[c].w <= boxes[b].x ||
                                       boxes[b].y + boxes[b].h <= boxes[c].y || boxes[c].y + boxes[c].h <= boxes[b].y;
                    EXPECT_TRUE(apart) << "view " << i << ": boxes " << b << " and " << c << " overlap";
                }
            }
            if (i == 0) {
                ASSERT_GE(l.timingLines.size(), 3u);
                EXPECT_NE(l.timingLines[1].find("frame 4 / 8"), std::string::npos) << l.timingLines[1];
                EXPECT_EQ(l.timingLines[2], "US apical  frame 3 / 20");
                EXPECT_EQ(l.legendLines.size(), 2u) << "the legend";
            }
        }
    }
}
