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
// Thresholds, measured on the eleven patients (see the test): the blood pool's pixels have every
// channel at BloodLevel or more.
constexpr int BloodLevel = 150;
constexpr double MinBloodAtEd = 0.03;
constexpr double MinEdOverEs = 1.2;

// The pixels of the blood pool as the cardiac-MR preset draws it: bright and nearly white (the
// myocardium is red, the background black).
std::size_t bloodPixels(const fusion::RgbaImage& image) {
    std::size_t n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            if (std::min({p[0], p[1], p[2]}) >= BloodLevel) ++n;
        }
    return n;
}
}  // namespace

// The default 3D view of every ACDC patient here (issue 22), the eight of mr-4d-acdc and the
// three of mr-4d-acdc-views whose first slices (chest wall, liver) hid the heart, shows the
// ventricles' cavities: the bright blood pool covers a good part of the picture at end-diastole
// and shrinks by end-systole (ED and ES from Info.cfg). Seen through the whole stack, the chest
// wall and liver fill the picture alike at ED and ES. 11 renders of two 96x96 pictures: about
// 8 s in release, the price of checking every patient the data set holds.
TEST(DefaultViewRealData, TheDefault3dViewShowsTheCavitiesOnEveryAcdcPatient) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient001/patient001_4d.nii.gz");
    std::vector<fs::path> files;
    for (const char* folder : {"mr-4d-acdc", "mr-4d-acdc-views"})
        for (const auto& patient : fs::directory_iterator(test::dataDir() / folder))
            if (patient.is_directory())
                files.push_back(patient.path() / (patient.path().filename().string() + "_4d.nii.gz"));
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
        std::sort(pictures.begin(), pictures.end());
        ASSERT_EQ(pictures.size(), 2u) << "ED and ES";
        const double total = 96.0 * 96.0;
        const double ed = double(bloodPixels(io::readPng(pictures[0]))) / total, es = double(bloodPixels(io::readPng(pictures[1]))) / total;
        EXPECT_GT(ed, MinBloodAtEd) << "the cavities at end-diastole: " << pictures[0];
        EXPECT_GT(ed, MinEdOverEs * es) << "the cavities shrink by end-systole (ED " << ed << ", ES " << es << "): " << pictures[1];
    }
}
