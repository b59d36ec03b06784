// Scene files: a scene written and read back is the same scene (sources re-relativized to the
// new file), errors point at the JSON path of the bad value, syntax errors give line and
// column, a missing source names the path that was tried, presets and transform files load.
#include "SceneTestFiles.h"
#include "support/TestData.h"

#include "io/InputError.h"
#include "io/scene/ItkTransformFile.h"
#include "io/JsonFields.h"
#include "io/MatrixText.h"
#include "io/scene/SceneFile.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

using namespace phasecast;
using namespace phasecast::fusion;
namespace fs = std::filesystem;

namespace {

dmat4 someRigid(double angleDegrees, dvec3 shift) {
    return glm::rotate(glm::translate(dmat4(1.0), shift), glm::radians(angleDegrees), glm::normalize(dvec3(1, -2, 0.5)));
}

// A scene with every setting away from its default.
Scene richScene(const fs::path& dir) {
    const fs::path mr = test::writeTinyVolume(dir / "data" / "mr.nii.gz", ivec3(6, 5, 4), 4);
    const fs::path us = test::writeTinyVolume(dir / "data" / "us3d.nii.gz", ivec3(5, 5, 5), 3);
    const fs::path plane = test::writeTinyVolume(dir / "planes" / "a4c.nii.gz", ivec3(8, 6, 1), 3);
    Scene s;
    VolumeLayer v;
    v.name = "MR";
    v.source = fs::absolute(mr).lexically_normal().string();
    v.transferFunction = TransferFunction::cardiacMr(3.0, 250.0);
    v.transferFunction.unitDistanceMm = 1.25;
    v.opacity = 0.75;
    v.interpolateTime = true;
    s.volumes.push_back(v);
    VolumeLayer u;
    u.name = "3D US";
    u.source = fs::absolute(us).lexically_normal().string();
    u.transferFunction = TransferFunction::ultrasound(0.0, 255.0);
    u.visible = false;
    u.registration.phases = {0.0, 1.0 / 3.0, 2.0 / 3.0};
    u.registration.referenceFromModality = {someRigid(5, {1, 2, 3}), someRigid(6.5, {1.5, 2, 3}), someRigid(4, {0.1, -2, 3})};
    s.volumes.push_back(u);
    PlaneLayer p;
    p.name = "apical";
    p.source = fs::absolute(plane).lexically_normal().string();
    p.worldFromImage = {someRigid(10, {5, 0, 0}), someRigid(11, {5, 1, 0}), someRigid(12, {5, 2, 0.123456789012345})};
    p.window = 200.0;
    p.level = 90.0;
    p.colorMap = ColorMap::Hot;
    p.sector = SectorMode::All;
    p.opacity = 0.5;
    p.interpolateTime = true;
    p.registration.referenceFromModality = {someRigid(-3, {0, 0, 7})};
    s.planes.push_back(p);
    s.camera.eye = {10, -400, 33.3};
    s.camera.target = {1, 2, 3};
    s.camera.up = {0, 0.1, 1};
    s.camera.fovYDegrees = 45.0;
    s.clipPlanes = {{{0, 0, 5}, {0, 0, -1}, true}, {{1, 2, 3}, {0.6, 0.8, 0}, false}};
    s.cropBox = {{-50, -40, -30}, {50, 40, 30}, true};
    s.render.stepScale = 0.25;
    s.render.terminationOpacity = 0.95;
    s.render.jitter = true;
    s.render.jitterSeed = 4000000000u;
    s.render.background = {0.1, 0.2, 0.3};
    s.render.overlap = OverlapMode::MaxOpacity;
    s.render.mode = RenderMode::MaximumIntensity;
    s.volumes[0].shading = {true, 0.2, 0.7, 0.45, 33.5};
    s.volumes[0].clipping.planes = {{{3, 4, 5}, {0, 1, 0}, true}, {{0, 0, 0}, {1, 0, 0}, false}};
    s.volumes[1].clipping.cropBox = {{-10, -20, -30}, {10, 20, 30.5}, true};
    s.planes[0].clipping.planes = {{{1, 1, 1}, {0, 0, -1}, true}};
    s.playback.bpm = 72.0;
    s.playback.rPeaks = {0.1, 0.95, 1.81};
    s.playback.speed = 0.5;
    s.playback.loop = false;
    s.playback.playing = false;
    s.playback.phase = 0.3;
    s.playback.endDiastolePhase = 0.05;
    s.playback.endSystolePhase = 0.4;
    // Landmark pairs (issue 11) beside the quality fields (issue 8): both optional, both kept.
    s.landmarks = {{"apical", 0.25, {12.0, -30.5, 8.125}, {3.1, 40.2, 0.0}, false},
                   {"3D US", 2.0 / 3.0, {-1.0, 2.0, 3.0}, {4.0, 5.0, 6.000000000001}, true}};
    // Measurements (issue 22): one for all phases, one per phase (ED and ES), an angle.
    s.measurements = {{"LV", MeasurementKind::Distance, false, {{0.0, {{1.0 / 3.0, 2.0, -3.5}, {40.25, 2.0, -3.5}}}}},
                      {"LV ED-ES", MeasurementKind::Distance, true,
                       {{0.0, {{0.0, 0.0, 0.0}, {0.0, 48.2, 0.0}}}, {0.35, {{0.0, 1.0, 0.0}, {0.0, 31.7, 1e-7}}}}},
                      {"apex", MeasurementKind::Angle, false, {{0.0, {{10.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 10.0, 0.5}}}}}};
    return s;
}

void expectSameMatrix(const dmat4& a, const dmat4& b) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_EQ(a[c][r], b[c][r]) << "[" << c << "][" << r << "]";
}

