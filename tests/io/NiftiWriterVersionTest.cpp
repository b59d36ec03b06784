// The NIfTI writer's two versions: NIfTI-2 (540-byte header, "n+2" magic, int64 dims) as asked
// for, or by itself where a dimension is beyond NIfTI-1's int16 dim[] (32767); a 4D sequence keeps
// its frame time (pixdim[4] in seconds, xyzt_units mm and s, read back as frameTimeMs by either
// version, .nii and .nii.gz; no frame time: no time unit, none read back) and rescale; a
// left-handed grid's qform (qfac -1) places it alone in either version; an explicit NIfTI-1 of a
// grid too long for it is refused with nothing left behind. Read back through our reader and checked in the header's
// bytes, laid out as nifti2.h says (the grid itself through every orientation is in
// GeometryRoundTripTest; nibabel's reading in tests/crosscheck/nibabel_crosscheck.py).
#include "TestImages.h"

#include "io/nifti/NiftiHeaderCheck.h"
#include "io/nifti/NiftiWriter.h"
#include "io/output/OutputError.h"
#include "io/VolumeReader.h"
#include "support/TestData.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>

using namespace phasecast;
using namespace phasecast::test;

namespace {

// The first 540 bytes of the (decompressed) file.
std::string headerBytes(const std::filesystem::path& file) {
    gzFile gz = gzopen(file.string().c_str(), "rb");
    EXPECT_NE(gz, nullptr);
    std::string h(540, '\0');
    const int n = gz ? gzread(gz, h.data(), 540) : 0;
    if (gz) gzclose(gz);
    h.resize(std::size_t(std::max(n, 0)));
    return h;
}

template <typename T> T at(const std::string& h, std::size_t offset) {
    T v{};
    std::memcpy(&v, h.data() + offset, sizeof v);
    return v;
}

const int16_t* samples(const fusion::VolumeSequence& s, std::size_t frame) {
    return reinterpret_cast<const int16_t*>(s.frames[frame]->data());
}

}  // namespace

TEST(NiftiWriterVersion, Nifti2KeepsGridFramesTimingAndRescale) {
    const auto dir = scratchDir("nifti2-writer");
    // Oblique and left-handed (the k axis reflected): qfac -1 in the qform.
    dmat3 leftHanded = rotation(0.3, -0.2, 0.5);
    leftHanded[2] = -leftHanded[2];
    fusion::VolumeSequence grid = markedGrid({5, 4, 3}, {0.7, 1.3, 2.5}, {-12.5, 30.25, 7.0}, leftHanded, 3);
    grid.frameTimeMs = 40.0;
    grid.rescaleSlope = 0.5;
    grid.rescaleIntercept = -3.0;
    io::writeNifti(grid, dir / "one.nii", {}, io::Overwrite::Yes, io::NiftiVersion::Nifti1);
    const fusion::VolumeSequence one = io::readVolumeSequence(dir / "one.nii");
    for (const char* name : {"four.nii", "four.nii.gz"}) {
        SCOPED_TRACE(name);
        const auto file = dir / name;
        io::writeNifti(grid, file, {}, io::Overwrite::Yes, io::NiftiVersion::Nifti2);

        const std::string h = headerBytes(file);
        ASSERT_EQ(h.size(), 540u);
        EXPECT_EQ(at<std::int32_t>(h, 0), 540);                         // sizeof_hdr
        EXPECT_EQ(std::memcmp(h.data() + 4, "n+2\0\r\n\032\n", 8), 0);  // magic
        EXPECT_EQ(at<std::int16_t>(h, 12), 4);                          // datatype int16
        EXPECT_EQ(at<std::int64_t>(h, 16), 4);                          // dim[0]
        EXPECT_EQ(at<std::int64_t>(h, 16 + 8 * 4), 3);                  // dim[4]: frames
        EXPECT_EQ(at<double>(h, 104), -1.0);                            // pixdim[0]: qfac
        EXPECT_NEAR(at<double>(h, 104 + 8 * 4), 0.040, 1e-12);          // pixdim[4]: seconds
        EXPECT_EQ(at<std::int32_t>(h, 500), 2 | 8);                     // xyzt_units: mm, s
        EXPECT_EQ(at<std::int64_t>(h, 168), 544);                       // vox_offset
        // srow_x[3], srow_y[3]: the LPS origin in RAS.
        EXPECT_NEAR(at<double>(h, 400 + 24), 12.5, 1e-12);
        EXPECT_NEAR(at<double>(h, 432 + 24), -30.25, 1e-12);

        const io::NiftiHeaderSummary summary = io::checkNiftiHeader(file);
        EXPECT_EQ(summary.version, 2);
        EXPECT_EQ(summary.sformCode, 2);
        EXPECT_EQ(summary.qformCode, 1);

        const fusion::VolumeSequence back = io::readVolumeSequence(file);
        EXPECT_EQ(back.readReport.path.rfind("NIfTI-2", 0), 0u) << back.readReport.path;
        ASSERT_EQ(back.frameCount(), 3u);
        EXPECT_EQ(back.geometry.dims, grid.geometry.dims);
        EXPECT_NEAR(back.rescaleSlope, 0.5, 1e-12);
        EXPECT_NEAR(back.rescaleIntercept, -3.0, 1e-12);
        // Timing read back, as the NIfTI-1 file of the same sequence reads back (to float32's
        // precision there).
        EXPECT_NEAR(back.frameTimeMs, 40.0, 1e-9);
        EXPECT_NEAR(one.frameTimeMs, 40.0, 1e-5);
        EXPECT_EQ(back.phaseSource, fusion::PhaseSource::FileTiming);
        EXPECT_EQ(one.phaseSource, fusion::PhaseSource::FileTiming);
        EXPECT_EQ(back.framePhases, one.framePhases);
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(back.geometry.origin[c], grid.geometry.origin[c], 1e-4);
            EXPECT_NEAR(back.geometry.spacing[c], grid.geometry.spacing[c], 1e-4);
            for (int r = 0; r < 3; ++r) EXPECT_NEAR(back.geometry.direction[c][r], grid.geometry.direction[c][r], 1e-5);
        }
        EXPECT_LT(glm::determinant(back.geometry.direction), 0.0);
        const std::size_t voxels = grid.geometry.voxelCount();
        for (std::size_t f = 0; f < 3; ++f)
            EXPECT_EQ(std::memcmp(samples(back, f), samples(grid, f), voxels * sizeof(int16_t)), 0) << "frame " << f;
    }
}

