// phasecast batch end to end on real ACDC data (small pictures, few phases: llvmpipe is slow):
// two runs of one cohort give byte-identical PNGs, with jitter on; a cohort with one broken
// file fails that item with its reason and exit 3 while the others complete; done.json's
// SHA-256 agree with sha256sum; and render --phases ed,es picks Info.cfg's frames.
#include "BatchSupport.h"

#include "support/RunCommand.h"

#include "io/AcdcInfo.h"
#include "io/video/PngWriter.h"
#include "io/video/VideoReader.h"

#include <gtest/gtest.h>

using namespace phasecast;
using test::quoted;
namespace fs = std::filesystem;

namespace {
fs::path writeCohort(const fs::path& dir, const std::vector<fs::path>& inputs, const std::string& defaults) {
    nlohmann::json items = nlohmann::json::array();
    for (const auto& in : inputs) items.push_back({{"input", in.string()}});
    const fs::path file = dir / "cohort.json";
    std::ofstream(file) << nlohmann::json{{"defaults", nlohmann::json::parse(defaults)}, {"items", items}}.dump(2);
    return file;
}

bool anyNonBlack(const fusion::RgbaImage& image) {
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (image.at(x, y)[0] + image.at(x, y)[1] + image.at(x, y)[2] > 30) return true;
    return false;
}
}  // namespace

TEST(BatchCommand, TwoRunsGiveByteIdenticalPictures) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc");
    const auto patients = test::acdcPatients(2);
    ASSERT_EQ(patients.size(), 2u);
    const fs::path dir = test::scratchDir("batch-determinism");
    const fs::path cohort = writeCohort(dir, patients, R"({"size": "48x40", "phases": "0,5", "jitter": true})");
    const auto a = test::runPhasecast("batch " + quoted(cohort.string()) + " --out " + quoted((dir / "a").string()) + " --jobs 1");
    ASSERT_EQ(a.exitCode, 0) << a.output;
    const auto b = test::runPhasecast("batch " + quoted(cohort.string()) + " --out " + quoted((dir / "b").string()) + " --jobs 2 --quiet");
    ASSERT_EQ(b.exitCode, 0) << b.output;
    int compared = 0;
    for (const auto& p : patients) {
        const std::string id = p.filename().string().substr(0, p.filename().string().size() - 7);  // less .nii.gz
        for (const char* name : {"phase_000.png", "phase_005.png"}) {
            const fs::path pa = dir / "a" / id / name, pb = dir / "b" / id / name;
            ASSERT_TRUE(fs::exists(pa)) << pa;
            ASSERT_TRUE(fs::exists(pb)) << pb;
            EXPECT_EQ(test::fileBytes(pa), test::fileBytes(pb)) << id << "/" << name << " differs between two runs";
            const fusion::RgbaImage image = io::readPng(pa);
            EXPECT_EQ(image.width, 48);
            EXPECT_EQ(image.height, 40);
            EXPECT_TRUE(anyNonBlack(image)) << pa << " is black: nothing was rendered";
            ++compared;
        }
        // The two phases are different pictures (the heart moved), not one picture twice.
        EXPECT_NE(test::fileBytes(dir / "a" / id / "phase_000.png"), test::fileBytes(dir / "a" / id / "phase_005.png"));
        // done.json's hashes are those of the files.
        const auto done = test::readJson(dir / "a" / id / "done.json");
        ASSERT_EQ(done["outputs"].size(), 2u);
        for (const auto& out : done["outputs"]) {
            const fs::path f = dir / "a" / id / out["path"].get<std::string>();
            EXPECT_EQ(out["sha256"].get<std::string>(), test::sha256sum(f)) << f;
            EXPECT_EQ(out["size"].get<std::uintmax_t>(), fs::file_size(f));
        }
        EXPECT_FALSE(done["gl"]["renderer"].get<std::string>().empty());
        EXPECT_EQ(done["settings"]["jitter"], true);
    }
    EXPECT_EQ(compared, 4);
}

