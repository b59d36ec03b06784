// Broken DICOM, video and picture-folder inputs: each must be an InputError naming the file and
// the field, never a crash, a hang or a giant allocation.
#include "DicomFixtures.h"
#include "support/TestData.h"

#include "io/dicom/DicomReader.h"
#include "io/video/ImageFolderReader.h"
#include "io/InputError.h"
#include "io/video/VideoReader.h"
#include "io/VolumeReader.h"

#include <gdcmReader.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <random>

using namespace phasecast;
using namespace phasecast::io;

namespace {
test::MrSlice validSlice() {
    test::MrSlice s;
    s.columns = 64;
    s.rows = 64;
    s.pixels.assign(64 * 64, 7);
    return s;
}

void writeRandomBytes(const std::filesystem::path& file, std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::ofstream out(file, std::ios::binary);
    for (std::size_t i = 0; i < n; ++i) out.put(char(rng() & 0xff));
}

template <typename F>
InputError expectInputError(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "expected InputError, got " << e.what();
        return InputError("", "", "");
    }
    ADD_FAILURE() << "expected InputError, nothing was thrown";
    return InputError("", "", "");
}
}  // namespace

TEST(DicomBadInput, MissingPixelDataNamesTheTag) {
    const auto dir = test::scratchDir("dicom-bad-nopixels");
    test::MrSlice s = validSlice();
    s.withPixelData = false;
    test::writeMrSlice(s, dir / "nopixels.dcm");
    const InputError e = expectInputError([&] { readVolumeSequence(dir / "nopixels.dcm"); });
    EXPECT_EQ(e.field(), "(7FE0,0010) Pixel Data");
    EXPECT_EQ(e.file(), dir / "nopixels.dcm");
}

TEST(DicomBadInput, TruncatedFileNamesThePixelData) {
    const auto dir = test::scratchDir("dicom-bad-truncated");
    test::writeMrSlice(validSlice(), dir / "full.dcm");
    const auto size = std::filesystem::file_size(dir / "full.dcm");
    std::filesystem::copy_file(dir / "full.dcm", dir / "cut.dcm");
    std::filesystem::resize_file(dir / "cut.dcm", size - 64 * 64);  // half the pixels gone
    const InputError e = expectInputError([&] { readDicomFile(dir / "cut.dcm"); });
    EXPECT_EQ(e.field(), "(7FE0,0010) Pixel Data") << e.what();
    // Cut inside the header: still an InputError.
    std::filesystem::resize_file(dir / "cut.dcm", 200);
    expectInputError([&] { readDicomFile(dir / "cut.dcm"); });
}

TEST(DicomBadInput, NotDicomAtAll) {
    const auto dir = test::scratchDir("dicom-bad-random");
    writeRandomBytes(dir / "noise.dcm", 5000, 1);
    expectInputError([&] { readVolumeSequence(dir / "noise.dcm"); });
}

TEST(DicomBadInput, HugeDimensionsAreRefusedBeforeAllocating) {
    const auto dir = test::scratchDir("dicom-bad-huge");
    test::MrSlice s = validSlice();
    test::writeMrSlice(s, dir / "huge.dcm");
    // Rewrite the same file claiming 65535 x 65535 pixels in 60000 frames.
    gdcm::Reader r;
    r.SetFileName((dir / "huge.dcm").string().c_str());
    ASSERT_TRUE(r.Read());
    gdcm::DataSet& ds = r.GetFile().GetDataSet();
    ds.Replace(gdcm::Attribute<0x0028, 0x0010>{65535}.GetAsDataElement());
    ds.Replace(gdcm::Attribute<0x0028, 0x0011>{65535}.GetAsDataElement());
    ds.Replace(gdcm::Attribute<0x0028, 0x0008>{60000}.GetAsDataElement());
    gdcm::Writer w;
    w.SetFile(r.GetFile());
    w.SetFileName((dir / "huge2.dcm").string().c_str());
    ASSERT_TRUE(w.Write());
    const InputError e = expectInputError([&] { readDicomFile(dir / "huge2.dcm"); });
    EXPECT_FALSE(e.field().empty()) << e.what();
}

TEST(VideoBadInput, RandomBytesAvi) {
    const auto dir = test::scratchDir("video-bad-random");
    writeRandomBytes(dir / "noise.avi", 20000, 2);
    const InputError e = expectInputError([&] { readVolumeSequence(dir / "noise.avi"); });
    EXPECT_EQ(e.file(), dir / "noise.avi");
}

TEST(ImageFolderBadInput, EmptyFolderAndMixedSizes) {
    const auto empty = test::scratchDir("folder-bad-empty");
    expectInputError([&] { readImageFolder(empty); });
    expectInputError([&] { readVolumeSequence(empty); });  // neither DICOM nor pictures

    const auto mixed = test::scratchDir("folder-bad-mixed");
    cv::imwrite((mixed / "f1.png").string(), cv::Mat(20, 30, CV_8UC1, cv::Scalar(10)));
    cv::imwrite((mixed / "f2.png").string(), cv::Mat(21, 30, CV_8UC1, cv::Scalar(10)));
    const InputError e = expectInputError([&] { readImageFolder(mixed); });
    EXPECT_EQ(e.file(), mixed / "f2.png");
    EXPECT_EQ(e.field(), "size");

    const auto broken = test::scratchDir("folder-bad-broken");
    cv::imwrite((broken / "f1.png").string(), cv::Mat(20, 30, CV_8UC1, cv::Scalar(10)));
    writeRandomBytes(broken / "f2.png", 300, 3);
    EXPECT_EQ(expectInputError([&] { readImageFolder(broken); }).file(), broken / "f2.png");
}

TEST(DicomBadInput, AnUnknownValueRepresentationIsRefusedBeforeGdcm) {
    // Found by fuzz_DicomDir (issue 24): GDCM reads an element of an unknown VR ("CR") with a
    // 4-byte length where the walk before it read 2, and then allocated 1.2 GB for a 352-byte
    // file. The walk now refuses any VR that PS3.5 does not define, naming the element.
    const auto dir = test::scratchDir("dicom-bad-vr");
    test::writeMrSlice(validSlice(), dir / "good.dcm");
    std::ifstream in(dir / "good.dcm", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    const std::string modality("\x08\x00\x60\x00" "CS", 6);  // (0008,0060) Modality, explicit VR
    const std::size_t at = bytes.find(modality);
    ASSERT_NE(at, std::string::npos);
    bytes[at + 5] = 'R';
    std::ofstream(dir / "cr.dcm", std::ios::binary) << bytes;
    const InputError e = expectInputError([&] { readVolumeSequence(dir / "cr.dcm"); });
    EXPECT_EQ(e.field().rfind("(0008,0060)", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown value representation 'CR'"), std::string::npos) << e.what();
}
