// NIfTI as nibabel and ITK read it: the voxel grid as stored (qfac = -1 is a reflection in the
// direction matrix, never a reversal of the slices), NIfTI-2 with the same rules, .nii.gz files
// of several gzip members, int64 samples converted as MetaImage's are, and data longer than the
// header needs read as teem and pynrrd read NRRD (the needed bytes, then a note) in every format.
#include "TestImages.h"

#include "io/InputError.h"
#include "io/VolumeReader.h"
#include "support/TestData.h"
#include "support/TestNifti.h"

#include <gtest/gtest.h>

#include <cstring>

using namespace phasecast;
using namespace phasecast::test;

namespace {

const dmat3 LeftHanded = dmat3(rotation(0.2, -0.1, 0.4)[0], rotation(0.2, -0.1, 0.4)[1], -rotation(0.2, -0.1, 0.4)[2]);

fusion::VolumeSequence grid(const dmat3& direction, int frames = 1) {
    return markedGrid({5, 4, 3}, {0.7, 1.3, 2.5}, {-12.5, 30.25, 7.0}, direction, frames);
}

// Voxel (i, j, k) of the file must be voxel (i, j, k) of the sequence, at the grid's position.
void expectStoredGrid(const fusion::VolumeSequence& back, const fusion::VolumeSequence& written) {
    EXPECT_EQ(back.geometry.dims, written.geometry.dims);
    ASSERT_EQ(back.frameCount(), written.frameCount());
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(back.geometry.spacing[c], written.geometry.spacing[c], 1e-5);
        EXPECT_NEAR(back.geometry.origin[c], written.geometry.origin[c], 1e-4);
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(back.geometry.direction[c][r], written.geometry.direction[c][r], 1e-5);
    }
    const ivec3 d = written.geometry.dims;
    for (std::size_t f = 0; f < written.frameCount(); ++f)
        for (int k = 0; k < d.z; ++k)
            for (int j = 0; j < d.y; ++j)
                for (int i = 0; i < d.x; ++i) {
                    const std::size_t v = (std::size_t(k) * d.y + j) * d.x + i;
                    ASSERT_EQ(back.value(f, v), written.value(f, v)) << "voxel " << i << " " << j << " " << k << " frame " << f;
                }
}

std::string gzipMembers(const std::string& bytes, int members) {
    std::string out;
    const std::size_t part = bytes.size() / std::size_t(members) + 1;
    for (std::size_t p = 0; p < bytes.size(); p += part) out += deflateBytes(bytes.substr(p, part), true);
    return out;
}

}  // namespace

TEST(NiftiConventions, LeftHandedQformKeepsTheGridAsStored) {
    const auto dir = scratchDir("nifti-left-handed");
    const auto written = grid(LeftHanded);
    writeBytes(dir / "left.nii", niftiBytes(written));
    const auto back = io::readVolumeSequence(dir / "left.nii");
    EXPECT_LT(glm::determinant(back.geometry.direction), 0.0) << "the reflection belongs in the direction matrix";
    expectStoredGrid(back, written);
    EXPECT_EQ(back.readReport.path, "NIfTI-1, qform (qfac -1)");
}

TEST(NiftiConventions, LeftHandedGridAndItsRightHandedTwinPlaceEveryVoxelAlike) {
    const auto dir = scratchDir("nifti-twins");
    const auto right = grid(rotation(0.2, -0.1, 0.4));
    const auto left = reversedSlices(right);
    writeBytes(dir / "right.nii", niftiBytes(right));
    writeBytes(dir / "left.nii", niftiBytes(left));
    const auto r = io::readVolumeSequence(dir / "right.nii"), l = io::readVolumeSequence(dir / "left.nii");
    EXPECT_GT(glm::determinant(r.geometry.direction), 0.0);
    EXPECT_LT(glm::determinant(l.geometry.direction), 0.0);
    for (int marker : {0, 4, 31, 123, 234}) EXPECT_LT(glm::distance(worldOfMarker(r, marker), worldOfMarker(l, marker)), 1e-4);
}

TEST(NiftiConventions, SformAndBigEndianReadTheSame) {
    const auto dir = scratchDir("nifti-sform");
    const auto written = grid(LeftHanded, 2);
    writeBytes(dir / "sform.nii", niftiBytes(written, {.sform = true}));
    writeBytes(dir / "big.nii", niftiBytes(written, {.sform = true, .bigEndian = true}));
    for (const char* name : {"sform.nii", "big.nii"}) {
        SCOPED_TRACE(name);
        const auto back = io::readVolumeSequence(dir / name);
        expectStoredGrid(back, written);
        EXPECT_EQ(back.readReport.path, "NIfTI-1, sform");
    }
}

TEST(NiftiConventions, NiftiTwoWithTheSameGeometryRules) {
    const auto dir = scratchDir("nifti-2");
    const auto written = grid(LeftHanded, 3);
    const std::string bytes = niftiBytes(written, {.version = 2});
    writeBytes(dir / "two.nii", bytes);
    writeBytes(dir / "two.nii.gz", deflateBytes(bytes, true));
    writeBytes(dir / "two-big-sform.nii", niftiBytes(written, {.version = 2, .sform = true, .bigEndian = true}));
    for (const char* name : {"two.nii", "two.nii.gz", "two-big-sform.nii"}) {
        SCOPED_TRACE(name);
        const auto back = io::readVolumeSequence(dir / name);
        expectStoredGrid(back, written);
        EXPECT_EQ(back.readReport.path.substr(0, 7), "NIfTI-2");
    }
    // A NIfTI-2 header cut short is refused, naming the header.
    writeBytes(dir / "cut.nii", bytes.substr(0, 400));
    try {
        io::readVolumeSequence(dir / "cut.nii");
        ADD_FAILURE() << "a cut NIfTI-2 header was accepted";
    } catch (const io::InputError& e) {
        EXPECT_EQ(e.field(), "header");
    }
}