TEST(NiftiWriterVersion, QformAloneGivesTheSameGrid) {
    // The reader takes the sform; a reader that takes the qform (sform_code 0) must land the same
    // voxel at the same place: the header with its sform code cleared (int32 at 348 in NIfTI-2,
    // int16 at 254 in NIfTI-1), read again. Left-handed grids too: qfac -1 in both versions.
    const auto dir = scratchDir("nifti-qform");
    dmat3 leftHanded = rotation(-0.4, 0.1, 1.2);
    leftHanded[2] = -leftHanded[2];
    for (const io::NiftiVersion version : {io::NiftiVersion::Nifti1, io::NiftiVersion::Nifti2})
    for (const dmat3& direction : {rotation(-0.4, 0.1, 1.2), leftHanded}) {
        const bool two = version == io::NiftiVersion::Nifti2;
        SCOPED_TRACE(two ? "NIfTI-2" : "NIfTI-1");
        const fusion::VolumeSequence grid = markedGrid({4, 3, 5}, {1.5, 0.5, 2.0}, {3.0, -7.0, 11.0}, direction);
        io::writeNifti(grid, dir / "q.nii", {}, io::Overwrite::Yes, version);
        std::string bytes = readBytes(dir / "q.nii");
        const double qfac = two ? at<double>(bytes, 104) : double(at<float>(bytes, 76));
        EXPECT_EQ(qfac, glm::determinant(direction) < 0.0 ? -1.0 : 1.0);
        if (two) std::memset(bytes.data() + 348, 0, 4);
        else std::memset(bytes.data() + 254, 0, 2);
        writeBytes(dir / "qform-only.nii", bytes);
        const fusion::VolumeSequence back = io::readVolumeSequence(dir / "qform-only.nii");
        EXPECT_NE(back.readReport.path.find("qform"), std::string::npos) << back.readReport.path;
        const dvec3 corner = transformPoint(grid.geometry.worldFromIndex(), dvec3(3, 2, 4));
        EXPECT_LT(glm::distance(transformPoint(back.geometry.worldFromIndex(), dvec3(3, 2, 4)), corner), 1e-4);
        EXPECT_LT(glm::distance(back.geometry.origin, grid.geometry.origin), 1e-4);
    }
}

