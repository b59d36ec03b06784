// The VTK peer renders the benchmark's phantom like phasecast does: VTK's picture is not blank,
// matches phasecast's of the same frame and view within a PSNR floor, and follows the phase
// when the mapper's input is swapped; the peer binary writes the fields the lead compares.
#include "support/GlFixture.h"
#include "support/RunCommand.h"

#include "PeerBenchmark.h"
#include "VtkVolumeView.h"
#include "bench/BenchScenes.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#include <stb/stb_image.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace phasecast::bench {
namespace {

// VTK and phasecast differ where their optical models are not the same: VTK's volume box ends
// at the outer voxel centres (ours half a voxel further), its rays start on the rasterised box
// face, and its transfer-function tables have their own resolution. Measured on llvmpipe at
// 128x128 on the 64^3 phantom: 44.6 dB over the foreground (57 dB over the whole picture);
// 35 dB over the foreground is about 4.5 grey levels RMS where the heart is.
constexpr double MinForegroundPsnr = 35.0;
const ivec2 Size{128, 128};

class VtkPeerTest : public test::GlTest {};

fusion::RgbaImage readPng(const std::filesystem::path& file) {
    int w = 0, h = 0, channels = 0;
    unsigned char* data = stbi_load(file.string().c_str(), &w, &h, &channels, 4);
    fusion::RgbaImage image;
    if (!data) return image;
    image = fusion::RgbaImage(w, h);
    std::copy(data, data + std::size_t(w) * h * 4, image.pixels.begin());
    stbi_image_free(data);
    return image;
}

TEST_F(VtkPeerTest, PicturesMatchPhasecastPhaseByPhase) {
    fusion::Scene scene = phantomMrScene(64, 3);
    const fusion::RgbaImage ours0 = phasecastPicture(scene, 0, Size), ours1 = phasecastPicture(scene, 1, Size);
    VtkVolumeView view(scene, Size, [] { context()->makeCurrent(); });
    view.showFrame(0);
    view.render();
    const fusion::RgbaImage vtk0 = view.read();
    view.showFrame(1);  // as vtk-swapped does
    view.render();
    const fusion::RgbaImage vtk1 = view.read();

    const PictureDifference d0 = comparePictures(vtk0, ours0), d1 = comparePictures(vtk1, ours1);
    std::printf("[ PSNR     ] frame 0: %.1f dB foreground (%.1f %% of pixels), %.1f dB whole\n", d0.foregroundPsnrDb,
                100 * d0.foregroundFraction, d0.psnrDb);
    std::printf("[ PSNR     ] frame 1: %.1f dB foreground, %.1f dB whole\n", d1.foregroundPsnrDb, d1.psnrDb);
    EXPECT_GT(d0.foregroundFraction, 0.02) << "VTK's picture is (nearly) blank";
    EXPECT_GE(d0.foregroundPsnrDb, MinForegroundPsnr);
    EXPECT_GE(d1.foregroundPsnrDb, MinForegroundPsnr);
    // The swap shows the other phase: VTK's frame 1 is closer to our frame 1 than to our frame 0.
    EXPECT_GT(d1.foregroundPsnrDb, comparePictures(vtk1, ours0).foregroundPsnrDb + 3.0);
}

TEST_F(VtkPeerTest, BinaryReportsBothModesAndThePsnr) {
    const auto dir = std::filesystem::temp_directory_path() / "phasecast-vtk-peer-test";
    std::filesystem::create_directories(dir);
    const auto json = dir / "peer.json";
    std::filesystem::remove(json);
    const test::CommandResult r =
        test::runPhasecast("bench --peer vtk --size 96x64 --volume 48 --phases 2 --frames 10 --json " +
                           test::quoted(json.string()) + " --pictures " + test::quoted(dir.string()));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    std::ifstream in(json);
    const nlohmann::json j = nlohmann::json::parse(in);
    for (const char* mode : {"vtk-static", "vtk-swapped"}) {
        ASSERT_TRUE(j["modes"].contains(mode)) << mode;
        EXPECT_GT(j["modes"][mode]["medianWallMs"].get<double>(), 0.0) << mode;
        EXPECT_EQ(j["modes"][mode]["frames"].get<int>(), 10) << mode;
    }
    EXPECT_EQ(j["size"], nlohmann::json::array({96, 64}));
    EXPECT_EQ(j["drawnBy"].get<std::string>().rfind("VTK 9.", 0), 0u) << j["drawnBy"];
    EXPECT_GE(j["pictureAgainstPhasecast"]["foregroundPsnrDb"].get<double>(), MinForegroundPsnr);
    // The PNGs hold the two pictures that were compared.
    const fusion::RgbaImage vtk = readPng(dir / "vtk-frame0.png"), ours = readPng(dir / "phasecast-frame0.png");
    ASSERT_EQ(vtk.width, 96);
    ASSERT_EQ(vtk.height, 64);
    const PictureDifference d = comparePictures(vtk, ours);
    EXPECT_GT(d.foregroundFraction, 0.02);
    EXPECT_NEAR(d.foregroundPsnrDb, j["pictureAgainstPhasecast"]["foregroundPsnrDb"].get<double>(), 0.01);
    // The same options as phasecast-gpu: a bad size is a usage error.
    EXPECT_EQ(test::runPhasecast("bench --size 96 --frames 10").exitCode, 2);
}

}  // namespace
}  // namespace phasecast::bench
