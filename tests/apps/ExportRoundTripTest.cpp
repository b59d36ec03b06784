// `phasecast export` round trip: the phantom scene (MR, 3D ultrasound with a per-phase
// registration, two planes) exported as Slicer and PLUS files with ITK transforms, read back
// through the exported scene file, must hold the same data, place every frame alike and render
// the same pictures (render::RayCaster::render on both scenes, several phases).
#include "scene/SceneTestFiles.h"
#include "support/GlFixture.h"
#include "support/ImageCompare.h"
#include "support/RunCommand.h"
#include "support/TestData.h"

#include "fusion/PlaneTexels.h"
#include "fusion/SceneFrame.h"
#include "io/InputError.h"
#include "io/scene/PhantomScene.h"
#include "io/scene/SceneExport.h"
#include "io/scene/SlicerMarkups.h"
#include "io/scene/SceneFile.h"
#include "io/output/InputRegistry.h"
#include "io/output/OutputError.h"
#include "render/GpuScene.h"
#include "render/RayCaster.h"

#include <nlohmann/json.hpp>

#include <fstream>

using namespace phasecast;
using test::quoted;

namespace {

// As tests/render/RayCastReferenceTest.cpp: 40 dB is about 2.5 grey levels RMS; a misplaced
// plane, a wrong registration or a frame from another phase costs far more.
constexpr double MinPsnr = 40.0;
const ivec2 Size{128, 128};

struct RoundTrip {
    fusion::Scene original, exported;
    io::ExportedScene files;
};

RoundTrip exportPhantom() {
    // The inputs an earlier test of this process read (the same phantom files, about to be
    // written again) are not this test's: one command is one process, a gtest binary is not.
    io::forgetInputs();
    const auto dir = test::scratchDir("export-round-trip");
    io::PhantomSceneOptions o;
    o.mr.size = 32;
    o.mr.phases = 5;
    o.apicalFrames = 7;
    o.shortAxisFrames = 6;
    o.planeSizePixels = 96;
    o.planePixelMm = 1.4;
    o.volume.frames = 4;
    o.volume.size = 24;
    o.volume.spacingMm = 5.0;
    const io::PhantomSceneFiles in = io::writePhantomScene(dir / "in", o);
    RoundTrip t;
    t.original = io::readScene(in.scene);
    t.files = io::exportScene(t.original, dir / "out", io::Overwrite::No);
    t.exported = io::readScene(t.files.scene);
    return t;
}

class ExportRoundTrip : public test::GlTest {};

// The world corners of plane `plane`'s frame at `phase`: (u, v) = (0,0), (1,0), (0,1), (1,1).
std::vector<dvec3> planeCorners(const fusion::Scene& scene, std::size_t plane, double phase) {
    const dmat4 m = fusion::frameAt(scene, phase).planes.at(plane).worldFromTexture;
    std::vector<dvec3> corners;
    for (double v : {0.0, 1.0})
        for (double u : {0.0, 1.0}) corners.push_back(transformPoint(m, dvec3(u, v, 0.5)));
    return corners;
}

void expectSamePlaneGeometry(const fusion::Scene& a, const fusion::Scene& b, std::size_t plane) {
    for (double phase : {0.0, 0.13, 0.5, 0.87}) {
        const std::vector<dvec3> ca = planeCorners(a, plane, phase), cb = planeCorners(b, plane, phase);
        for (std::size_t k = 0; k < ca.size(); ++k)
            EXPECT_LT(glm::distance(ca[k], cb[k]), 1e-6) << "corner " << k << " at phase " << phase;
    }
}

nlohmann::json readJson(const std::filesystem::path& file) {
    nlohmann::json j;
    std::ifstream(file) >> j;
    return j;
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

}  // namespace

// A plane with the user's pixel size (and a fan in mm at that size): the PLUS file holds the
// scale in its ImageToReference, the exported scene no second one, so the plane's corners and
// its fan are where they were. An old export that kept both is refused naming the field.
TEST(ExportRoundTripIo, APlaneWithTheUsersPixelSizeKeepsItsCornersAndFan) {
    io::forgetInputs();
    const auto dir = test::scratchDir("export-pixel-size");
    test::writeTinyVolume(dir / "in" / "mr.nii.gz", {6, 6, 4}, 4);
    test::writeTinyVolume(dir / "in" / "echo.nii.gz", {16, 20, 1}, 12);
    test::writeText(dir / "in" / "scene.json", R"({"format": "phasecast-scene", "version": 2, "modalities": [
        {"kind": "volume", "source": "mr.nii.gz"},
        {"kind": "plane", "name": "echo", "source": "echo.nii.gz", "mmPerPixel": 0.3,
         "pose": [[0, -1, 0, 12], [1, 0, 0, -3], [0, 0, 1, 7.5], [0, 0, 0, 1]],
         "fan": {"apexPixel": [8, 0], "halfAngleDegrees": 30, "nearMm": 0.65, "farMm": 4.45}}]})");
    const fusion::Scene original = io::readScene(dir / "in" / "scene.json");
    ASSERT_EQ(original.planes.at(0).images->geometry.spacing.x, 0.3);
    const io::ExportedScene files = io::exportScene(original, dir / "out", io::Overwrite::No);
    const fusion::Scene exported = io::readScene(files.scene);

    expectSamePlaneGeometry(original, exported, 0);
    // The width is 16 pixels of 0.3 mm, as entered (not 0.09 mm: the scale applied twice).
    const std::vector<dvec3> c = planeCorners(exported, 0, 0.0);
    EXPECT_NEAR(glm::distance(c[0], c[1]), 16 * 0.3, 1e-9);
    EXPECT_NEAR(glm::distance(c[0], c[2]), 20 * 0.3, 1e-9);
    // The same pixels are in the fan.
    const fusion::PlaneLayer &a = original.planes[0], &b = exported.planes[0];
    const fusion::PlaneTexels ta = fusion::planeTexels(*a.images, 0, a.sector, a.fan);
    const fusion::PlaneTexels tb = fusion::planeTexels(*b.images, 0, b.sector, b.fan);
    int inFan = 0;
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 16; ++x) {
            EXPECT_EQ(tb.inSector(x, y), ta.inSector(x, y)) << x << ", " << y;
            inFan += ta.inSector(x, y);
        }
    EXPECT_GT(inFan, 20) << "the fan holds pixels";
    EXPECT_LT(inFan, 16 * 20 - 20) << "and leaves some out";

    nlohmann::json scene = readJson(files.scene);
    nlohmann::json& plane = scene["modalities"][1];
    EXPECT_FALSE(plane.contains("mmPerPixel")) << plane.dump();
    EXPECT_EQ(plane["poses"], "tracked");
    // What the export wrote before: the scale in the file and in the scene.
    plane["mmPerPixel"] = 0.3;
    test::writeText(dir / "out" / "twice.json", scene.dump());
    try {
        io::readScene(dir / "out" / "twice.json");
        FAIL() << "a tracked plane with a second pixel size was read";
    } catch (const io::InputError& e) {
        EXPECT_EQ(e.field(), "/modalities/1/mmPerPixel") << e.what();
    }
}

