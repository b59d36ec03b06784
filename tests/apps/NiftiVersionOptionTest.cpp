// `--nifti-version` of the commands that write NIfTI (phantom, simulate-us): 2 writes NIfTI-2
// files (540-byte header) that read back with the same grid and voxels as the NIfTI-1 files of
// the same command; a version other than 1 or 2 is a usage error (exit 2).
#include "support/RunCommand.h"
#include "support/TestData.h"

#include "io/nifti/NiftiHeaderCheck.h"
#include "io/VolumeReader.h"

#include <cstring>

using namespace phasecast;
using phasecast::test::quoted;

namespace {

void expectSameSequence(const fusion::VolumeSequence& a, const fusion::VolumeSequence& b) {
    ASSERT_EQ(a.frameCount(), b.frameCount());
    EXPECT_EQ(a.geometry.dims, b.geometry.dims);
    EXPECT_LT(glm::distance(a.geometry.origin, b.geometry.origin), 1e-4);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(a.geometry.spacing[c], b.geometry.spacing[c], 1e-6);
        EXPECT_LT(glm::distance(a.geometry.direction[c], b.geometry.direction[c]), 1e-6);
    }
    for (std::size_t f = 0; f < a.frameCount(); ++f)
        EXPECT_EQ(*a.frames[f], *b.frames[f]) << "frame " << f;
}

}  // namespace

TEST(NiftiVersionOption, PhantomAndSimulateUsWriteNifti2WhenAsked) {
    const auto dir = test::scratchDir("nifti-version-option");
    for (const char* v : {"1", "2"}) {
        const auto r = test::runPhasecast("phantom --out " + quoted((dir / (std::string("v") + v)).string()) +
                                          " --size 16 --phases 3 --nifti-version " + v);
        ASSERT_EQ(r.exitCode, 0) << r.output;
    }
    for (const char* name : {"mr.nii.gz", "us-apical-4-chamber.nii.gz", "us-3d.nii.gz"}) {
        SCOPED_TRACE(name);
        EXPECT_EQ(io::checkNiftiHeader(dir / "v1" / name).version, 1);
        EXPECT_EQ(io::checkNiftiHeader(dir / "v2" / name).version, 2);
        expectSameSequence(io::readVolumeSequence(dir / "v2" / name), io::readVolumeSequence(dir / "v1" / name));
    }
    const auto sim = test::runPhasecast("simulate-us " + quoted((dir / "v1" / "mr.nii.gz").string()) + " --out " +
                                        quoted((dir / "sim").string()) + " --no-speckle --nifti-version 2");
    ASSERT_EQ(sim.exitCode, 0) << sim.output;
    EXPECT_EQ(io::checkNiftiHeader(dir / "sim" / "us-slice.nii.gz").version, 2);

    const auto bad = test::runPhasecast("phantom --out " + quoted((dir / "v3").string()) + " --size 16 --nifti-version 3");
    EXPECT_EQ(bad.exitCode, 2) << bad.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "v3" / "mr.nii.gz"));
}
