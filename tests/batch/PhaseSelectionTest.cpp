// Phase selections shared by `render --phases` and batch items: all, ed/es (from the data's
// key frames), single frames, ranges and comma lists; and ED/ES of a real ACDC patient come
// from its Info.cfg (1-based there, 0-based frames here).
#include "Options.h"
#include "RenderJob.h"
#include "SceneLoading.h"

#include "fusion/DefaultScene.h"
#include "io/AcdcInfo.h"
#include "io/output/InputRegistry.h"
#include "io/scene/SceneExport.h"
#include "support/TestData.h"

#include <gtest/gtest.h>

using namespace phasecast;
using namespace phasecast::app;
using V = std::vector<std::size_t>;

TEST(PhaseSelection, Syntax) {
    EXPECT_EQ(parsePhases("all", 4), (V{0, 1, 2, 3}));
    EXPECT_EQ(parsePhases("3", 10), (V{3}));
    EXPECT_EQ(parsePhases("0-3", 10), (V{0, 1, 2, 3}));
    EXPECT_EQ(parsePhases("0,5,10-12", 20), (V{0, 5, 10, 11, 12}));
    EXPECT_EQ(parsePhases("5,0,5", 20), (V{0, 5}));  // ascending, each once
    EXPECT_THROW(parsePhases("10", 10), UsageError);
    EXPECT_THROW(parsePhases("4-2", 10), UsageError);
    EXPECT_THROW(parsePhases("x", 10), UsageError);
    EXPECT_THROW(parsePhases("", 10), UsageError);
}

TEST(PhaseSelection, EndDiastoleAndEndSystole) {
    const KeyFrames keys{0, 11};
    EXPECT_EQ(parsePhases("ed,es", 30, keys), (V{0, 11}));
    EXPECT_EQ(parsePhases("es", 30, keys), (V{11}));
    EXPECT_EQ(parsePhases("ED,20-21", 30, keys), (V{0, 20, 21}));
    EXPECT_THROW(parsePhases("ed,es", 30, KeyFrames{}), UsageError);       // the data does not say
    EXPECT_THROW(parsePhases("es", 30, KeyFrames{0, -1}), UsageError);
    EXPECT_THROW(parsePhases("es", 10, KeyFrames{0, 11}), UsageError);     // outside the sequence
}

TEST(PhaseSelection, AcdcEdEsComeFromInfoCfg) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient001/patient001_4d.nii.gz");
    const auto dir = test::dataDir() / "mr-4d-acdc/patient001";
    const io::AcdcInfo info = io::readAcdcInfo(dir / "Info.cfg");
    const fusion::Scene scene = loadScene(dir / "patient001_4d.nii.gz");
    const V picked = selectPhases(scene, "ed,es");
    EXPECT_EQ(picked, (V{std::size_t(info.endDiastole - 1), std::size_t(info.endSystole - 1)}));
    EXPECT_EQ(info.endDiastole, 1);  // patient001: ED 1, ES 12 in the file
    EXPECT_EQ(info.endSystole, 12);
    EXPECT_EQ(picked, (V{0, 11}));
}

// A gated DICOM series has no ED/ES tags: end-diastole is the frame at the R-wave trigger
// (phase nearest 0, either side), and end-systole stays unknown.
TEST(PhaseSelection, TriggerTimedSeriesHasEndDiastoleAtTheTrigger) {
    auto seq = std::make_shared<fusion::VolumeSequence>();
    seq->geometry.dims = {2, 2, 2};
    seq->scalarType = fusion::ScalarType::UInt8;
    for (int k = 0; k < 4; ++k) seq->frames.push_back(std::make_shared<const std::vector<std::byte>>(8));
    seq->framePhases = {0.30, 0.55, 0.97, 0.05};  // sorted by trigger time from a late first trigger
    seq->phaseSource = fusion::PhaseSource::TriggerTime;
    const fusion::Scene scene = fusion::sceneForVolume(seq);
    EXPECT_EQ(keyFrames(scene).endDiastole, 2);  // 0.97 is 0.03 from the trigger, 0.05 is 0.05
    EXPECT_EQ(keyFrames(scene).endSystole, -1);
    EXPECT_EQ(selectPhases(scene, "ed"), (V{2}));
    EXPECT_THROW(selectPhases(scene, "ed,es"), UsageError);
    seq->phaseSource = fusion::PhaseSource::EvenlySpaced;  // no timing from the file: no ED either
    EXPECT_THROW(selectPhases(fusion::sceneForVolume(seq), "ed"), UsageError);
}