void expectSameRegistration(const Registration& a, const Registration& b) {
    EXPECT_EQ(a.phases, b.phases);
    ASSERT_EQ(a.referenceFromModality.size(), b.referenceFromModality.size());
    for (std::size_t i = 0; i < a.referenceFromModality.size(); ++i)
        expectSameMatrix(a.referenceFromModality[i], b.referenceFromModality[i]);
}

void expectSameTransferFunction(const TransferFunction& a, const TransferFunction& b) {
    ASSERT_EQ(a.points.size(), b.points.size());
    for (std::size_t i = 0; i < a.points.size(); ++i) {
        EXPECT_EQ(a.points[i].value, b.points[i].value);
        EXPECT_EQ(a.points[i].rgba, b.points[i].rgba);
    }
    EXPECT_EQ(a.unitDistanceMm, b.unitDistanceMm);
}

// Every field of the scene that a file holds (the data itself is compared by frame count).
void expectSameClipping(const LayerClipping& a, const LayerClipping& b) {
    ASSERT_EQ(a.planes.size(), b.planes.size());
    for (std::size_t i = 0; i < a.planes.size(); ++i) {
        EXPECT_EQ(a.planes[i].point, b.planes[i].point);
        EXPECT_EQ(a.planes[i].normal, b.planes[i].normal);
        EXPECT_EQ(a.planes[i].enabled, b.planes[i].enabled);
    }
    EXPECT_EQ(a.cropBox.enabled, b.cropBox.enabled);
    if (a.cropBox.enabled) {
        EXPECT_EQ(a.cropBox.lo, b.cropBox.lo);
        EXPECT_EQ(a.cropBox.hi, b.cropBox.hi);
    }
}

// The scene's settings: what a file holds, the data pointers cleared (the data itself is
// compared by frame count), so that the structs' operator== compares every field a file holds,
// those a hand-written comparison would have to be told about included. A layer without a
// slice style has the default one, which a file spells out (SceneWorkspace writes one per layer).
Scene settingsOf(Scene s) {
    for (VolumeLayer& v : s.volumes) v.sequence.reset();
    for (PlaneLayer& p : s.planes) p.images.reset(), p.sourceImages.reset();
    for (std::size_t i = 0; i < s.volumes.size(); ++i) editVolumeStyle(s.workspace, i);
    for (std::size_t i = 0; i < s.planes.size(); ++i) editPlaneStyle(s.workspace, i);
    return s;
}

