// `--nifti-version` of the commands that write NIfTI (phantom, simulate-us): 2 writes NIfTI-2
// files (540-byte header) that read back with the same grid and voxels as the NIfTI-1 files of
// the same command; both versions carry the frame time (xyzt_units mm and s), which `info --json`
// reports with its phase source; a version other than 1 or 2 is a usage error (exit 2).
#include "support/RunCommand.h"
#include "support/TestData.h"

#include "io/nifti/NiftiHeaderCheck.h"
#include "io/VolumeReader.h"

#include <nlohmann/json.hpp>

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
        const fusion::VolumeSequence one = io::readVolumeSequence(dir / "v1" / name);
        const fusion::VolumeSequence two = io::readVolumeSequence(dir / "v2" / name);
        expectSameSequence(two, one);
        // The phantom beats once a second: each frame lasts 1000 / frames ms (NIfTI-1 keeps the
        // seconds as float32, NIfTI-2 as double).
        const double frameMs = 1000.0 / double(one.frameCount());
        EXPECT_NEAR(one.frameTimeMs, frameMs, 1e-4);
        EXPECT_NEAR(two.frameTimeMs, frameMs, 1e-9);
        EXPECT_EQ(one.phaseSource, fusion::PhaseSource::FileTiming);
        EXPECT_EQ(two.phaseSource, fusion::PhaseSource::FileTiming);
    }
    for (const char* v : {"v1", "v2"}) {
        const auto info = test::runPhasecast("info --json " + quoted((dir / v / "mr.nii.gz").string()));
        ASSERT_EQ(info.exitCode, 0) << info.output;
        const nlohmann::json j = nlohmann::json::parse(info.output.substr(info.output.find('[')))[0];
        ASSERT_TRUE(j["frameTimeMs"].is_number()) << info.output;
        EXPECT_NEAR(j["frameTimeMs"].get<double>(), 1000.0 / 3.0, 1e-4) << v;
        EXPECT_EQ(j["phaseSource"], "frame time in the file") << v;
    }
    const auto sim = test::runPhasecast("simulate-us " + quoted((dir / "v1" / "mr.nii.gz").string()) + " --out " +
                                        quoted((dir / "sim").string()) + " --no-speckle --nifti-version 2");
    ASSERT_EQ(sim.exitCode, 0) << sim.output;
    EXPECT_EQ(io::checkNiftiHeader(dir / "sim" / "us-slice.nii.gz").version, 2);
    // simulate-us keeps the MR's frame time.
    EXPECT_NEAR(io::readVolumeSequence(dir / "sim" / "us-slice.nii.gz").frameTimeMs, 1000.0 / 3.0, 1e-4);

    const auto bad = test::runPhasecast("phantom --out " + quoted((dir / "v3").string()) + " --size 16 --nifti-version 3");
    EXPECT_EQ(bad.exitCode, 2) << bad.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "v3" / "mr.nii.gz"));
}