// ED/ES set in the scene (the viewer's marks, an export's phases) name the reference frames shown
// at them, over the data's frames, as the viewer's ED/ES tag does (fusion/CardiacEvents).
TEST(PhaseSelection, TheScenesPhasesNameTheKeyFrames) {
    auto seq = std::make_shared<fusion::VolumeSequence>();
    seq->geometry.dims = {2, 2, 2};
    for (int k = 0; k < 30; ++k) seq->frames.push_back(std::make_shared<const std::vector<std::byte>>(8));
    seq->setEvenPhases();
    seq->endDiastoleFrame = 0;
    seq->endSystoleFrame = 11;
    fusion::Scene scene = fusion::sceneForVolume(seq);
    EXPECT_EQ(selectPhases(scene, "ed,es"), (V{0, 11}));
    scene.playback.endSystolePhase = 7.0 / 30.0;
    EXPECT_EQ(selectPhases(scene, "es"), (V{7}));
    EXPECT_EQ(selectPhases(scene, "ed"), (V{0})) << "ED still from the data";
    scene.playback.endDiastolePhase = 0.51;  // frame 15 is at 0.5, the nearest
    EXPECT_EQ(selectPhases(scene, "ed,es"), (V{7, 15}));
    seq->endDiastoleFrame = seq->endSystoleFrame = -1;
    fusion::Scene marked = fusion::sceneForVolume(seq);  // no data: the scene's phases alone
    marked.playback.endDiastolePhase = 0.99;  // nearer frame 0 (cyclically) than frame 29 at 0.967
    EXPECT_EQ(selectPhases(marked, "ed"), (V{0}));
    EXPECT_THROW(selectPhases(marked, "es"), UsageError);
}

// `phasecast export` writes Slicer and PLUS files, which cannot say which frame is ED or ES;
// the exported scene says so instead, so that `render --phases ed,es` picks the same frames.
TEST(PhaseSelection, AcdcEdEsSurviveExport) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient001/patient001_4d.nii.gz");
    io::forgetInputs();
    const auto dir = test::scratchDir("ed-es-export");
    const fusion::Scene scene = loadScene(test::dataDir() / "mr-4d-acdc/patient001/patient001_4d.nii.gz");
    ASSERT_EQ(selectPhases(scene, "ed,es"), (V{0, 11}));
    const io::ExportedScene files = io::exportScene(scene, dir / "out", io::Overwrite::No);
    const fusion::Scene exported = loadScene(files.scene);
    ASSERT_EQ(exported.referenceFrameCount(), scene.referenceFrameCount());
    EXPECT_EQ(selectPhases(exported, "ed,es"), (V{0, 11}));
    EXPECT_EQ(keyFrames(exported).endDiastole, 0);
    EXPECT_EQ(keyFrames(exported).endSystole, 11);
}

// Data without ED/ES (issue 22): the refusal says how to mark them in the viewer.
TEST(PhaseSelection, WithoutEdEsTheRefusalNamesTheViewersKeys) {
    try {
        parsePhases("ed,es", 30, KeyFrames{});
        FAIL() << "expected a refusal";
    } catch (const UsageError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("E marks the frame shown as end-diastole"), std::string::npos) << what;
        EXPECT_NE(what.find("Shift+E"), std::string::npos) << what;
    }
}