TEST(NiftiWriterVersion, FrameTimeRoundTripsThroughBothVersions) {
    const auto dir = scratchDir("nifti-frame-time");
    fusion::VolumeSequence timed = markedGrid({3, 4, 2}, {1, 1, 1}, {0, 0, 0}, dmat3(1.0), 4);
    timed.frameTimeMs = 33.3;  // not exact in float32 seconds: NIfTI-1 keeps it to ~1e-6 ms
    fusion::VolumeSequence untimed = timed;
    untimed.frameTimeMs = 0.0;
    for (const io::NiftiVersion version : {io::NiftiVersion::Nifti1, io::NiftiVersion::Nifti2})
        for (const char* name : {"t.nii", "t.nii.gz"}) {
            const bool two = version == io::NiftiVersion::Nifti2;
            SCOPED_TRACE(std::string(two ? "NIfTI-2 " : "NIfTI-1 ") + name);
            const std::string stem = two ? "v2-" : "v1-";
            const auto file = dir / (stem + "timed-" + name);
            io::writeNifti(timed, file, {}, io::Overwrite::Yes, version);
            std::string h = headerBytes(file);
            // xyzt_units (a char at 123 in NIfTI-1, an int32 at 500 in NIfTI-2): NIFTI_UNITS_MM |
            // NIFTI_UNITS_SEC; pixdim[4] (float at 92, double at 136) in seconds.
            EXPECT_EQ(two ? at<std::int32_t>(h, 500) : int(std::uint8_t(h.at(123))), 2 | 8);
            EXPECT_NEAR(two ? at<double>(h, 136) : double(at<float>(h, 92)), 0.0333, 1e-8);
            EXPECT_EQ(io::checkNiftiHeader(file).xyztUnits, 2 | 8);
            fusion::VolumeSequence back = io::readVolumeSequence(file);
            EXPECT_EQ(back.readReport.path.rfind(two ? "NIfTI-2" : "NIfTI-1", 0), 0u) << back.readReport.path;
            EXPECT_NEAR(back.frameTimeMs, 33.3, two ? 1e-9 : 1e-5);
            EXPECT_EQ(back.phaseSource, fusion::PhaseSource::FileTiming);
            ASSERT_EQ(back.framePhases.size(), 4u);
            for (std::size_t k = 0; k < 4; ++k) EXPECT_DOUBLE_EQ(back.framePhases[k], 0.25 * double(k));

            // No frame time: mm alone, the time unit unknown, so none is read back.
            const auto plain = dir / (stem + "untimed-" + name);
            io::writeNifti(untimed, plain, {}, io::Overwrite::Yes, version);
            h = headerBytes(plain);
            EXPECT_EQ(two ? at<std::int32_t>(h, 500) : int(std::uint8_t(h.at(123))), 2);
            back = io::readVolumeSequence(plain);
            EXPECT_EQ(back.frameTimeMs, 0.0);
            EXPECT_EQ(back.phaseSource, fusion::PhaseSource::EvenlySpaced);
        }
}

TEST(NiftiWriterVersion, AutoTakesNifti1UntilADimensionExceedsItsInt16Limit) {
    const auto dir = scratchDir("nifti-auto-version");
    const fusion::VolumeSequence small = markedGrid({5, 4, 3}, {1, 1, 1}, {0, 0, 0}, dmat3(1.0));
    io::writeNifti(small, dir / "small.nii");
    EXPECT_EQ(at<std::int32_t>(headerBytes(dir / "small.nii"), 0), 348);

    // 40000 x 2 x 1: one axis beyond 32767, so NIfTI-2, and read back whole.
    fusion::VolumeSequence wide = markedGrid({40000, 2, 1}, {0.1, 0.2, 1.0}, {5, 6, 7}, dmat3(1.0));
    EXPECT_EQ(io::niftiVersionFor(wide, io::NiftiVersion::Auto), 2);
    EXPECT_EQ(io::niftiVersionFor(small, io::NiftiVersion::Auto), 1);
    EXPECT_EQ(io::niftiVersionFor(small, io::NiftiVersion::Nifti2), 2);
    io::writeNifti(wide, dir / "wide.nii.gz");
    const std::string h = headerBytes(dir / "wide.nii.gz");
    ASSERT_EQ(h.size(), 540u);
    EXPECT_EQ(at<std::int32_t>(h, 0), 540);
    EXPECT_EQ(at<std::int64_t>(h, 16 + 8), 40000);  // dim[1]
    const fusion::VolumeSequence back = io::readVolumeSequence(dir / "wide.nii.gz");
    EXPECT_EQ(back.geometry.dims, ivec3(40000, 2, 1));
    EXPECT_EQ(std::memcmp(samples(back, 0), samples(wide, 0), wide.geometry.voxelCount() * sizeof(int16_t)), 0);
    EXPECT_NEAR(back.geometry.origin.x, 5.0, 1e-4);
    EXPECT_NEAR(back.geometry.spacing.x, 0.1, 1e-6);

    // Asked for NIfTI-1, it is refused before anything is written.
    EXPECT_THROW(io::writeNifti(wide, dir / "refused.nii", {}, io::Overwrite::Yes, io::NiftiVersion::Nifti1), io::OutputError);
    EXPECT_FALSE(std::filesystem::exists(dir / "refused.nii"));
}