TEST(BatchCommand, BrokenFileFailsItsItemOnly) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc");
    const auto patients = test::acdcPatients(2);
    const fs::path dir = test::scratchDir("batch-broken");
    const fs::path broken = dir / "broken_4d.nii.gz";
    std::ofstream(broken) << "this is not a NIfTI file at all, nor gzip";
    const fs::path cohort = writeCohort(dir, {patients[0], broken, patients[1]}, R"({"size": "32x32", "phases": "ed,es"})");
    const fs::path out = dir / "out";
    const auto r = test::runPhasecast("batch " + quoted(cohort.string()) + " --out " + quoted(out.string()));
    EXPECT_EQ(r.exitCode, 3) << r.output;  // the failure class of the one failed item: bad input
    EXPECT_NE(r.output.find("broken_4d"), std::string::npos) << r.output;

    const auto summary = test::readJson(out / "summary.json");
    EXPECT_EQ(summary["totals"]["done"], 2);
    EXPECT_EQ(summary["totals"]["failed"], 1);
    ASSERT_EQ(summary["items"].size(), 3u);
    const auto& failed = summary["items"][1];
    EXPECT_EQ(failed["id"], "broken_4d");
    EXPECT_EQ(failed["status"], "failed");
    EXPECT_EQ(failed["class"], "input");
    EXPECT_EQ(failed["exit_code"], 3);
    EXPECT_NE(failed["reason"].get<std::string>().find(broken.string()), std::string::npos) << failed.dump();
    EXPECT_FALSE(fs::exists(out / "broken_4d")) << "a failed item has no output folder";
    for (std::size_t k : {0u, 2u}) {
        const auto& item = summary["items"][k];
        EXPECT_EQ(item["status"], "done") << item.dump();
        const io::AcdcInfo info = io::readAcdcInfo(patients[k / 2].parent_path() / "Info.cfg");
        const auto files = test::filesUnder(out / item["id"].get<std::string>());
        char ed[32], es[32];
        std::snprintf(ed, sizeof ed, "phase_%03d.png", info.endDiastole - 1);
        std::snprintf(es, sizeof es, "phase_%03d.png", info.endSystole - 1);
        EXPECT_EQ(files, (std::vector<std::string>{"done.json", ed, es})) << item["id"];
    }
    EXPECT_FALSE(fs::exists(out / ".partial")) << "nothing half-made is left";
}

TEST(BatchCommand, LayoutItemsComposeTheirViewsAndUnknownLayoutsFailWithTheReason) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc");
    const auto patients = test::acdcPatients(1);
    const fs::path dir = test::scratchDir("batch-layout");
    const fs::path cohort = dir / "cohort.json";
    std::ofstream(cohort) << nlohmann::json{{"items", {{{"id", "quad"}, {"input", patients[0].string()}, {"layout", "2x2"}, {"size", "64x64"}, {"phases", "0"}},
                                                        {{"id", "plain"}, {"input", patients[0].string()}, {"size", "16x16"}, {"phases", "0"}}}}}.dump();
    const auto r = test::runPhasecast("batch " + quoted(cohort.string()) + " --out " + quoted((dir / "out").string()));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    const auto summary = test::readJson(dir / "out/summary.json");
    EXPECT_EQ(summary["items"][0]["status"], "done");
    EXPECT_EQ(summary["items"][1]["status"], "done");
    // The 2x2 picture holds four different views (3D, axial, coronal, sagittal), none blank.
    const fusion::RgbaImage quad = io::readPng(dir / "out/quad/phase_000.png");
    std::vector<std::vector<int>> quadrants;
    for (int qy = 0; qy < 2; ++qy)
        for (int qx = 0; qx < 2; ++qx) {
            std::vector<int> v;
            for (int y = qy * 32 + 4; y < qy * 32 + 28; ++y)
                for (int x = qx * 32 + 4; x < qx * 32 + 28; ++x) v.push_back(quad.at(x, y)[0] + quad.at(x, y)[1] + quad.at(x, y)[2]);
            EXPECT_GT(*std::max_element(v.begin(), v.end()), 60) << "quadrant " << qx << "," << qy << " is blank";
            quadrants.push_back(std::move(v));
        }
    for (std::size_t a = 0; a < 4; ++a)
        for (std::size_t b = a + 1; b < 4; ++b) EXPECT_NE(quadrants[a], quadrants[b]) << "quadrants " << a << " and " << b;

    // A layout that does not exist fails its item with the reason (usage class, exit 2).
    std::ofstream(cohort) << nlohmann::json{{"items", {{{"id", "bad"}, {"input", patients[0].string()}, {"layout", "3x3"}}}}}.dump();
    const auto bad = test::runPhasecast("batch " + quoted(cohort.string()) + " --out " + quoted((dir / "bad").string()));
    EXPECT_NE(bad.exitCode, 0) << bad.output;
    EXPECT_NE(bad.output.find("3x3"), std::string::npos) << bad.output;
}

