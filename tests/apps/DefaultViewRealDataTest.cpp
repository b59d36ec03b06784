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

#include <algorithm>
#include <cmath>
#include <vector>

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

namespace {
// How much the central half of the ED picture differs from the ES one, in grey levels (mean over
// the channels of |ED - ES|). Measured at 96x96 with the cut at the middle slice: 13.7 (patient006)
// to 33.3 (patient031); without it, along the whole stack, patient006 and patient022 gave 11.2
// and 12.5: their chest wall and liver look alike at ED and ES.
constexpr double MinEdEsDifference = 13.0;

double centralDifference(const fusion::RgbaImage& a, const fusion::RgbaImage& b) {
    double sum = 0.0;
    std::size_t n = 0;
    for (int y = a.height / 4; y < 3 * a.height / 4; ++y)
        for (int x = a.width / 4; x < 3 * a.width / 4; ++x, ++n)
            for (int c = 0; c < 3; ++c) sum += std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c])) / 3.0;
    return sum / double(n);
}
}  // namespace

// The default 3D view of every ACDC patient here (issue 22), the eight of mr-4d-acdc and the
// three of mr-4d-acdc-views whose first slices (chest wall, liver) hid the heart, shows the heart
// beating: seen along the whole stack, ED and ES looked alike (the chest wall in front); cut open
// at the middle slice, the picture is the mid-ventricular short axis, and the cavities' change
// from ED to ES (Info.cfg) shows in the centre of the picture. A picture of each is looked at in
// the report of issue 22 (patient006's cavity is still drawn dark red: its blood is dim against
// the window). 11 renders of two 96x96 pictures: 14 s in release on 2 busy cores, the price of checking
// every patient the data set holds.
TEST(DefaultViewRealData, TheDefault3dViewShowsTheHeartBeatOnEveryAcdcPatient) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient001/patient001_4d.nii.gz");
    std::vector<fs::path> files;
    for (const char* folder : {"mr-4d-acdc", "mr-4d-acdc-views"}) {
        if (!fs::is_directory(test::dataDir() / folder)) continue;
        for (const auto& patient : fs::directory_iterator(test::dataDir() / folder))
            if (patient.is_directory()) files.push_back(patient.path() / (patient.path().filename().string() + "_4d.nii.gz"));
    }
    std::sort(files.begin(), files.end());
    ASSERT_GE(files.size(), 8u);
    const fs::path out = test::scratchDir("default-view-acdc");
    for (const fs::path& file : files) {
        SCOPED_TRACE(file.filename().string());
        const fs::path dir = out / file.parent_path().filename();
        const test::CommandResult r = test::runPhasecast("render " + quoted(file.string()) + " --out " + quoted(dir.string()) +
                                                         " --size 96x96 --phases ed,es --quiet --no-annotations --overwrite");
        ASSERT_EQ(r.exitCode, 0) << r.output;
        std::vector<fs::path> pictures;
        for (const auto& e : fs::directory_iterator(dir)) pictures.push_back(e.path());
        std::sort(pictures.begin(), pictures.end());  // phase_000 (ED, frame 1 in Info.cfg) first
        ASSERT_EQ(pictures.size(), 2u) << "ED and ES";
        EXPECT_GT(centralDifference(io::readPng(pictures[0]), io::readPng(pictures[1])), MinEdEsDifference) << pictures[0];
    }
}
