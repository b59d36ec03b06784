// What phasecast reads, and how much (issue 10): detached data outside its header's folder, a
// FIFO, a device or a folder where a file is expected; a scene over the renderer's limits and
// sources over the host memory budget, refused from the scene file and the headers before any
// voxel is read (bounded by time and peak memory); the oversized phantom refused at once; a
// JSON number out of range and an input behind a closed folder named with their reason; a
// texture larger than the GPU takes refused with exit 4.
#include "ChildProcess.h"

#include "support/TestData.h"

#include <gtest/gtest.h>

#include <fstream>

#include <sys/stat.h>

using namespace phasecast;
using namespace std::chrono_literals;
using test::ChildProcess;
using test::ChildResult;

namespace fs = std::filesystem;

namespace {

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

void writeAll(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

ChildResult run(const std::string& arguments, std::chrono::seconds deadline = 60s, const std::string& prefix = "") {
    // One log per process: ctest runs the tests as separate processes, several at once.
    const fs::path log = fs::temp_directory_path() / "phasecast-tests" / ("input-bounds-" + std::to_string(::getpid()) + ".log");
    return ChildProcess(prefix + quoted(PHASECAST_BINARY) + " " + arguments, log.string()).wait(deadline);
}

// An 8^3 uint8 MetaImage header whose data is `dataFile` as written in ElementDataFile.
void writeMhd(const fs::path& header, const std::string& dataFile, int size = 8, const char* type = "MET_UCHAR") {
    writeAll(header, "ObjectType = Image\nNDims = 3\nDimSize = " + std::to_string(size) + " " + std::to_string(size) + " " +
                         std::to_string(size) + "\nElementType = " + type + "\nElementDataFile = " + dataFile + "\n");
}

std::string volumeScene(const std::vector<std::string>& sources) {
    std::string modalities;
    for (const std::string& s : sources)
        modalities += std::string(modalities.empty() ? "" : ",") + R"({"kind": "volume", "source": ")" + s + R"("})";
    return R"({"format": "phasecast-scene", "version": 1, "modalities": [)" + modalities + "]}";
}

class InputBounds : public ::testing::Test {
protected:
    void SetUp() override { dir = test::scratchDir(::testing::UnitTest::GetInstance()->current_test_info()->name()); }
    fs::path dir;
};

TEST_F(InputBounds, DetachedDataOutsideTheHeaderFolderIsRefused) {
    fs::create_directories(dir / "study" / "raw");
    writeAll(dir / "outside.raw", std::string(512, '\x07'));
    writeAll(dir / "study" / "raw" / "inside.raw", std::string(512, '\x07'));
    fs::create_symlink(dir / "outside.raw", dir / "study" / "link.raw");
    writeMhd(dir / "study" / "inside.mhd", "raw/inside.raw");
    writeMhd(dir / "study" / "up.mhd", "../outside.raw");
    writeMhd(dir / "study" / "absolute.mhd", (dir / "outside.raw").string());
    writeMhd(dir / "study" / "link.mhd", "link.raw");
    writeAll(dir / "study" / "up.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 8 8 8\nencoding: raw\ndata file: ../outside.raw\n\n");

    const ChildResult inside = run("info " + quoted(dir / "study" / "inside.mhd"));
    EXPECT_EQ(inside.exitCode, 0) << "a data file below the header's folder is fine: " << inside.output;
    for (const auto& [header, field] : std::vector<std::pair<std::string, std::string>>{
             {"up.mhd", "ElementDataFile"}, {"absolute.mhd", "ElementDataFile"}, {"link.mhd", "ElementDataFile"}, {"up.nhdr", "data file"}}) {
        SCOPED_TRACE(header);
        const ChildResult r = run("info " + quoted(dir / "study" / header));
        EXPECT_EQ(r.exitCode, 3) << r.output;
        EXPECT_NE(r.output.find(header + ": " + field + ":"), std::string::npos) << "names the file and the field: " << r.output;
        EXPECT_NE(r.output.find("outside the header's folder"), std::string::npos) << r.output;
    }
}

TEST_F(InputBounds, FifoDeviceOrFolderWhereAFileIsExpectedIsRefusedAtOnce) {
    ASSERT_EQ(::mkfifo((dir / "data.raw").c_str(), 0644), 0);
    ASSERT_EQ(::mkfifo((dir / "cine.nii.gz").c_str(), 0644), 0);
    writeAll(dir / "fifo.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 8 8 8\nencoding: raw\ndata file: data.raw\n\n");
    fs::create_directory(dir / "folder.nii");
    struct Case {
        std::string arguments, reason;
    };
    for (const Case& c : std::vector<Case>{{"info " + quoted(dir / "fifo.nhdr"), "data file: 'data.raw': is a FIFO"},
                                           {"info " + quoted(dir / "cine.nii.gz"), "is a FIFO"},
                                           {"render " + quoted(dir / "folder.nii") + " --out " + quoted(dir / "out"), "is a folder"},
                                           {"info /dev/zero", "is a device"}}) {
        SCOPED_TRACE(c.arguments);
        const ChildResult r = run(c.arguments, 20s);
        ASSERT_TRUE(r.finished) << "a FIFO must never be opened: it waits for a writer forever";
        EXPECT_EQ(r.exitCode, 3) << r.output;
        EXPECT_NE(r.output.find(c.reason), std::string::npos) << r.output;
        EXPECT_EQ(r.output.find("does not exist"), std::string::npos) << r.output;
    }
}

TEST_F(InputBounds, SceneOverItsLimitsIsRefusedBeforeAnySourceIsRead) {
    // Forty 3D volumes whose data are FIFOs: reading any would block, so a prompt refusal shows
    // that none was read.
    std::vector<std::string> sources;
    for (int i = 0; i < 40; ++i) {
        const std::string name = "us" + std::to_string(i);
        ASSERT_EQ(::mkfifo((dir / (name + ".raw")).c_str(), 0644), 0);
        writeMhd(dir / (name + ".mhd"), name + ".raw", 96);
        sources.push_back(name + ".mhd");
    }
    writeAll(dir / "forty.json", volumeScene(sources));
    const ChildResult r = run("render " + quoted(dir / "forty.json") + " --out " + quoted(dir / "out"), 20s);
    ASSERT_TRUE(r.finished) << r.output;
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_NE(r.output.find("forty.json: /modalities: at most 4 volume modalities, found 40"), std::string::npos) << r.output;
    EXPECT_LT(r.seconds, 10.0);
    EXPECT_LT(r.maxRssKiB, 200 * 1024) << "nothing was loaded";
}

TEST_F(InputBounds, SourcesOverTheMemoryBudgetAreRefusedFromTheirHeaders) {
    // Three 512^3 float volumes (512 MiB each once decoded), data files FIFOs again.
    std::vector<std::string> sources;
    for (int i = 0; i < 3; ++i) {
        const std::string name = "ct" + std::to_string(i);
        ASSERT_EQ(::mkfifo((dir / (name + ".raw")).c_str(), 0644), 0);
        writeMhd(dir / (name + ".mhd"), name + ".raw", 512, "MET_FLOAT");
        sources.push_back(name + ".mhd");
    }
    writeAll(dir / "three.json", volumeScene(sources));
    const ChildResult r = run("render " + quoted(dir / "three.json") + " --out " + quoted(dir / "out") + " --memory-budget 1024", 20s);
    ASSERT_TRUE(r.finished) << r.output;
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_NE(r.output.find("the sources decode to 1536 MiB, over the host memory budget of 1024 MiB"), std::string::npos)
        << r.output;
    EXPECT_LT(r.seconds, 10.0);
    EXPECT_LT(r.maxRssKiB, 200 * 1024);
    // Within the budget the same scene gets as far as the first data file: the budget, not
    // anything else, refused it above.
    const ChildResult within = run("render " + quoted(dir / "three.json") + " --out " + quoted(dir / "out") + " --memory-budget 2048", 20s);
    ASSERT_TRUE(within.finished) << within.output;
    EXPECT_EQ(within.exitCode, 3) << within.output;
    EXPECT_NE(within.output.find("is a FIFO"), std::string::npos) << within.output;
}

TEST_F(InputBounds, OversizedPhantomIsRefusedAtOnceWithTheSizeItNeeds) {
    const ChildResult r = run("phantom --size 512 --phases 256 --out " + quoted(dir / "big"), 20s);
    ASSERT_TRUE(r.finished);
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find("65536 MiB"), std::string::npos) << "512^3 x 256 x 2 bytes: " << r.output;
    EXPECT_LT(r.seconds, 5.0);
    EXPECT_LT(r.maxRssKiB, 200 * 1024) << "nothing was allocated";
    EXPECT_FALSE(fs::exists(dir / "big"));
}

TEST_F(InputBounds, NumberOutOfRangeNamesItsJsonPointer) {
    writeAll(dir / "v.raw", std::string(512, '\x07'));
    writeMhd(dir / "v.mhd", "v.raw");
    writeAll(dir / "scene.json", R"({"format": "phasecast-scene", "version": 1, "modalities": [
        {"kind": "volume", "source": "v.mhd"},
        {"kind": "volume", "source": "v.mhd", "registration": {"matrix": [[1, 0, 0, 0], [0, 1, 0, 1e999], [0, 0, 1, 0], [0, 0, 0, 1]]}}]})");
    const ChildResult r = run("render " + quoted(dir / "scene.json") + " --out " + quoted(dir / "out"));
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_NE(r.output.find("scene.json: /modalities/1/registration/matrix/1/3: number overflow parsing '1e999'"), std::string::npos)
        << r.output;
}