// The reported scene: ACDC patient001 with the real echo (no pixel size of its own) at 0.3 mm.
TEST(ExportRoundTripIo, TheEchoAtTheUsersPixelSizeKeepsItsCorners) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient001/patient001_4d.nii.gz");
    PHASECAST_REQUIRE_DATA("us-2d-echo/US-PAL-8-10x-echo.dcm");
    io::forgetInputs();
    const auto dir = test::scratchDir("export-echo");
    test::writeText(dir / "scene.json", R"({"format": "phasecast-scene", "version": 2, "modalities": [
        {"kind": "volume", "name": "MR", "source": ")" + (test::dataDir() / "mr-4d-acdc/patient001/patient001_4d.nii.gz").string() + R"("},
        {"kind": "plane", "name": "echo", "source": ")" + (test::dataDir() / "us-2d-echo/US-PAL-8-10x-echo.dcm").string() +
                                                       R"(", "mmPerPixel": 0.3}]})");
    const fusion::Scene original = io::readScene(dir / "scene.json");
    const io::ExportedScene files = io::exportScene(original, dir / "out", io::Overwrite::No);
    const fusion::Scene exported = io::readScene(files.scene);
    expectSamePlaneGeometry(original, exported, 0);
    const std::vector<dvec3> c = planeCorners(exported, 0, 0.0);
    EXPECT_NEAR(glm::distance(c[0], c[1]), 600 * 0.3, 1e-6);  // 600 x 430 pixels
    EXPECT_NEAR(glm::distance(c[0], c[2]), 430 * 0.3, 1e-6);
    EXPECT_FALSE(readJson(files.scene)["modalities"][1].contains("mmPerPixel"));
}