void expectSameScene(const Scene& a, const Scene& b) {
    ASSERT_EQ(a.volumes.size(), b.volumes.size());
    for (std::size_t i = 0; i < a.volumes.size(); ++i) {
        const VolumeLayer &x = a.volumes[i], &y = b.volumes[i];
        EXPECT_EQ(x.name, y.name);
        EXPECT_EQ(x.source, y.source);
        expectSameTransferFunction(x.transferFunction, y.transferFunction);
        EXPECT_EQ(x.opacity, y.opacity);
        EXPECT_EQ(x.visible, y.visible);
        EXPECT_EQ(x.interpolateTime, y.interpolateTime);
        expectSameRegistration(x.registration, y.registration);
        EXPECT_EQ(x.shading.enabled, y.shading.enabled);
        EXPECT_EQ(x.shading.ambient, y.shading.ambient);
        EXPECT_EQ(x.shading.diffuse, y.shading.diffuse);
        EXPECT_EQ(x.shading.specular, y.shading.specular);
        EXPECT_EQ(x.shading.shininess, y.shading.shininess);
        expectSameClipping(x.clipping, y.clipping);
        if (x.sequence && y.sequence) {
            EXPECT_EQ(x.sequence->frameCount(), y.sequence->frameCount());
        }
    }
    ASSERT_EQ(a.planes.size(), b.planes.size());
    for (std::size_t i = 0; i < a.planes.size(); ++i) {
        const PlaneLayer &x = a.planes[i], &y = b.planes[i];
        EXPECT_EQ(x.name, y.name);
        EXPECT_EQ(x.source, y.source);
        EXPECT_EQ(x.tracking.enabled, y.tracking.enabled);
        EXPECT_EQ(x.tracking.calibration, y.tracking.calibration);
        EXPECT_EQ(x.tracking.world, y.tracking.world);
        ASSERT_EQ(x.worldFromImage.size(), y.worldFromImage.size());
        for (std::size_t k = 0; k < x.worldFromImage.size(); ++k) expectSameMatrix(x.worldFromImage[k], y.worldFromImage[k]);
        EXPECT_EQ(x.window, y.window);
        EXPECT_EQ(x.level, y.level);
        EXPECT_EQ(x.colorMap, y.colorMap);
        EXPECT_EQ(x.sector, y.sector);
        EXPECT_EQ(x.opacity, y.opacity);
        EXPECT_EQ(x.visible, y.visible);
        EXPECT_EQ(x.interpolateTime, y.interpolateTime);
        expectSameRegistration(x.registration, y.registration);
        expectSameClipping(x.clipping, y.clipping);
    }
    EXPECT_EQ(a.render.mode, b.render.mode);
    EXPECT_EQ(a.camera.eye, b.camera.eye);
    EXPECT_EQ(a.camera.target, b.camera.target);
    EXPECT_EQ(a.camera.up, b.camera.up);
    EXPECT_EQ(a.camera.fovYDegrees, b.camera.fovYDegrees);
    ASSERT_EQ(a.clipPlanes.size(), b.clipPlanes.size());
    for (std::size_t i = 0; i < a.clipPlanes.size(); ++i) {
        EXPECT_EQ(a.clipPlanes[i].point, b.clipPlanes[i].point);
        EXPECT_EQ(a.clipPlanes[i].normal, b.clipPlanes[i].normal);
        EXPECT_EQ(a.clipPlanes[i].enabled, b.clipPlanes[i].enabled);
    }
    EXPECT_EQ(a.cropBox.lo, b.cropBox.lo);
    EXPECT_EQ(a.cropBox.hi, b.cropBox.hi);
    EXPECT_EQ(a.cropBox.enabled, b.cropBox.enabled);
    EXPECT_EQ(a.render.stepScale, b.render.stepScale);
    EXPECT_EQ(a.render.terminationOpacity, b.render.terminationOpacity);
    EXPECT_EQ(a.render.jitter, b.render.jitter);
    EXPECT_EQ(a.render.jitterSeed, b.render.jitterSeed);
    EXPECT_EQ(a.render.background, b.render.background);
    EXPECT_EQ(a.render.overlap, b.render.overlap);
    EXPECT_EQ(a.playback.bpm, b.playback.bpm);
    EXPECT_EQ(a.playback.rPeaks, b.playback.rPeaks);
    EXPECT_EQ(a.playback.speed, b.playback.speed);
    EXPECT_EQ(a.playback.loop, b.playback.loop);
    EXPECT_EQ(a.playback.playing, b.playback.playing);
    EXPECT_EQ(a.playback.phase, b.playback.phase);
    EXPECT_EQ(a.playback.endDiastolePhase, b.playback.endDiastolePhase);
    EXPECT_EQ(a.playback.endSystolePhase, b.playback.endSystolePhase);
    ASSERT_EQ(a.landmarks.size(), b.landmarks.size());
    for (std::size_t i = 0; i < a.landmarks.size(); ++i) {
        EXPECT_EQ(a.landmarks[i].modality, b.landmarks[i].modality);
        EXPECT_EQ(a.landmarks[i].phase, b.landmarks[i].phase);
        EXPECT_EQ(a.landmarks[i].reference, b.landmarks[i].reference);
        EXPECT_EQ(a.landmarks[i].moving, b.landmarks[i].moving);
        EXPECT_EQ(a.landmarks[i].target, b.landmarks[i].target);
    }
    ASSERT_EQ(a.measurements.size(), b.measurements.size());
    for (std::size_t i = 0; i < a.measurements.size(); ++i) {
        const Measurement &ma = a.measurements[i], &mb = b.measurements[i];
        EXPECT_EQ(ma.name, mb.name);
        EXPECT_EQ(ma.kind, mb.kind);
        EXPECT_EQ(ma.perPhase, mb.perPhase);
        ASSERT_EQ(ma.sets.size(), mb.sets.size());
        for (std::size_t k = 0; k < ma.sets.size(); ++k) {
            if (ma.perPhase) EXPECT_EQ(ma.sets[k].phase, mb.sets[k].phase);
            EXPECT_EQ(ma.sets[k].points, mb.sets[k].points) << ma.name;
        }
    }
    // Every field, through the structs' operator== (part by part, so that a failure says where).
    const Scene x = settingsOf(a), y = settingsOf(b);
    for (std::size_t i = 0; i < x.volumes.size(); ++i) {
        EXPECT_TRUE(x.volumes[i].transferFunction == y.volumes[i].transferFunction) << "volume " << i;
        EXPECT_TRUE(x.volumes[i] == y.volumes[i]) << "volume " << i;
    }
    for (std::size_t i = 0; i < x.planes.size(); ++i) {
        EXPECT_TRUE(x.planes[i].fan == y.planes[i].fan) << "plane " << i;
        EXPECT_TRUE(x.planes[i].calibration == y.planes[i].calibration) << "plane " << i;
        EXPECT_TRUE(x.planes[i].tracking == y.planes[i].tracking) << "plane " << i;
        EXPECT_TRUE(x.planes[i].worldFromImage == y.planes[i].worldFromImage) << "plane " << i;
        EXPECT_TRUE(x.planes[i] == y.planes[i]) << "plane " << i;
    }
    EXPECT_TRUE(x.camera == y.camera);
    EXPECT_TRUE(x.render == y.render);
    EXPECT_TRUE(x.playback == y.playback);
    EXPECT_TRUE(x.workspace == y.workspace);
    EXPECT_TRUE(x.landmarks == y.landmarks);
    EXPECT_TRUE(x == y) << "a field the comparisons above do not name differs";
}

