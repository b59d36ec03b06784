// The user's calibration of a plane (io/UserCalibration, io/scene/ScenePlaneCalibration): the
// phases that marked R-peak frames give, the beat that plays, the pixel size entered, and their
// scene-file fields read, applied, written back and refused when wrong.
#include "SceneTestFiles.h"
#include "support/TestData.h"

#include "io/InputError.h"
#include "io/UserCalibration.h"
#include "io/scene/SceneFile.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

using namespace phasecast;
namespace fs = std::filesystem;

namespace {
void expectPhases(const std::vector<double>& got, const std::vector<double>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t k = 0; k < got.size(); ++k) EXPECT_NEAR(got[k], want[k], 1e-12) << "frame " << k;
}

fs::path writeScene(const fs::path& dir, const std::string& planeFields) {
    if (!fs::exists(dir / "mr.nii.gz")) {  // written once: the inputs of a read are not replaced
        test::writeTinyVolume(dir / "mr.nii.gz", {6, 6, 4}, 4);
        test::writeTinyVolume(dir / "echo.nii.gz", {16, 20, 1}, 12);
    }
    test::writeText(dir / "scene.json", R"({"format": "phasecast-scene", "version": 2, "modalities": [
        {"kind": "volume", "source": "mr.nii.gz"},
        {"kind": "plane", "source": "echo.nii.gz")" + planeFields + "}]}");
    return dir / "scene.json";
}

std::string failingField(const fs::path& dir, const std::string& fields) {
    try {
        io::readScene(writeScene(dir, fields));
    } catch (const io::InputError& e) {
        return e.field();
    }
    return "no error";
}
}  // namespace

TEST(MarkedRPeaks, PhaseZeroAtEachRLinearToTheNextExtendedAtTheEnds) {
    // 12 frames, R at 1, 5 and 9 (four frames a beat): frame 0 is 3/4 into the beat before.
    expectPhases(io::markedRPeakPhases(12, {1, 5, 9}),
                 {0.75, 0.0, 0.25, 0.5, 0.75, 0.0, 0.25, 0.5, 0.75, 0.0, 0.25, 0.5});
    // Beats of different lengths: R at 0, 4 and 10.
    expectPhases(io::markedRPeakPhases(12, {0, 4, 10}),
                 {0.0, 0.25, 0.5, 0.75, 0.0, 1 / 6.0, 2 / 6.0, 3 / 6.0, 4 / 6.0, 5 / 6.0, 0.0, 1 / 6.0});
    // One R peak: the cine is one cycle from it (frames before it end the previous beat).
    expectPhases(io::markedRPeakPhases(8, {2}), {0.75, 0.875, 0.0, 0.125, 0.25, 0.375, 0.5, 0.625});
    // R lands on the MR's end-diastole.
    expectPhases(io::markedRPeakPhases(4, {0}, 0.5), {0.5, 0.75, 0.0, 0.25});
    EXPECT_TRUE(io::markedRPeakPhases(5, {}).empty());
    EXPECT_THROW(io::markedRPeakPhases(5, {3, 3}), std::invalid_argument);
    EXPECT_THROW(io::markedRPeakPhases(5, {5}), std::invalid_argument);
}

TEST(MarkedRPeaks, BeatsRunFromOneMarkedPeakToTheNext) {
    EXPECT_EQ(io::markedBeatCount(12, {}), 0);
    EXPECT_EQ(io::markedBeatCount(12, {3}), 1);
    EXPECT_EQ(io::markedBeatCount(12, {1, 5, 9}), 2);
    EXPECT_EQ(io::markedBeatFrames(12, {1, 5, 9}, 1), (std::vector<std::size_t>{5, 6, 7, 8}));
    EXPECT_EQ(io::markedBeatFrames(6, {3}, 0), (std::vector<std::size_t>{0, 1, 2, 3, 4, 5}));
    EXPECT_THROW(io::markedBeatFrames(12, {1, 5, 9}, 2), std::invalid_argument);
}

TEST(PlaneCalibration, ApplyingKeepsEveryFrameAndPlaysTheChosenBeat) {
    fusion::PlaneLayer p;
    p.name = "echo";
    p.images = std::make_shared<fusion::VolumeSequence>(test::tinySequence({16, 20, 1}, 12, dvec3(1.0)));
    const auto read = p.images;
    p.calibration.mmPerPixel = 0.3;
    p.calibration.rPeakFrames = {1, 5, 9};
    p.calibration.beat = 1;
    io::applyPlaneCalibration(p);
    EXPECT_EQ(p.sourceImages, read);  // the frames as read are kept
    ASSERT_EQ(p.images->frameCount(), 4u);
    for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(p.images->frames[k], read->frames[5 + k]);  // shared, not copied
    expectPhases(p.images->framePhases, {0.0, 0.25, 0.5, 0.75});
    EXPECT_EQ(p.images->phaseSource, fusion::PhaseSource::MarkedRPeaks);
    EXPECT_EQ(p.images->geometry.spacing, dvec3(0.3, 0.3, read->geometry.spacing.z));
    EXPECT_EQ(p.images->endDiastoleFrame, 0);
    EXPECT_FALSE(io::lacksPixelScale(p));
    EXPECT_NE(io::pixelScaleNote(p).find("entered by the user: 0.3000 mm per pixel (image depth 6.0 mm)"), std::string::npos);
    // Nothing to apply: the images as read again.
    p.calibration = {};
    io::applyPlaneCalibration(p);
    EXPECT_EQ(p.images, read);
    EXPECT_EQ(p.sourceImages, nullptr);
    // A beat that is not there.
    p.calibration.rPeakFrames = {1, 5};
    p.calibration.beat = 1;
    EXPECT_THROW(io::applyPlaneCalibration(p), std::invalid_argument);
}