TEST(NiftiConventions, BrokenNiftiTwoHeadersAreRefusedNamingTheField) {
    const auto dir = scratchDir("nifti-2-bad");
    const std::string good = niftiBytes(grid(LeftHanded), {.version = 2});
    const auto refused = [&](const std::string& name, std::string bytes, std::size_t offset, const void* value, std::size_t size,
                             const std::string& field) {
        std::memcpy(bytes.data() + offset, value, size);
        writeBytes(dir / name, bytes);
        try {
            io::readVolumeSequence(dir / name);
            ADD_FAILURE() << name << " was accepted";
        } catch (const io::InputError& e) {
            EXPECT_EQ(e.field(), field) << e.what();
        }
    };
    const std::int64_t smallOffset = 348, hugeDim = 1ll << 40, zero = 0;
    refused("offset.nii", good, 168, &smallOffset, 8, "vox_offset");       // inside the 540-byte header
    refused("dim.nii", good, 16 + 8, &hugeDim, 8, "dim[1]");                 // beyond an int axis
    refused("dim-zero.nii", good, 16 + 16, &zero, 8, "dim[2]");
    refused("eol.nii", good, 8, "\r\n\032\r", 4, "magic");                  // mangled by a text transfer
    const short complex64 = 32;
    refused("type.nii", good, 12, &complex64, 2, "datatype");
}

TEST(NiftiConventions, GzipOfSeveralMembersReadsAsOneStream) {
    const auto dir = scratchDir("nifti-members");
    const auto written = grid(rotation(0.1, 0.2, 0.3), 2);
    const std::string bytes = niftiBytes(written);
    writeBytes(dir / "members.nii.gz", gzipMembers(bytes, 3));
    expectStoredGrid(io::readVolumeSequence(dir / "members.nii.gz"), written);
    // Cut inside the last member: refused, not padded.
    const std::string packed = gzipMembers(bytes, 3);
    writeBytes(dir / "members-cut.nii.gz", packed.substr(0, packed.size() - 30));
    EXPECT_THROW(io::readVolumeSequence(dir / "members-cut.nii.gz"), io::InputError);
}

TEST(NiftiConventions, Int64AndUint64BecomeFloat32AsInMetaImage) {
    const auto dir = scratchDir("nifti-int64");
    const auto written = grid(dmat3(1.0));
    std::string bytes = niftiBytes(written);
    for (const short type : {short(1024), short(1280)}) {
        SCOPED_TRACE(type);
        std::string wide = bytes.substr(0, 352);
        const short bitpix = 64;
        std::memcpy(wide.data() + 70, &type, 2);
        std::memcpy(wide.data() + 72, &bitpix, 2);
        for (std::size_t v = 0; v < written.geometry.voxelCount(); ++v) {
            const std::int64_t value = std::int64_t(written.value(0, v)) + (type == 1024 ? -(1ll << 40) : (1ll << 40));
            wide.append(reinterpret_cast<const char*>(&value), 8);
        }
        writeBytes(dir / "wide.nii", wide);
        const auto back = io::readVolumeSequence(dir / "wide.nii");
        EXPECT_EQ(back.scalarType, fusion::ScalarType::Float32);
        const double offset = type == 1024 ? -double(1ll << 40) : double(1ll << 40);
        EXPECT_DOUBLE_EQ(back.value(0, 0), offset);  // 2^40 is exact in float32
        EXPECT_NEAR(back.value(0, 7), offset + written.value(0, 7), 2e5);  // float32 keeps 24 bits
    }
}

TEST(TrailingData, EveryFormatReadsTheNeededBytesAndNotesTheRest) {
    const auto dir = scratchDir("trailing-data");
    const auto written = grid(rotation(0.1, 0.2, 0.3), 2);
    const std::string nii = niftiBytes(written);
    writeBytes(dir / "extra.nii", nii + "\n");
    writeBytes(dir / "extra.nii.gz", deflateBytes(nii + std::string(100, 'x'), true));
    writeBytes(dir / "extra-members.nii.gz", gzipMembers(nii + std::string(10, 'x'), 2));
    writeTestMetaImage(written, dir / "good.mha");
    writeBytes(dir / "extra.mha", readBytes(dir / "good.mha") + "trailing");
    writeTestNrrd(written, dir / "good.nrrd");
    writeBytes(dir / "extra.nrrd", readBytes(dir / "good.nrrd") + "\n");
    const std::pair<const char*, const char*> cases[] = {{"extra.nii", "1 byte(s)"}, {"extra.nii.gz", "100 byte(s)"},
                                                         {"extra-members.nii.gz", "10 byte(s)"}, {"extra.mha", "8 byte(s)"},
                                                         {"extra.nrrd", "1 byte(s)"}};
    for (const auto& [name, count] : cases) {
        SCOPED_TRACE(name);
        const auto back = io::readVolumeSequence(dir / name);
        expectStoredGrid(back, written);
        ASSERT_EQ(back.readReport.notes.size(), 1u);
        EXPECT_EQ(back.readReport.notes[0].rfind(count, 0), 0u) << back.readReport.notes[0];
    }
    // The files without the extra bytes carry no note.
    EXPECT_TRUE(io::readVolumeSequence(dir / "good.mha").readReport.notes.empty());
    EXPECT_TRUE(io::readVolumeSequence(dir / "good.nrrd").readReport.notes.empty());
}