// The InputError that reading `file` throws; fails the test when none is thrown.
io::InputError readError(const fs::path& file) {
    try {
        io::readScene(file);
    } catch (const io::InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no InputError reading " << file;
    return io::InputError(file, "", "none");
}

const char* validSceneText = R"({
  "format": "phasecast-scene",
  "version": 1,
  "modalities": [
    {"kind": "volume", "name": "MR", "source": "mr.nii.gz",
     "transferFunction": {"preset": "cardiac-mr", "range": [0, 100]}},
    {"kind": "volume", "source": "us.nii.gz", "opacity": 0.5,
     "registration": {"phases": [0, 0.5], "matrices": [
        [[1,0,0,1],[0,1,0,2],[0,0,1,3],[0,0,0,1]],
        [[1,0,0,4],[0,1,0,5],[0,0,1,6],[0,0,0,1]]]}},
    {"kind": "plane", "name": "A4C", "source": "plane.nii.gz", "window": 100, "level": 50,
     "pose": [[0,-1,0,10],[1,0,0,0],[0,0,1,0],[0,0,0,1]]}
  ],
  "playback": {"bpm": 75}
}
)";

fs::path validSceneDir(const std::string& name) {
    const fs::path dir = test::scratchDir(name);
    test::writeTinyVolume(dir / "mr.nii.gz", ivec3(4, 4, 3), 5);
    test::writeTinyVolume(dir / "us.nii.gz", ivec3(3, 3, 3), 2);
    test::writeTinyVolume(dir / "plane.nii.gz", ivec3(6, 4, 1), 5);
    return dir;
}

// Writes validSceneText with `from` replaced by `to` (which must occur) and reads the error.
io::InputError errorWith(const std::string& name, const std::string& from, const std::string& to) {
    const fs::path dir = validSceneDir(name);
    std::string text = validSceneText;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    test::writeText(dir / "scene.json", text);
    return readError(dir / "scene.json");
}

}  // namespace

TEST(SceneFile, ReadsAHandWrittenScene) {
    const fs::path dir = validSceneDir("scene-valid");
    test::writeText(dir / "scene.json", validSceneText);
    const Scene s = io::readScene(dir / "scene.json");
    ASSERT_EQ(s.volumes.size(), 2u);
    ASSERT_EQ(s.planes.size(), 1u);
    EXPECT_EQ(s.volumes[0].source, fs::absolute(dir / "mr.nii.gz").lexically_normal().string());
    EXPECT_EQ(s.volumes[0].sequence->frameCount(), 5u);
    EXPECT_EQ(s.volumes[1].name, "us.nii.gz");  // the file name when no name is given
    EXPECT_EQ(s.volumes[1].opacity, 0.5);
    EXPECT_EQ(s.planes[0].images->frameCount(), 5u);
    // The preset over the given range, opacity per the finest spacing (1.5 mm).
    TransferFunction expected = TransferFunction::cardiacMr(0.0, 100.0);
    expected.unitDistanceMm = 1.5;
    expectSameTransferFunction(s.volumes[0].transferFunction, expected);
    // Rows as written: the translation is the last column.
    EXPECT_EQ(dvec3(s.volumes[1].registration.at(0.5)[3]), dvec3(4, 5, 6));
    EXPECT_EQ(transformPoint(s.planes[0].worldFromImage[0], dvec3(1, 0, 0)), dvec3(10, 1, 0));
    EXPECT_EQ(s.playback.bpm, 75.0);
    EXPECT_EQ(s.planes[0].opacity, PlaneLayer{}.opacity);  // defaults where the file is silent
    // A file without the picture-quality fields (format version 1 as first written): unshaded,
    // no layer clipping, composited.
    EXPECT_FALSE(s.volumes[0].shading.enabled);
    EXPECT_FALSE(s.volumes[0].clipping.any());
    EXPECT_FALSE(s.planes[0].clipping.any());
    EXPECT_EQ(s.render.mode, RenderMode::Composite);
}

