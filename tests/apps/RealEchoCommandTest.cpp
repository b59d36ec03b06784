// Issue 20, from the command line: an echo DICOM or a tracked PLUS sweep opens alone as a
// plane-only scene (`render` draws the echo, its fan at the assumed cardiac depth; the sweep is
// a plane through its own frames); `export` given an image file writes the scene it makes of it
// as `render` does, `register` says in one line what it needs (never a JSON parser error); and
// `phasecast landmarks` fits the real RESECT .tag file and writes one that reads back alike.
#include "support/RunCommand.h"
#include "support/TestData.h"

#include "io/scene/MniTagFile.h"
#include "io/scene/SceneFile.h"
#include "io/video/PngWriter.h"

#include <fstream>
#include <regex>

using namespace phasecast;
using test::quoted;
namespace fs = std::filesystem;

namespace {

// Pixels brighter than a dark background, and whether any of them is coloured.
std::pair<std::size_t, bool> litPixels(const fusion::RgbaImage& picture) {
    std::size_t lit = 0;
    bool colour = false;
    for (std::size_t i = 0; i + 3 < picture.pixels.size(); i += 4) {
        const int r = picture.pixels[i], g = picture.pixels[i + 1], b = picture.pixels[i + 2];
        if (r + g + b > 60) ++lit;
        if (std::abs(r - g) > 40 || std::abs(g - b) > 40) colour = true;
    }
    return {lit, colour};
}

}  // namespace

TEST(RealEchoCommand, AnEchoDicomRendersAloneAsAPlane) {
    PHASECAST_REQUIRE_DATA("us-2d-echo/US-PAL-8-10x-echo.dcm");
    const fs::path dir = test::scratchDir("echo-alone");
    const auto r = test::runPhasecast("render " + quoted((test::dataDir() / "us-2d-echo/US-PAL-8-10x-echo.dcm").string()) +
                                      " --out " + quoted(dir.string()) + " --size 96x72 --phases 0 --no-annotations --quiet");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output.find("open it from a scene file"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("assumed image depth of 160 mm"), std::string::npos) << "the assumed scale is said: " << r.output;
    const fusion::RgbaImage picture = io::readPng(dir / "phase_000.png");
    const auto [lit, colour] = litPixels(picture);
    // Face-on, the fan shows (the camera fits the whole 600 x 430 picture), with its colour-Doppler box.
    EXPECT_GT(lit, std::size_t(96 * 72 / 50)) << "the echo shows";
    EXPECT_TRUE(colour) << "the colour Doppler shows";
}

TEST(RealEchoCommand, ATrackedSweepOpensAloneAsAPlaneThroughItsFrames) {
    PHASECAST_REQUIRE_DATA("us-tracked-plus/SpinePhantomFreehand.igs.mha");
    const fs::path dir = test::scratchDir("sweep-alone");
    const auto r = test::runPhasecast("render " + quoted((test::dataDir() / "us-tracked-plus/SpinePhantomFreehand.igs.mha").string()) +
                                      " --out " + quoted(dir.string()) + " --size 64x48 --phases 0 --no-annotations --quiet");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    // A raw sweep has no calibration in the file: it says so, and shows the frames unplaced.
    EXPECT_NE(r.output.find("no transform chain from Image to Reference"), std::string::npos) << r.output;
    EXPECT_GT(litPixels(io::readPng(dir / "phase_000.png")).first, 0u);
}

TEST(RealEchoCommand, ExportAndRegisterTakeAnImageFile) {
    const fs::path dir = test::scratchDir("export-image-file");
    ASSERT_EQ(test::runPhasecast("phantom --out " + quoted((dir / "ph").string()) + " --size 16 --phases 2").exitCode, 0);
    const fs::path mr = dir / "ph" / "mr.nii.gz";
    const auto exported = test::runPhasecast("export " + quoted(mr.string()) + " --out " + quoted((dir / "out").string()));
    ASSERT_EQ(exported.exitCode, 0) << exported.output;
    const fusion::Scene back = io::readScene(dir / "out" / "scene.json");
    ASSERT_EQ(back.volumes.size(), 1u);
    EXPECT_EQ(back.volumes[0].sequence->frameCount(), 2u);
    const auto registered = test::runPhasecast("register " + quoted(mr.string()) + " --moving echo --out " + quoted((dir / "t.tfm").string()));
    EXPECT_EQ(registered.exitCode, 3) << registered.output;
    EXPECT_NE(registered.output.find("register needs a scene of the reference MR and the layer to move"), std::string::npos)
        << registered.output;
    EXPECT_EQ(registered.output.find("parse"), std::string::npos) << "no JSON parser error: " << registered.output;
    EXPECT_EQ(std::count(registered.output.begin(), registered.output.end(), '\n'), 1) << "one line: " << registered.output;
}

TEST(RealEchoCommand, LandmarksFitTheResectTagFileAndWriteOneThatReadsBack) {
    PHASECAST_REQUIRE_DATA("us-3d-resect/Case3-MRI-beforeUS.tag");
    const fs::path dir = test::scratchDir("landmarks-tag");
    const fs::path tag = test::dataDir() / "us-3d-resect/Case3-MRI-beforeUS.tag";
    const auto r = test::runPhasecast("landmarks " + quoted(tag.string()) + " --export-tag " + quoted((dir / "out.tag").string()));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    std::smatch fre;
    ASSERT_TRUE(std::regex_search(r.output, fre, std::regex("fitted 15 pairs \\(rigid\\): FRE ([0-9.]+) mm"))) << r.output;
    // Expert landmarks of one brain before resection: a rigid motion aligns them to a few mm
    // (brain shift and placement); with the ultrasound's x and y not flipped it would be tens.
    EXPECT_LT(std::stod(fre[1]), 5.0);
    const auto again = test::runPhasecast("landmarks " + quoted((dir / "out.tag").string()));
    ASSERT_EQ(again.exitCode, 0) << again.output;
    EXPECT_NE(again.output.find("FRE " + std::string(fre[1]) + " mm"), std::string::npos) << again.output;
    // Bad input: exit 3, the file and the line named.
    std::ofstream(dir / "bad.tag") << "MNI Tag Point File\nVolumes = 2;\nPoints =\n 1 2 3 4 5\n;\n";
    const auto bad = test::runPhasecast("landmarks " + quoted((dir / "bad.tag").string()));
    EXPECT_EQ(bad.exitCode, 3) << bad.output;
    EXPECT_NE(bad.output.find("bad.tag"), std::string::npos) << bad.output;
    EXPECT_NE(bad.output.find("line 4"), std::string::npos) << bad.output;
}