TEST(ExportRoundTripIo, LandmarkPairsBecomeSlicerMarkupsPairedByLabel) {
    io::forgetInputs();
    const auto dir = test::scratchDir("export-landmarks");
    io::PhantomSceneOptions o;
    o.mr.size = 24;
    o.mr.phases = 3;
    o.apicalFrames = 3;
    o.shortAxisFrames = 3;
    o.planeSizePixels = 48;
    o.volume.frames = 2;
    o.volume.size = 12;
    fusion::Scene scene = io::readScene(io::writePhantomScene(dir / "in", o).scene);
    const std::string plane = scene.planes.at(0).name;
    scene.landmarks = {{plane, 0.25, {1.0, 2.0, 3.0}, {4.0, 5.0, 6.0}, false},
                       {plane, 0.25, {-7.5, 8.0, 9.25}, {10.0, -11.0, 12.0}, false},
                       {plane, 0.5, {0.5, 0.25, 0.125}, {3.0, 2.0, 1.0}, true}};
    const io::ExportedScene files = io::exportScene(scene, dir / "out", io::Overwrite::No);
    std::vector<std::filesystem::path> markups;
    for (const auto& f : files.files)
        if (f.string().ends_with(".mrk.json")) markups.push_back(f);
    ASSERT_EQ(markups.size(), 1u);
    const std::vector<io::MarkupList> lists = io::readSlicerMarkups(markups[0]);
    ASSERT_EQ(lists.size(), 2u);
    const io::LandmarkFile pairs = io::pairByLabel(lists[0], lists[1], markups[0]);
    ASSERT_EQ(pairs.fit.a.size(), 2u);
    ASSERT_EQ(pairs.heldOut.a.size(), 1u) << "the held-out target is read back held out";
    for (std::size_t i = 0; i < 3; ++i) {
        const fusion::LandmarkPairs& set = i < 2 ? pairs.fit : pairs.heldOut;
        EXPECT_LT(glm::length(set.a[i % 2] - scene.landmarks[i].reference), 1e-9) << i;
        EXPECT_LT(glm::length(set.b[i % 2] - scene.landmarks[i].moving), 1e-9) << i;
    }
    EXPECT_EQ(lists[0].points[2].label.front(), 'T') << "the held-out target is labelled";
}

TEST(ExportRoundTripIo, WritesSlicerPlusAndItkFiles) {
    const RoundTrip t = exportPhantom();
    std::size_t seq = 0, igs = 0, tfm = 0;
    for (const auto& f : t.files.files) {
        const std::string name = f.filename().string();
        seq += name.size() > 9 && name.substr(name.size() - 9) == ".seq.nrrd";
        igs += name.size() > 8 && name.substr(name.size() - 8) == ".igs.mha";
        tfm += f.extension() == ".tfm";
        EXPECT_TRUE(std::filesystem::is_regular_file(f)) << f;
    }
    EXPECT_EQ(seq, t.original.volumes.size());
    EXPECT_EQ(igs, t.original.planes.size());
    EXPECT_EQ(tfm, t.original.volumes[1].registration.referenceFromModality.size());
    // Reading the exported scene made every file it wrote an input of this process (the PLUS
    // planes through readTrackedSequence too), so that no later output replaces one.
    for (const auto& f : t.files.files) EXPECT_TRUE(io::inputAt(f).has_value()) << f;
    // A second export into the same folder refuses to replace the files (exit 5: output refused).
    EXPECT_THROW(io::exportScene(t.original, t.files.scene.parent_path(), io::Overwrite::No), io::OutputError);
}