TEST(SceneFile, ShadingAndLayerClippingAsWrittenByHand) {
    const fs::path dir = validSceneDir("scene-quality");
    std::string text = validSceneText;
    const std::string tf = "\"transferFunction\"";
    text.replace(text.find(tf), tf.size(),
                 "\"shading\": {\"specular\": 0.5}, \"clipping\": {\"clipPlanes\": [{\"point\": [0, 2, 0], "
                 "\"normal\": [0, 1, 0]}]}, " + tf);
    test::writeText(dir / "scene.json", text);
    const Scene s = io::readScene(dir / "scene.json");
    EXPECT_TRUE(s.volumes[0].shading.enabled);  // an object means on
    EXPECT_EQ(s.volumes[0].shading.specular, 0.5);
    EXPECT_EQ(s.volumes[0].shading.ambient, Shading{}.ambient);
    ASSERT_EQ(s.volumes[0].clipping.planes.size(), 1u);
    EXPECT_EQ(s.volumes[0].clipping.planes[0].point, dvec3(0, 2, 0));
    EXPECT_TRUE(s.volumes[0].clipping.planes[0].enabled);
    EXPECT_FALSE(s.volumes[1].clipping.any());
}

TEST(SceneFile, RoundTripGivesTheSameScene) {
    const fs::path dir = test::scratchDir("scene-roundtrip");
    Scene original = richScene(dir);
    // What only operator== sees: a plane with an explicit fan and the user's pixel size.
    // (render.skipEmptySpace is no field of the file: only bench --no-skip turns it off, and it
    // changes no pixel.)
    PlaneLayer fan = original.planes[0];
    fan.name = "fan";
    fan.registration = {};
    fan.clipping = {};
    fan.sector = SectorMode::Fan;
    fan.fan = {true, 35.5, 2.0, 120.25, -7.5, {3.5, 0.25}};
    fan.calibration.mmPerPixel = 0.4;
    original.planes.push_back(fan);
    io::writeScene(original, dir / "scene.json");
    const Scene back = io::readScene(dir / "scene.json");
    expectSameScene(original, back);
    EXPECT_EQ(back.volumes[0].sequence->frameCount(), 4u);
    EXPECT_EQ(back.planes[0].images->frameCount(), 3u);

    // Saved elsewhere, the sources are written relative to the new file and still resolve.
    fs::create_directories(dir / "sessions" / "deep");
    io::writeScene(back, dir / "sessions" / "deep" / "saved.json");
    const std::string text = io::sceneToJsonText(back, dir / "sessions" / "deep" / "saved.json");
    EXPECT_NE(text.find("\"../../data/mr.nii.gz\""), std::string::npos) << text;
    EXPECT_NE(text.find("\"../../planes/a4c.nii.gz\""), std::string::npos);
    expectSameScene(original, io::readScene(dir / "sessions" / "deep" / "saved.json"));
}

TEST(SceneFile, WriteRefusesToOverwriteWhenAsked) {
    const fs::path dir = test::scratchDir("scene-overwrite");
    const Scene s = richScene(dir);
    io::writeScene(s, dir / "scene.json");
    EXPECT_THROW(io::writeScene(s, dir / "scene.json", io::Overwrite::No), io::OutputError);
    EXPECT_NO_THROW(io::writeScene(s, dir / "scene.json", io::Overwrite::Yes));
}

TEST(SceneFile, ALayerWithoutSourceCannotBeSaved) {
    const fs::path dir = test::scratchDir("scene-nosource");
    Scene s = richScene(dir);
    s.planes[0].source.clear();
    try {
        io::writeScene(s, dir / "scene.json");
        FAIL() << "no error";
    } catch (const io::InputError& e) {
        EXPECT_EQ(e.field(), "/modalities/2/source");
    }
    EXPECT_FALSE(fs::exists(dir / "scene.json"));
}

