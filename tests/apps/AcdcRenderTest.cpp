// Real data: every ACDC patient renders all its phases through the command, and the
// end-diastole and end-systole pictures (frames from Info.cfg) differ where the ventricle
// contracts: far more than two neighbouring frames at end-diastole differ, and in the middle
// of the picture, where the heart is, not at its edges.
#include "support/RunCommand.h"
#include "support/TestData.h"

#include "io/AcdcInfo.h"
#include "io/video/PngWriter.h"

#include <cmath>

using namespace phasecast;
using test::quoted;

namespace {

struct Difference {
    double mean = 0;
    dvec2 centroid{0};  // of |a - b|, in [0,1] picture coordinates
};

Difference difference(const fusion::RgbaImage& a, const fusion::RgbaImage& b) {
    Difference d;
    double total = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            double s = 0;
            for (int c = 0; c < 3; ++c) s += std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c]));
            total += s;
            d.centroid += s * dvec2((x + 0.5) / a.width, (y + 0.5) / a.height);
        }
    d.mean = total / (3.0 * a.width * a.height);
    if (total > 0) d.centroid /= total;
    return d;
}

}  // namespace

TEST(AcdcRender, EveryPatientRendersAllPhasesAndContracts) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc");
    int patients = 0;
    for (const auto& entry : std::filesystem::directory_iterator(test::dataDir() / "mr-4d-acdc")) {
        if (!entry.is_directory()) continue;
        const std::string id = entry.path().filename().string();
        const auto nii = entry.path() / (id + "_4d.nii.gz");
        if (!std::filesystem::exists(nii)) continue;
        ++patients;
        const io::AcdcInfo info = io::readAcdcInfo(entry.path() / "Info.cfg");
        const auto out = test::scratchDir("acdc-" + id);
        const auto r = test::runPhasecast("render " + quoted(nii.string()) + " --out " + quoted(out.string()) +
                                          " --size 96x96 --quiet --no-annotations");  // the heart alone: the ED tag would differ too
        ASSERT_EQ(r.exitCode, 0) << id << ": " << r.output;
        int pngs = 0;
        for (const auto& f : std::filesystem::directory_iterator(out)) pngs += f.path().extension() == ".png";
        EXPECT_EQ(pngs, info.frameCount) << id;

        const auto picture = [&](int frame) {
            char name[32];
            std::snprintf(name, sizeof name, "phase_%03d.png", frame);
            return io::readPng(out / name);
        };
        const int ed = info.endDiastole - 1, es = info.endSystole - 1;
        const fusion::RgbaImage edImage = picture(ed), esImage = picture(es);
        const fusion::RgbaImage nextImage = picture((ed + 1) % info.frameCount);
        const Difference contraction = difference(edImage, esImage);
        const Difference neighbour = difference(edImage, nextImage);
        EXPECT_GT(contraction.mean, 0.5) << id << ": ED and ES pictures are nearly the same";
        EXPECT_GT(contraction.mean, 2.0 * neighbour.mean)
            << id << " (ED " << ed << ", ES " << es << "): ED vs ES (" << contraction.mean << ") should differ far more than ED vs ED+1 (" << neighbour.mean << ")";
        EXPECT_GT(contraction.centroid.x, 0.25) << id;
        EXPECT_LT(contraction.centroid.x, 0.75) << id;
        EXPECT_GT(contraction.centroid.y, 0.25) << id;
        EXPECT_LT(contraction.centroid.y, 0.75) << id;
    }
    EXPECT_GE(patients, 1);
}