TEST_F(InputBounds, AnInputBehindAClosedFolderSaysPermissionDenied) {
    fs::permissions(dir, fs::perms::all & ~(fs::perms::group_write | fs::perms::others_write));
    fs::create_directory(dir / "closed");
    writeAll(dir / "closed" / "v.raw", std::string(512, '\x07'));
    writeMhd(dir / "closed" / "v.mhd", "v.raw");
    fs::permissions(dir / "closed", fs::perms::owner_all);
    // Root reads anything: drop to nobody.
    const std::string prefix = ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : "";
    const ChildResult r = run("info " + quoted(dir / "closed" / "v.mhd"), 20s, prefix);
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_NE(r.output.find("Permission denied"), std::string::npos) << r.output;
}

TEST_F(InputBounds, ATextureThatDoesNotFitGivesExit4WithTheSizes) {
    // 16400 voxels along x: beyond GL_MAX_3D_TEXTURE_SIZE everywhere (llvmpipe 2048, GPUs 16384),
    // though only 64 KiB.
    writeAll(dir / "wide.raw", std::string(16400 * 2 * 2, '\x40'));
    writeAll(dir / "wide.mhd", "ObjectType = Image\nNDims = 3\nDimSize = 16400 2 2\nElementType = MET_UCHAR\nElementDataFile = wide.raw\n");
    const ChildResult r = run("render " + quoted(dir / "wide.mhd") + " --out " + quoted(dir / "out") + " --quiet");
    EXPECT_EQ(r.exitCode, 4) << r.output;
    EXPECT_NE(r.output.find("16400 x 2 x 2 voxels"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("GL_MAX_3D_TEXTURE_SIZE"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out" / "phase_000.png")) << "never a black picture";
}

}  // namespace