TEST(ExportRoundTripIo, ReadsBackTheSameScene) {
    const RoundTrip t = exportPhantom();
    ASSERT_EQ(t.exported.volumes.size(), t.original.volumes.size());
    ASSERT_EQ(t.exported.planes.size(), t.original.planes.size());
    for (std::size_t i = 0; i < t.original.volumes.size(); ++i) {
        SCOPED_TRACE(t.original.volumes[i].name);
        const auto& a = *t.original.volumes[i].sequence;
        const auto& b = *t.exported.volumes[i].sequence;
        ASSERT_EQ(b.frameCount(), a.frameCount());
        EXPECT_EQ(b.geometry.dims, a.geometry.dims);
        EXPECT_LT(glm::distance(b.geometry.origin, a.geometry.origin), 1e-6);
        EXPECT_EQ(b.framePhases, a.framePhases);
        for (std::size_t f = 0; f < a.frameCount(); ++f)
            for (std::size_t v : {std::size_t(0), a.geometry.voxelCount() / 2, a.geometry.voxelCount() - 1})
                EXPECT_NEAR(b.value(f, v), a.value(f, v), 1e-3 * std::max(1.0, std::abs(a.value(f, v))));
    }
    // Every frame of every modality lands where it did, at phases between the keys too.
    for (double phase : {0.0, 0.13, 0.5, 0.87}) {
        const fusion::SceneFrame a = fusion::frameAt(t.original, phase), b = fusion::frameAt(t.exported, phase);
        ASSERT_EQ(a.volumes.size(), b.volumes.size());
        for (std::size_t i = 0; i < a.volumes.size(); ++i) {
            EXPECT_EQ(a.volumes[i].frames.a, b.volumes[i].frames.a);
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r)
                    EXPECT_NEAR(a.volumes[i].textureFromWorld[c][r], b.volumes[i].textureFromWorld[c][r], 1e-9) << "volume " << i;
        }
        ASSERT_EQ(a.planes.size(), b.planes.size());
        for (std::size_t i = 0; i < a.planes.size(); ++i) {
            EXPECT_EQ(a.planes[i].frames.a, b.planes[i].frames.a);
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r)
                    EXPECT_NEAR(a.planes[i].worldFromTexture[c][r], b.planes[i].worldFromTexture[c][r], 1e-6) << "plane " << i;
        }
    }
}

TEST_F(ExportRoundTrip, RendersTheSamePictures) {
    const RoundTrip t = exportPhantom();
    render::GpuScene gpuA, gpuB;
    gpuA.sync(t.original);
    gpuB.sync(t.exported);
    render::RayCaster caster;
    for (double phase : {0.0, 0.37, 0.7}) {
        const auto a = caster.render(t.original, fusion::frameAt(t.original, phase), gpuA, Size);
        const auto b = caster.render(t.exported, fusion::frameAt(t.exported, phase), gpuB, Size);
        const test::ImageDifference d = test::compareImages(b, a);
        const std::string name = "export-round-trip-" + std::to_string(int(phase * 100));
        std::printf("[ PSNR     ] %s: %.1f dB (max diff %d)\n", name.c_str(), d.psnr, d.maxDifference);
        EXPECT_GT(test::coveredFraction(a), 0.05) << "the original picture shows nothing";
        EXPECT_GE(d.psnr, MinPsnr) << "pictures in " << test::writeFailureImages(name, b, a);
    }
}

// The reported commands: `export` of the ACDC simulate-us scene, then `render --phases ed,es` of
// the exported scene picks Info.cfg's frames (ED 1, ES 12: frames 0 and 11).
TEST(ExportCommand, AcdcEdEsSurviveForRender) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient001/patient001_4d.nii.gz");
    const auto dir = test::scratchDir("export-ed-es");
    const auto mr = test::dataDir() / "mr-4d-acdc/patient001/patient001_4d.nii.gz";
    const auto sim = test::runPhasecast("simulate-us " + quoted(mr.string()) + " --out " + quoted((dir / "sim").string()));
    ASSERT_EQ(sim.exitCode, 0) << sim.output;
    const auto exported = test::runPhasecast("export " + quoted((dir / "sim" / "scene.json").string()) + " --out " +
                                             quoted((dir / "exp").string()));
    ASSERT_EQ(exported.exitCode, 0) << exported.output;
    const nlohmann::json playback = readJson(dir / "exp" / "scene.json")["playback"];
    EXPECT_NEAR(playback.value("endDiastolePhase", -1.0), 0.0, 1e-12) << playback.dump();
    EXPECT_NEAR(playback.value("endSystolePhase", -1.0), 11.0 / 30.0, 1e-12) << playback.dump();  // 30 frames
    const auto r = test::runPhasecast("render " + quoted((dir / "exp" / "scene.json").string()) + " --out " +
                                      quoted((dir / "pictures").string()) + " --phases ed,es --size 32x32 --quiet");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(std::filesystem::exists(dir / "pictures" / "phase_000.png"));
    EXPECT_TRUE(std::filesystem::exists(dir / "pictures" / "phase_011.png"));
}

