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

#include <gtest/gtest.h>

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