TEST(PlaneCalibration, TheWarningSaysThereIsNoScaleUntilOneIsEntered) {
    fusion::PlaneLayer p;
    p.name = "echo";
    auto seq = std::make_shared<fusion::VolumeSequence>(test::tinySequence({16, 20, 1}, 2, dvec3(1.0)));
    seq->spatiallyCalibrated = false;
    p.images = seq;
    EXPECT_TRUE(io::lacksPixelScale(p));
    const std::string note = io::pixelScaleNote(p);
    EXPECT_NE(note.find("warning: echo has no pixel size"), std::string::npos) << note;
    EXPECT_NE(note.find("shown at an assumed image depth of 160 mm"), std::string::npos) << note;
    p.calibration.mmPerPixel = 0.5;
    io::applyPlaneCalibration(p);
    EXPECT_FALSE(io::lacksPixelScale(p));
    EXPECT_EQ(io::pixelScaleNote(p).rfind("echo: pixel size entered by the user", 0), 0u);
}

TEST(PlaneCalibrationFile, ScaleRPeaksAndBeatReadApplyAndRoundTrip) {
    const fs::path dir = test::scratchDir("plane-calibration");
    const fs::path file = writeScene(dir, R"(, "mmPerPixel": 0.25, "rPeakFrames": [1, 5, 9], "beat": 1,
        "fan": {"apexPixel": [8, 0], "halfAngleDegrees": 30, "tiltDegrees": -7.5, "farMm": 4})");
    const fusion::Scene scene = io::readScene(file);
    const fusion::PlaneLayer& p = scene.planes.at(0);
    EXPECT_EQ(p.calibration.mmPerPixel, 0.25);
    EXPECT_EQ(p.calibration.rPeakFrames, (std::vector<int>{1, 5, 9}));
    EXPECT_EQ(p.calibration.beat, 1);
    ASSERT_NE(p.sourceImages, nullptr);
    EXPECT_EQ(p.sourceImages->frameCount(), 12u);
    EXPECT_EQ(p.images->frameCount(), 4u);
    EXPECT_EQ(p.images->geometry.spacing.x, 0.25);
    expectPhases(p.images->framePhases, {0.0, 0.25, 0.5, 0.75});  // the tiny MR names no ED: R at 0
    EXPECT_EQ(p.fan.tiltDegrees, -7.5);

    io::writeScene(scene, dir / "again.json");
    nlohmann::json written;
    std::ifstream(dir / "again.json") >> written;
    const auto& plane = written["modalities"][1];
    EXPECT_EQ(plane["mmPerPixel"], 0.25);
    EXPECT_EQ(plane["rPeakFrames"], nlohmann::json::array({1, 5, 9}));
    EXPECT_EQ(plane["beat"], 1);
    EXPECT_FALSE(plane.contains("framePhases"));  // the phases follow from the marks
    const fusion::Scene back = io::readScene(dir / "again.json");
    EXPECT_EQ(back.planes[0].calibration.rPeakFrames, p.calibration.rPeakFrames);
    EXPECT_EQ(back.planes[0].calibration.beat, 1);
    EXPECT_EQ(back.planes[0].images->geometry.spacing.y, 0.25);
    expectPhases(back.planes[0].images->framePhases, p.images->framePhases);
    EXPECT_EQ(back.planes[0].fan.tiltDegrees, -7.5);
}

TEST(PlaneCalibrationFile, RPeaksLandOnTheEndDiastoleTheUserSet) {
    const fs::path dir = test::scratchDir("plane-calibration-ed");
    test::writeTinyVolume(dir / "mr.nii.gz", {6, 6, 4}, 4);
    test::writeTinyVolume(dir / "echo.nii.gz", {16, 20, 1}, 4);
    test::writeText(dir / "scene.json", R"({"format": "phasecast-scene", "version": 2, "modalities": [
        {"kind": "volume", "source": "mr.nii.gz"},
        {"kind": "plane", "source": "echo.nii.gz", "rPeakFrames": [0]}],
        "playback": {"endDiastolePhase": 0.25}})");
    expectPhases(io::readScene(dir / "scene.json").planes[0].images->framePhases, {0.25, 0.5, 0.75, 0.0});
}

TEST(PlaneCalibrationFile, BadFieldsPointAtTheirField) {
    const fs::path dir = test::scratchDir("plane-calibration-bad");
    EXPECT_EQ(failingField(dir, R"(, "rPeakFrames": [3, 2])"), "/modalities/1/rPeakFrames/1");
    EXPECT_EQ(failingField(dir, R"(, "rPeakFrames": [1.5])"), "/modalities/1/rPeakFrames/0");
    EXPECT_EQ(failingField(dir, R"(, "rPeakFrames": [12])"), "/modalities/1/rPeakFrames");  // 12 frames: 0-11
    EXPECT_EQ(failingField(dir, R"(, "rPeakFrames": [1, 5], "beat": 1)"), "/modalities/1/rPeakFrames");
    EXPECT_EQ(failingField(dir, R"(, "beat": 1)"), "/modalities/1/beat");
    EXPECT_EQ(failingField(dir, R"(, "rPeakFrames": [1], "framePhases": [0,0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.85,0.9,0.95])"),
              "/modalities/1/rPeakFrames");
    EXPECT_EQ(failingField(dir, R"(, "mmPerPixel": 0)"), "/modalities/1/mmPerPixel");
    EXPECT_EQ(failingField(dir, R"(, "mmPerPixel": 0.3)"), "no error");
}