TEST(SceneFile, WrongValuesPointAtTheirJsonPath) {
    struct Case {
        std::string from, to, field, says;
    };
    const std::vector<Case> cases = {
        {"\"opacity\": 0.5", "\"opacity\": \"half\"", "/modalities/1/opacity", "expected a number in [0,1]"},
        {"\"opacity\": 0.5", "\"opacity\": 1.5", "/modalities/1/opacity", "found 1.5"},
        {"\"opacity\": 0.5", "\"opactiy\": 0.5", "/modalities/1/opactiy", "unknown key"},
        {"\"window\": 100", "\"window\": -1", "/modalities/2/window", "expected a number"},
        {"\"kind\": \"plane\"", "\"kind\": \"surface\"", "/modalities/2/kind", "\"volume\", \"plane\""},
        {"[0,0,0,1]]]}}", "[0,0,1,1]]]}}", "/modalities/1/registration/matrices/1/3", "[0, 0, 0, 1]"},
        {"\"phases\": [0, 0.5]", "\"phases\": [0.5, 0.2]", "/modalities/1/registration/phases/1", "ascending"},
        {"\"phases\": [0, 0.5]", "\"phases\": [0]", "/modalities/1/registration/phases", "one phase per entry"},
        {"\"range\": [0, 100]", "\"range\": [100, 0]", "/modalities/0/transferFunction/range", "lo < hi"},
        {"\"preset\": \"cardiac-mr\"", "\"preset\": \"bone\"", "/modalities/0/transferFunction/preset", "\"cardiac-mr\""},
        {"\"bpm\": 75", "\"bpm\": 0", "/playback/bpm", "(0,400]"},
        {"\"bpm\": 75", "\"bpm\": 75, \"endSystolePhase\": 1.2", "/playback/endSystolePhase", "[0,1)"},
        {"\"bpm\": 75", "\"bpm\": 75, \"rPeaks\": [1, \"x\"]", "/playback/rPeaks/1", "expected a number"},
        {"\"version\": 1", "\"version\": 99", "/version", "newer phasecast"},
        {"\"version\": 1", "\"version\": \"1\"", "/version", "integer"},
        {"\"playback\": {\"bpm\": 75}", "\"camera\": {\"eye\": [0, \"far\", 0]}", "/camera/eye/1", "expected a number"},
        {"\"playback\": {\"bpm\": 75}", "\"clipPlanes\": [{\"normal\": [0, 0, 0]}]", "/clipPlanes/0/normal", "non-zero"},
        {"\"playback\": {\"bpm\": 75}", "\"render\": {\"overlap\": \"max\"}", "/render/overlap", "\"max-opacity\""},
        {"\"playback\": {\"bpm\": 75}", "\"render\": {\"mode\": \"max\"}", "/render/mode", "\"mip\""},
        {"\"opacity\": 0.5", "\"opacity\": 0.5, \"shading\": {\"ambient\": 2}", "/modalities/1/shading/ambient", "[0,1]"},
        {"\"opacity\": 0.5", "\"opacity\": 0.5, \"shading\": {\"shiny\": 2}", "/modalities/1/shading/shiny", "unknown key"},
        {"\"opacity\": 0.5", "\"opacity\": 0.5, \"clipping\": {\"clipPlanes\": [{\"normal\": [0, 0, 0]}]}",
         "/modalities/1/clipping/clipPlanes/0/normal", "non-zero"},
        {"\"opacity\": 0.5", "\"opacity\": 0.5, \"clipping\": {\"cropBox\": {\"lo\": [1, 0, 0], \"hi\": [0, 1, 1]}}",
         "/modalities/1/clipping/cropBox/hi", "hi >= lo"},
    };
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Case& c = cases[i];
        const io::InputError e = errorWith("scene-error-" + std::to_string(i), c.from, c.to);
        EXPECT_EQ(e.field(), c.field) << c.to << ": " << e.what();
        EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << c.to << ": " << e.what();
        EXPECT_EQ(e.file().filename(), "scene.json");
    }
}

TEST(SceneFile, SyntaxErrorGivesLineAndColumn) {
    const fs::path dir = test::scratchDir("scene-syntax");
    // Line 2 lacks the comma after "version": 1; the parser notices at the end of the next
    // key, "modalities", which ends at line 3, column 14.
    test::writeText(dir / "scene.json", "{\n  \"version\": 1\n  \"modalities\": []\n}\n");
    const io::InputError e = readError(dir / "scene.json");
    EXPECT_EQ(e.field(), "line 3, column 14") << e.what();
    EXPECT_NE(std::string(e.what()).find("syntax error"), std::string::npos) << e.what();
}

TEST(SceneFile, MissingSourceNamesTheResolvedPath) {
    const fs::path dir = validSceneDir("scene-missing");
    std::string text = validSceneText;
    text.replace(text.find("\"us.nii.gz\""), 11, "\"../elsewhere/us-missing.nii.gz\"");
    test::writeText(dir / "sub" / "scene.json", text);
    // From sub/, even mr.nii.gz is missing: the first modality fails, naming sub/mr.nii.gz.
    io::InputError e = readError(dir / "sub" / "scene.json");
    EXPECT_EQ(e.field(), "/modalities/0/source");
    EXPECT_NE(std::string(e.what()).find((fs::absolute(dir) / "sub" / "mr.nii.gz").lexically_normal().string()),
              std::string::npos) << e.what();

    test::writeText(dir / "scene.json", text);
    e = readError(dir / "scene.json");
    EXPECT_EQ(e.field(), "/modalities/1/source");
    const std::string tried = (fs::absolute(dir).parent_path() / "elsewhere" / "us-missing.nii.gz").lexically_normal().string();
    EXPECT_NE(std::string(e.what()).find(tried), std::string::npos) << e.what();
}

