// Bad input ends with exit code 3 and a message naming the file and what was wrong: a missing
// file, a truncated gzip stream, header dims inconsistent with the data, absurd dims. Never a
// crash or a huge allocation.
#include "support/RunCommand.h"
#include "support/TestData.h"

#include "fusion/Phantom.h"
#include "io/nifti/NiftiWriter.h"

#include <cstring>
#include <fstream>
#include <iterator>

using namespace phasecast;
using test::quoted;

namespace {

std::vector<char> readAll(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}
void writeAll(const std::filesystem::path& p, const std::vector<char>& bytes) {
    std::ofstream(p, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

void expectBadInput(const std::filesystem::path& file, const std::string& mentions) {
    const auto out = test::scratchDir("bad-out");
    const auto r = test::runPhasecast("render " + quoted(file.string()) + " --out " + quoted(out.string()) + " --size 16x16 --quiet");
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_NE(r.output.find(file.filename().string()), std::string::npos) << "message must name the file: " << r.output;
    EXPECT_NE(r.output.find(mentions), std::string::npos) << "message must mention '" << mentions << "': " << r.output;
    const auto info = test::runPhasecast("info " + quoted(file.string()));
    EXPECT_EQ(info.exitCode, 3) << info.output;
}

std::filesystem::path smallPhantom(const std::filesystem::path& dir, const std::string& name) {
    fusion::PhantomOptions o;
    o.size = 16;
    o.phases = 3;
    io::writeNifti(fusion::makeHeartPhantom(o), dir / name);
    return dir / name;
}

}  // namespace

TEST(BadInput, MissingFile) {
    const auto dir = test::scratchDir("bad-missing");
    expectBadInput(dir / "nope.nii.gz", "no such file");
}

TEST(BadInput, TruncatedGzip) {
    const auto dir = test::scratchDir("bad-truncated");
    const auto good = smallPhantom(dir, "good.nii.gz");
    std::vector<char> bytes = readAll(good);
    bytes.resize(bytes.size() / 2);
    writeAll(dir / "cut.nii.gz", bytes);
    expectBadInput(dir / "cut.nii.gz", "cut.nii.gz");
}

TEST(BadInput, CorruptGzipStream) {
    const auto dir = test::scratchDir("bad-corrupt");
    std::vector<char> bytes = readAll(smallPhantom(dir, "good.nii.gz"));
    for (std::size_t i = bytes.size() / 3; i < bytes.size() / 3 + 64; ++i) bytes[i] = char(~bytes[i]);
    writeAll(dir / "corrupt.nii.gz", bytes);
    expectBadInput(dir / "corrupt.nii.gz", "corrupt.nii.gz");
}

TEST(BadInput, HeaderDimsInconsistentWithTheData) {
    const auto dir = test::scratchDir("bad-dims");
    std::vector<char> bytes = readAll(smallPhantom(dir, "good.nii"));
    // dim[1] (offset 42, int16): 16 -> 40 voxels: the data in the file is too short for it.
    const std::int16_t wide = 40;
    std::memcpy(bytes.data() + 42, &wide, 2);
    writeAll(dir / "wide.nii", bytes);
    expectBadInput(dir / "wide.nii", "dim");
}

TEST(BadInput, AbsurdDimsAreRefusedBeforeAllocating) {
    const auto dir = test::scratchDir("bad-absurd");
    std::vector<char> bytes = readAll(smallPhantom(dir, "good.nii"));
    const std::int16_t huge = 32000;
    for (int i = 1; i <= 4; ++i) std::memcpy(bytes.data() + 40 + 2 * i, &huge, 2);  // 32000^4 voxels
    writeAll(dir / "huge.nii", bytes);
    expectBadInput(dir / "huge.nii", "dim");
}

TEST(BadInput, NotANiftiAtAll) {
    const auto dir = test::scratchDir("bad-garbage");
    writeAll(dir / "garbage.nii", std::vector<char>(1000, 'x'));
    expectBadInput(dir / "garbage.nii", "sizeof_hdr");
}

TEST(BadInput, DimsWhoseProductWrapsAroundAreRefused) {
    // 512^4 * 16384^2 = 2^64: a 64-bit voxel count would wrap to zero and pass every size check.
    const auto dir = test::scratchDir("bad-wrap");
    std::vector<char> bytes = readAll(smallPhantom(dir, "good.nii"));
    const std::int16_t dims[8] = {7, 512, 512, 512, 512, 1, 16384, 16384};
    std::memcpy(bytes.data() + 40, dims, sizeof dims);
    writeAll(dir / "wrap.nii", bytes);
    expectBadInput(dir / "wrap.nii", "dim");
}

// A failed render leaves no folder it made (issue 22): the truncated file's render fails after
// DIR was made for its pictures, and DIR is gone again; a folder that was there stays.
TEST(BadInput, AFailedRenderLeavesNoEmptyOutputFolder) {
    const auto dir = test::scratchDir("bad-no-folder");
    std::vector<char> bytes = readAll(smallPhantom(dir, "good.nii.gz"));
    bytes.resize(bytes.size() / 2);
    writeAll(dir / "cut.nii.gz", bytes);
    std::filesystem::remove_all(dir / "new");
    const auto r = test::runPhasecast("render " + quoted((dir / "cut.nii.gz").string()) + " --out " + quoted((dir / "new" / "out").string()) +
                                      " --size 16x16 --quiet");
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "new" / "out")) << "the folder the render made is gone";
    std::filesystem::create_directories(dir / "kept");
    EXPECT_EQ(test::runPhasecast("render " + quoted((dir / "cut.nii.gz").string()) + " --out " + quoted((dir / "kept").string()) +
                                 " --size 16x16 --quiet")
                  .exitCode,
              3);
    EXPECT_TRUE(std::filesystem::is_directory(dir / "kept")) << "a folder that was there stays";
}

// A PLUS sequence whose frame transform has 19 numbers (issue 22): `info` refused it and
// `render` drew the images untracked without a word; both refuse it, naming the field.
TEST(BadInput, APlusTransformOfNineteenNumbersIsRefusedByInfoAndRender) {
    const auto dir = test::scratchDir("bad-plus-transform");
    std::string header = "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nDimSize = 4 4 2\n"
                         "ElementSpacing = 1 1 1\nElementType = MET_UCHAR\nKinds = domain domain list\n";
    for (int f = 0; f < 2; ++f) {
        const std::string frame = "Seq_Frame000" + std::to_string(f) + "_";
        header += frame + "ProbeToTrackerTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1" + (f == 1 ? " 7 8 9" : "") + "\n";
        header += frame + "ProbeToTrackerTransformStatus = OK\n" + frame + "Timestamp = " + std::to_string(f) + "\n" + frame + "ImageStatus = OK\n";
    }
    header += "ElementDataFile = LOCAL\n";
    std::vector<char> bytes(header.begin(), header.end());
    bytes.insert(bytes.end(), 32, char(100));
    writeAll(dir / "nineteen.igs.mha", bytes);
    expectBadInput(dir / "nineteen.igs.mha", "Seq_Frame0001_ProbeToTrackerTransform");
}