// The echo has no pixel size of its own: without one in the scene the command says so once;
// with the scene's "mmPerPixel" it says nothing.
TEST(ExportCommand, TheNoScaleWarningIsSaidOnceAndOnlyWithoutAScale) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient001/patient001_4d.nii.gz");
    PHASECAST_REQUIRE_DATA("us-2d-echo/US-PAL-8-10x-echo.dcm");
    const auto dir = test::scratchDir("export-echo-warning");
    const auto scene = [&](const std::string& name, const std::string& fields) {
        test::writeText(dir / name, R"({"format": "phasecast-scene", "version": 2, "modalities": [
            {"kind": "volume", "source": ")" + (test::dataDir() / "mr-4d-acdc/patient001/patient001_4d.nii.gz").string() + R"("},
            {"kind": "plane", "name": "echo", "source": ")" + (test::dataDir() / "us-2d-echo/US-PAL-8-10x-echo.dcm").string() +
                                                            "\"" + fields + "}]}");
        return quoted((dir / name).string());
    };
    const auto without = test::runPhasecast("export " + scene("without.json", "") + " --out " + quoted((dir / "a").string()));
    ASSERT_EQ(without.exitCode, 0) << without.output;
    EXPECT_EQ(count(without.output, "assumed image depth"), 1u) << without.output;
    EXPECT_NE(without.output.find("warning: echo has no pixel size"), std::string::npos) << without.output;
    const auto with = test::runPhasecast("export " + scene("with.json", R"(, "mmPerPixel": 0.3)") + " --out " + quoted((dir / "b").string()));
    ASSERT_EQ(with.exitCode, 0) << with.output;
    EXPECT_EQ(count(with.output, "assumed image depth"), 0u) << with.output;
}

// Issue 22: the echo's timestamps are its 76 ms frames (0, 0.076, ... s), not tenths of the
// MR's 1000 ms cycle; the ACDC MR's .seq.nrrd keeps its int16 samples with the rescale beside
// them, and reads back to the same physical values.
TEST(ExportRoundTripIo, KeepsTheEchosFrameTimeAndTheMrsSampleType) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient001/patient001_4d.nii.gz");
    PHASECAST_REQUIRE_DATA("us-2d-echo/US-PAL-8-10x-echo.dcm");
    io::forgetInputs();
    const auto dir = test::scratchDir("export-echo-timing");
    test::writeText(dir / "scene.json", R"({"format": "phasecast-scene", "version": 2, "modalities": [
        {"kind": "volume", "name": "MR", "source": ")" + (test::dataDir() / "mr-4d-acdc/patient001/patient001_4d.nii.gz").string() + R"("},
        {"kind": "plane", "name": "echo", "source": ")" + (test::dataDir() / "us-2d-echo/US-PAL-8-10x-echo.dcm").string() +
                                                       R"(", "mmPerPixel": 0.3}]})");
    const fusion::Scene original = io::readScene(dir / "scene.json");
    ASSERT_NEAR(original.planes[0].images->frameTimeMs, 76.0, 1e-9);
    const io::ExportedScene files = io::exportScene(original, dir / "out", io::Overwrite::No);
    const auto headerOf = [](const std::filesystem::path& file) {
        std::string text(8192, '\0');
        std::ifstream(file, std::ios::binary).read(text.data(), std::streamsize(text.size()));
        return text.substr(0, text.find("\n\n"));
    };
    std::string plus, nrrd;
    for (const auto& f : files.files) {
        if (f.string().ends_with(".igs.mha")) plus = headerOf(f);
        if (f.string().ends_with(".seq.nrrd")) nrrd = headerOf(f);
    }
    const auto timestamp = [&](int k) {
        const std::string key = "Seq_Frame000" + std::to_string(k) + "_Timestamp = ";
        const std::size_t at = plus.find(key);
        return at == std::string::npos ? -1.0 : std::stod(plus.substr(at + key.size(), 30));
    };
    for (int k = 0; k < 10; ++k) EXPECT_NEAR(timestamp(k), 0.076 * k, 1e-9) << "frame " << k << "\n" << plus.substr(0, 2000);
    EXPECT_NE(nrrd.find("type: short\n"), std::string::npos) << nrrd;
    EXPECT_NE(nrrd.find("phasecast rescale slope:="), std::string::npos) << nrrd;

    const fusion::Scene exported = io::readScene(files.scene);
    EXPECT_NEAR(exported.planes[0].images->frameTimeMs, 76.0, 1e-6);
    const fusion::VolumeSequence &a = *original.volumes[0].sequence, &b = *exported.volumes[0].sequence;
    EXPECT_EQ(b.scalarType, fusion::ScalarType::Int16);
    ASSERT_EQ(b.frameCount(), a.frameCount());
    EXPECT_EQ(*b.frames[7], *a.frames[7]) << "the stored samples, byte for byte";
    for (std::size_t i = 0; i < a.geometry.voxelCount(); i += 997) EXPECT_DOUBLE_EQ(b.value(7, i), a.value(7, i)) << i;
}