TEST(SceneFile, RegistrationFromTransformFiles) {
    const fs::path dir = validSceneDir("scene-transform-files");
    const dmat4 movingFromFixed = someRigid(12.0, {3, -4, 5});
    io::writeItkTransform(movingFromFixed, dir / "us-to-mr.tfm", io::Overwrite::Yes);
    const dmat4 plain = someRigid(-7.0, {1, 1, 1});
    test::writeText(dir / "plane.txt", io::formatMatrix4(plain));
    std::string text = validSceneText;
    const std::string inlineReg = text.substr(text.find("\"registration\""), text.find("]]]}}") + 4 - text.find("\"registration\""));
    text.replace(text.find(inlineReg), inlineReg.size(), "\"registration\": {\"file\": \"us-to-mr.tfm\"}");
    text.replace(text.find("\"window\""), 0, "\"registration\": {\"phases\": [0.25], \"files\": [\"plane.txt\"]}, ");
    test::writeText(dir / "scene.json", text);
    const Scene s = io::readScene(dir / "scene.json");
    // ITK maps fixed (MR) points into the moving (US) image: the scene holds the inverse.
    const dmat4 got = s.volumes[1].registration.at(0.0);
    const dmat4 want = glm::inverse(movingFromFixed);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(got[c][r], want[c][r], 1e-9);
    ASSERT_EQ(s.planes[0].registration.referenceFromModality.size(), 1u);
    EXPECT_EQ(s.planes[0].registration.phases, std::vector<double>{0.25});
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(s.planes[0].registration.referenceFromModality[0][c][r], plain[c][r], 1e-12);
}

TEST(SceneFile, FramePhasesFromTheSceneMustMatchTheFrames) {
    const fs::path dir = validSceneDir("scene-frame-phases");
    std::string text = validSceneText;
    text.replace(text.find("\"window\""), 0, "\"framePhases\": [0, 0.1, 0.2, 0.5, 0.9], ");
    test::writeText(dir / "scene.json", text);
    const Scene s = io::readScene(dir / "scene.json");
    EXPECT_EQ(s.planes[0].images->framePhases, (std::vector<double>{0, 0.1, 0.2, 0.5, 0.9}));
    EXPECT_EQ(s.planes[0].images->phaseSource, PhaseSource::Scene);
    // They survive a round trip.
    io::writeScene(s, dir / "again.json");
    EXPECT_EQ(io::readScene(dir / "again.json").planes[0].images->framePhases, s.planes[0].images->framePhases);

    text.replace(text.find("0, 0.1, 0.2, 0.5, 0.9"), 21, "0, 0.5");
    test::writeText(dir / "scene.json", text);
    const io::InputError e = readError(dir / "scene.json");
    EXPECT_EQ(e.field(), "/modalities/2/framePhases");
    EXPECT_NE(std::string(e.what()).find("one phase per frame of the source (5)"), std::string::npos) << e.what();
}

TEST(SceneFile, AVolumeAsAPlaneIsRefused) {
    const io::InputError e = errorWith("scene-plane-3d", "\"source\": \"plane.nii.gz\"", "\"source\": \"mr.nii.gz\"");
    EXPECT_EQ(e.field(), "/modalities/2/source");
    EXPECT_NE(std::string(e.what()).find("2D image sequence"), std::string::npos) << e.what();
}

TEST(SceneFile, TrackedPlaneTakesItsPosesFromTheSequence) {
    PHASECAST_REQUIRE_DATA("us-tracked-plus/SpinePhantomFreehand.igs.mha");
    const fs::path data = test::dataDir() / "us-tracked-plus";
    const fs::path dir = test::scratchDir("scene-tracked");
    test::writeTinyVolume(dir / "mr.nii.gz", ivec3(4, 4, 3), 2);
    const std::string text = R"({"version": 1, "modalities": [
        {"kind": "volume", "source": "mr.nii.gz"},
        {"kind": "plane", "source": ")" + (data / "SpinePhantomFreehand.igs.mha").string() + R"(",
         "poses": "tracked",
         "tracking": {"calibration": ")" + (data / "config" / "PlusDeviceSet_SpinePhantomFreehandReconstructionOnly.xml").string() + R"("}}]})";
    test::writeText(dir / "scene.json", text);
    const Scene s = io::readScene(dir / "scene.json");
    ASSERT_EQ(s.planes.size(), 1u);
    const PlaneLayer& p = s.planes[0];
    EXPECT_TRUE(p.tracking.enabled);
    EXPECT_EQ(p.images->frameCount(), 21u);
    ASSERT_EQ(p.worldFromImage.size(), 21u);
    // A freehand sweep: the probe moves between the first and the last frame.
    EXPECT_GT(glm::length(dvec3(p.worldFromImage[0][3]) - dvec3(p.worldFromImage[20][3])), 1.0);
    // Saved, the plane says "tracked" rather than 21 matrices, and reads back the same.
    const std::string saved = io::sceneToJsonText(s, dir / "saved.json");
    EXPECT_NE(saved.find("\"poses\": \"tracked\""), std::string::npos);
    io::writeScene(s, dir / "saved.json");
    expectSameScene(s, io::readScene(dir / "saved.json"));
}

