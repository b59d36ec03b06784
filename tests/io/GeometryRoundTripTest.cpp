// One grid of known geometry (oblique, flipped, permuted axes, anisotropic spacing) written
// through every format that can hold it and read back through readVolumeSequence: a chosen
// voxel must land at the same world position (LPS mm) within 0.01 mm, with its value.
#include "TestImages.h"

// GCC 12 warns when designated initializers leave members to their defaults, which is the point here.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

#include "io/nifti/NiftiWriter.h"
#include "io/VolumeReader.h"
#include "support/TestData.h"

#include <functional>

using namespace phasecast;
using namespace phasecast::test;

namespace {

struct Orientation {
    const char* name;
    dmat3 direction;
};

std::vector<Orientation> orientations() {
    return {
        {"oblique", rotation(0.3, -0.2, 0.5)},
        {"flip-x-z", dmat3(dvec3(-1, 0, 0), dvec3(0, 1, 0), dvec3(0, 0, -1))},
        {"flip-y-left-handed", dmat3(dvec3(1, 0, 0), dvec3(0, -1, 0), dvec3(0, 0, 1))},
        {"permuted", dmat3(dvec3(0, 0, 1), dvec3(1, 0, 0), dvec3(0, 1, 0))},
    };
}

struct Format {
    const char* file;
    std::function<void(const fusion::VolumeSequence&, const std::filesystem::path&)> write;
    bool sequences = true;
};

std::vector<Format> formats() {
    return {
        {"nifti.nii.gz", [](auto& s, auto& f) { io::writeNifti(s, f); }},
        {"nifti.nii", [](auto& s, auto& f) { io::writeNifti(s, f); }},
        {"nifti2.nii.gz", [](auto& s, auto& f) { io::writeNifti(s, f, {}, io::Overwrite::Yes, io::NiftiVersion::Nifti2); }},
        {"nifti2.nii", [](auto& s, auto& f) { io::writeNifti(s, f, {}, io::Overwrite::Yes, io::NiftiVersion::Nifti2); }},
        {"raw.mha", [](auto& s, auto& f) { writeTestMetaImage(s, f); }},
        {"compressed.mha", [](auto& s, auto& f) { writeTestMetaImage(s, f, {.compressed = true}); }},
        {"separate.mhd", [](auto& s, auto& f) { writeTestMetaImage(s, f, {.separateRaw = true}); }},
        {"separate-compressed.mhd", [](auto& s, auto& f) { writeTestMetaImage(s, f, {.compressed = true, .separateRaw = true}); }},
        {"bigendian.mha", [](auto& s, auto& f) { writeTestMetaImage(s, f, {.bigEndian = true}); }},
        {"lps.nrrd", [](auto& s, auto& f) { writeTestNrrd(s, f); }},
        {"ras-gzip.nrrd", [](auto& s, auto& f) { writeTestNrrd(s, f, {.space = "right-anterior-superior", .gzip = true}); }},
        {"detached.nhdr", [](auto& s, auto& f) { writeTestNrrd(s, f, {.detached = true}); }},
        {"detached-gzip-big.nhdr", [](auto& s, auto& f) { writeTestNrrd(s, f, {.gzip = true, .detached = true, .bigEndian = true}); }},
        {"slicer.seq.nrrd", [](auto& s, auto& f) { writeTestNrrd(s, f); }},
        {"image.vti", [](auto& s, auto& f) { writeTestVti(s, f); }, false},
    };
}

void checkRoundTrip(int frames) {
    const auto dir = scratchDir(frames > 1 ? "roundtrip-4d" : "roundtrip-3d");
    const ivec3 dims(5, 4, 3);
    const dvec3 spacing(0.7, 1.3, 2.5), origin(-12.5, 30.25, 7.0);
    const ivec3 voxel(3, 2, 1);
    for (const auto& o : orientations()) {
        const auto grid = markedGrid(dims, spacing, origin, o.direction, frames);
        const int frame = frames - 1;
        const int marker = voxel.x + 10 * voxel.y + 100 * voxel.z + 1000 * frame;
        const dvec3 expected = transformPoint(grid.geometry.worldFromIndex(), dvec3(voxel));
        for (const auto& f : formats()) {
            if (frames > 1 && !f.sequences) continue;
            SCOPED_TRACE(std::string(o.name) + " via " + f.file);
            const auto path = dir / (std::string(o.name) + "-" + f.file);
            f.write(grid, path);
            const auto back = io::readVolumeSequence(path);
            ASSERT_EQ(back.frameCount(), std::size_t(frames));
            EXPECT_EQ(back.geometry.dims, dims);
            const dvec3 got = worldOfMarker(back, marker, std::size_t(frame));
            EXPECT_LT(glm::distance(got, expected), 0.01) << "voxel at " << got.x << " " << got.y << " " << got.z;
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(back.geometry.spacing[c], spacing[c], 1e-4);
            // The whole grid agrees too: the far corner.
            const dvec3 corner = transformPoint(grid.geometry.worldFromIndex(), dvec3(dims - 1));
            EXPECT_LT(glm::distance(worldOfMarker(back, 4 + 30 + 200 + 1000 * frame, std::size_t(frame)), corner), 0.01);
        }
    }
}

}  // namespace

TEST(GeometryRoundTrip, VoxelLandsAtSameWorldPositionInEveryFormat) { checkRoundTrip(1); }

TEST(GeometryRoundTrip, SequencesKeepFramesAndGeometry) { checkRoundTrip(3); }

TEST(GeometryRoundTrip, RasNrrdOriginIsConvertedToLps) {
    const auto dir = scratchDir("ras-nrrd");
    io::writeNifti(markedGrid({2, 2, 2}, {1, 1, 1}, {0, 0, 0}, dmat3(1.0)), dir / "unused.nii");
    // Written by hand: RAS origin (10, 20, 30) is LPS (-10, -20, 30); RAS +x axis is LPS -x.
    writeBytes(dir / "ras.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nspace: RAS\nsizes: 2 1 1\n"
                                 "space directions: (2,0,0) (0,1,0) (0,0,1)\nencoding: raw\nspace origin: (10,20,30)\n\n" +
                                     std::string("\x05\x07", 2));
    const auto s = io::readVolumeSequence(dir / "ras.nrrd");
    EXPECT_NEAR(s.geometry.origin.x, -10.0, 1e-9);
    EXPECT_NEAR(s.geometry.origin.y, -20.0, 1e-9);
    EXPECT_NEAR(s.geometry.origin.z, 30.0, 1e-9);
    EXPECT_NEAR(s.geometry.direction[0].x, -1.0, 1e-12);
    EXPECT_NEAR(s.geometry.spacing.x, 2.0, 1e-12);
    EXPECT_EQ(s.value(0, 1), 7.0);
}
