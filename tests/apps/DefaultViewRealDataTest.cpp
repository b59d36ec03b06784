// Real data: `phasecast render` on a 2D image sequence shows its images, not their edge. The
// cardiac cine (one slice over time) and a tracked freehand ultrasound sequence (each frame read
// in its image frame) are seen along their image normal, rows down and columns right, and the
// picture has them across a large part of it (it was a thin red line, and all black).
#include "support/ImageCompare.h"
#include "support/RunCommand.h"
#include "support/TestData.h"

#include "fusion/DefaultScene.h"
#include "io/VolumeReader.h"
#include "io/video/PngWriter.h"

#include <gtest/gtest.h>

using namespace phasecast;
using test::quoted;
namespace fs = std::filesystem;

namespace {

// The bounding box of the pixels that show something, as fractions of the picture's size.
dvec2 shownExtent(const fusion::RgbaImage& image) {
    int x0 = image.width, x1 = -1, y0 = image.height, y1 = -1;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            if (p[0] + p[1] + p[2] <= 3 * 24) continue;
            x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
    if (x1 < 0) return dvec2(0.0);
    return dvec2(double(x1 - x0 + 1) / image.width, double(y1 - y0 + 1) / image.height);
}

void expectSeenFaceOn(const fs::path& file, const std::string& name, double minExtent, double minCovered) {
    const auto seq = std::make_shared<fusion::VolumeSequence>(io::readVolumeSequence(file));
    ASSERT_EQ(seq->geometry.dims.z, 1) << "one image per frame";
    const fusion::Camera camera = fusion::sceneForVolume(seq).camera;
    const fusion::RayBasis b = camera.rayBasis(1.0);
    const dmat3& d = seq->geometry.direction;
    EXPECT_GT(glm::dot(glm::normalize(b.forward), glm::normalize(glm::cross(d[0], d[1]))), 1.0 - 1e-9) << "along the image normal";
    EXPECT_GT(glm::dot(glm::normalize(b.rightStep), d[0]), 1.0 - 1e-9) << "columns right";
    EXPECT_GT(glm::dot(glm::normalize(b.upStep), -d[1]), 1.0 - 1e-9) << "rows down";

    const fs::path out = test::scratchDir("default-view-" + name);
    const test::CommandResult r = test::runPhasecast("render " + quoted(file.string()) + " --out " + quoted(out.string()) +
                                                     " --size 160x160 --phases 0 --quiet --no-annotations");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const fusion::RgbaImage picture = io::readPng(out / "phase_000.png");
    const dvec2 extent = shownExtent(picture);
    EXPECT_GT(extent.x, minExtent) << name;
    EXPECT_GT(extent.y, minExtent) << name << ": an image seen edge-on is a line";
    EXPECT_GT(test::coveredFraction(picture, 3 * 24), minCovered) << name;
}

}  // namespace

TEST(DefaultViewRealData, TheCardiacCineSliceIsSeenFaceOn) {
    PHASECAST_REQUIRE_DATA("mr-2dt-cine/MR-MONO2-8-16x-heart.dcm");
    // 256 x 256 pixels of 1 mm fill 0.58 of the picture's height (the bounding sphere of the
    // 10 mm thick slice fits the view); the chest shows across 0.49 x 0.48 of it, 10 % of its
    // pixels (seen edge-on: 0.56 x 0.04, 1.4 %).
    expectSeenFaceOn(test::dataDir() / "mr-2dt-cine/MR-MONO2-8-16x-heart.dcm", "cine", 0.4, 0.06);
}

TEST(DefaultViewRealData, TheTrackedUltrasoundFramesAreSeenFaceOn) {
    PHASECAST_REQUIRE_DATA("us-tracked-plus/SpinePhantomFreehand.igs.mha");
    // The 820 x 616 frame's echoes fill its upper middle: 0.36 x 0.22 of the picture, 4 % of its
    // pixels (seen edge-on: none).
    expectSeenFaceOn(test::dataDir() / "us-tracked-plus/SpinePhantomFreehand.igs.mha", "spine", 0.15, 0.02);
}