TEST(RenderCommand, PhasesEdEsPickTheInfoCfgFrames) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc");
    for (const auto& nii : test::acdcPatients(3)) {  // three patients: seconds, not tens
        const io::AcdcInfo info = io::readAcdcInfo(nii.parent_path() / "Info.cfg");
        const fs::path out = test::scratchDir("render-ed-es-" + nii.parent_path().filename().string());
        const auto r = test::runPhasecast("render " + quoted(nii.string()) + " --out " + quoted((out / "keys").string()) +
                                          " --size 24x24 --phases ed,es --quiet");
        ASSERT_EQ(r.exitCode, 0) << r.output;
        char ed[32], es[32];
        std::snprintf(ed, sizeof ed, "phase_%03d.png", info.endDiastole - 1);  // Info.cfg counts from 1
        std::snprintf(es, sizeof es, "phase_%03d.png", info.endSystole - 1);
        EXPECT_EQ(test::filesUnder(out / "keys"), (std::vector<std::string>{ed, es})) << nii;
        // The same pictures as naming the frames by number.
        const auto n = test::runPhasecast("render " + quoted(nii.string()) + " --out " + quoted((out / "numbers").string()) +
                                          " --size 24x24 --quiet --phases " + std::to_string(info.endDiastole - 1) + "," +
                                          std::to_string(info.endSystole - 1));
        ASSERT_EQ(n.exitCode, 0) << n.output;
        EXPECT_EQ(test::fileBytes(out / "keys" / es), test::fileBytes(out / "numbers" / es));
    }
}

TEST(BatchCommand, MovieItemsAreWrittenAndRecorded) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc");
    const auto patients = test::acdcPatients(1);
    const fs::path dir = test::scratchDir("batch-movie");
    const fs::path cohort = dir / "cohort.json";
    std::ofstream(cohort) << nlohmann::json{{"defaults", {{"size", "32x24"}, {"movie", {{"cycles", 1}, {"fps", 5}, {"format", "avi"}}}}},
                                            {"items", {{{"id", "beat"}, {"input", patients[0].string()}, {"phases", "es"}}}}}.dump();
    const auto r = test::runPhasecast("batch " + quoted(cohort.string()) + " --out " + quoted((dir / "out").string()) + " --quiet");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const io::AcdcInfo info = io::readAcdcInfo(patients[0].parent_path() / "Info.cfg");
    char es[32];
    std::snprintf(es, sizeof es, "phase_%03d.png", info.endSystole - 1);
    const auto files = test::filesUnder(dir / "out/beat");
    ASSERT_EQ(files, (std::vector<std::string>{"done.json", "movie.avi", es}));
    // One cycle at 5 fps and the scene's 60 bpm: 5 frames of the item's size.
    const fusion::VolumeSequence movie = io::readVideo(dir / "out/beat/movie.avi");
    EXPECT_EQ(movie.frameCount(), 5u);
    EXPECT_EQ(movie.geometry.dims.x, 32);
    EXPECT_EQ(movie.geometry.dims.y, 24);
    const auto done = test::readJson(dir / "out/beat/done.json");
    ASSERT_EQ(done["outputs"].size(), 2u);
    EXPECT_EQ(done["outputs"][0]["path"], "movie.avi");
    EXPECT_EQ(done["outputs"][0]["sha256"].get<std::string>(), test::sha256sum(dir / "out/beat/movie.avi"));
    EXPECT_EQ(done["settings"]["movie"]["fps"], 5.0);
}