TEST(SceneFile, TheCallersLayerCountCheckRefusesBeforeLoading) {
    // The renderer's limits live in render (render::checkLayerCounts); the reader only asks the
    // caller's check, with the counts of the parsed file, and names the field when it refuses.
    const fs::path dir = validSceneDir("scene-layer-check");
    test::writeText(dir / "scene.json", validSceneText);
    std::size_t volumes = 0, planes = 0;
    const Scene s = io::readScene(dir / "scene.json", {}, [&](std::size_t v, std::size_t p) { volumes = v, planes = p; });
    EXPECT_EQ(volumes, 2u);
    EXPECT_EQ(planes, 1u);
    EXPECT_EQ(s.volumes.size(), 2u);
    try {
        io::readScene(dir / "scene.json", {}, [](std::size_t, std::size_t) { throw std::invalid_argument("at most 1 volume modalities, found 2"); });
        ADD_FAILURE() << "the check's refusal was not thrown";
    } catch (const io::InputError& e) {
        EXPECT_EQ(e.field(), "/modalities");
        EXPECT_NE(std::string(e.what()).find("scene.json: /modalities: at most 1 volume modalities, found 2"), std::string::npos) << e.what();
    }
}

// A live plane (issue 21): its address is checked and kept, no file is read, it arrives without
// images (the viewer's receiver brings them), and it saves back as the same address, no pose.
TEST(SceneFile, ALivePlaneKeepsItsAddressAndReadsNoFile) {
    const fs::path dir = validSceneDir("scene-live");
    std::string text = validSceneText;
    const std::string plane = R"({"kind": "plane", "name": "A4C", "source": "plane.nii.gz", "window": 100, "level": 50,
     "pose": [[0,-1,0,10],[1,0,0,0],[0,0,1,0],[0,0,0,1]]})";
    ASSERT_NE(text.find(plane), std::string::npos);
    text.replace(text.find(plane), plane.size(), R"({"kind": "plane", "source": "igtl://plus-host:18944/Image_Reference", "sector": "all",
     "registration": {"matrix": [[1,0,0,5],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}})");
    test::writeText(dir / "scene.json", text);
    const fusion::Scene s = io::readScene(dir / "scene.json");
    ASSERT_EQ(s.planes.size(), 1u);
    const fusion::PlaneLayer& p = s.planes[0];
    EXPECT_EQ(p.source, "igtl://plus-host:18944/Image_Reference");
    EXPECT_EQ(p.name, "live Image_Reference");
    EXPECT_FALSE(p.images) << "no frame before the viewer connects";
    EXPECT_TRUE(p.worldFromImage.empty());
    EXPECT_EQ(p.sector, fusion::SectorMode::All);
    EXPECT_DOUBLE_EQ(p.registration.at(0.0)[3][0], 5.0);
    // Saved: the address as written, no pose; read again: the same settings.
    fusion::Scene withPose = s;
    withPose.planes[0].worldFromImage = {dmat4(2.0)};  // a frame's pose while viewing is not saved
    io::writeScene(withPose, dir / "saved.json");
    const nlohmann::json saved = nlohmann::json::parse(std::ifstream(dir / "saved.json"));
    EXPECT_EQ(saved["modalities"][2]["source"], "igtl://plus-host:18944/Image_Reference");
    EXPECT_FALSE(saved["modalities"][2].contains("pose"));
    const fusion::Scene again = io::readScene(dir / "saved.json");
    EXPECT_EQ(again.planes[0].source, p.source);
    EXPECT_EQ(again.planes[0].registration, p.registration);
}

TEST(SceneFile, ABadLiveAddressOrAFileKeyOnALivePlaneIsRefusedAtItsPointer) {
    const std::string plane = "\"source\": \"plane.nii.gz\"";
    struct Case {
        std::string to, field, says;
    };
    const std::vector<Case> cases = {
        {"\"source\": \"igtl://plus-host:99999/Image\"", "/modalities/2/source", "port"},
        {"\"source\": \"igtl://:18944/Image\"", "/modalities/2/source", "no host"},
        {"\"source\": \"igtl://h/ADeviceNameLongerThanTwenty\"", "/modalities/2/source", "20 characters"},
        // The plane of validSceneText has a pose: a live plane is posed by its messages.
        {"\"source\": \"igtl://plus-host/Image_Reference\"", "/modalities/2/pose", "live"},
    };
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const io::InputError e = errorWith("scene-live-error-" + std::to_string(i), plane, cases[i].to);
        EXPECT_EQ(e.field(), cases[i].field) << cases[i].to << ": " << e.what();
        EXPECT_NE(std::string(e.what()).find(cases[i].says), std::string::npos) << cases[i].to << ": " << e.what();
    }
}
