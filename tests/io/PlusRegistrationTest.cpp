// Intensity registration on real tracked ultrasound: each frame of the PLUS spine-phantom sweep,
// moved 5 mm and 5 degrees off its tracked pose (seeded, about the frame's centre), is
// registered by NMI to the volume PLUS reconstructed from the sweep, in the same Reference
// frame. The tracked pose is the ground truth: the result must come back within 2 mm (RMS over
// the frame's fan) for at least 90 % of the frames; the distribution over frames is printed.
#include "fusion/PlaneTexels.h"
#include "fusion/registration/IntensityRegistration.h"
#include "fusion/registration/SimulatedTrials.h"
#include "io/tracked/TrackedSequenceReader.h"
#include "io/VolumeReader.h"
#include "support/TestData.h"

#include <algorithm>
#include <cstdio>

using namespace phasecast;

TEST(PlusRegistration, SpineFramesReturnToTheirTrackedPoseOnTheReconstructedVolume) {
    const char* sweep = "us-tracked-plus/SpinePhantomFreehand.igs.mha";
    const char* config = "us-tracked-plus/config/PlusDeviceSet_SpinePhantomFreehandReconstructionOnly.xml";
    const char* reconstructed = "us-tracked-plus/SpinePhantomFreehandReconstructed.mha";
    PHASECAST_REQUIRE_DATA(sweep);
    PHASECAST_REQUIRE_DATA(reconstructed);
    io::TrackedSequenceOptions read;
    read.calibration = test::dataDir() / config;
    const fusion::TrackedSequence t = io::readTrackedSequence(test::dataDir() / sweep, read);
    const fusion::VolumeSequence volume = io::readVolumeSequence(test::dataDir() / reconstructed);
    const fusion::FixedVolume fixed(volume, 0, false);

    fusion::IntensityRegistrationOptions options;
    options.metric = fusion::RegistrationMetric::Nmi;
    // 820 x 616 pixels of about 0.08 mm: blocks of 16 and 8 pixels are about 1.3 and 0.65 mm,
    // the finest near the reconstruction's 0.5 mm voxels.
    options.levels = {16, 8};
    fusion::TrialOptions offset;
    offset.minMm = offset.maxMm = 5.0;
    offset.minDegrees = offset.maxDegrees = 5.0;

    std::vector<double> errorsMm, startsMm, seconds;
    for (std::size_t f = 0; f < t.frames.size(); ++f) {
        bool ok = false;
        const auto worldFromIndex = t.worldFromIndex(f, "Reference", &ok);
        if (!worldFromIndex || !ok) continue;
        fusion::MovingFrame moving;
        moving.images = &t.images;
        moving.frame = f;
        moving.modalityFromIndex = *worldFromIndex;
        // The fan as the renderer finds it: the frame's non-zero region, closed over speckle.
        const fusion::PlaneTexels texels = fusion::planeTexels(t.images, f, fusion::SectorMode::NonZero);
        moving.sector.resize(std::size_t(texels.width) * std::size_t(texels.height));
        for (int y = 0; y < texels.height; ++y)
            for (int x = 0; x < texels.width; ++x) moving.sector[std::size_t(y) * texels.width + x] = texels.inSector(x, y);
        const fusion::MovingGrid fan = fusion::movingGrid(t.images, f, moving.modalityFromIndex, moving.sector, 8);
        std::vector<dvec3> points;
        dvec3 centre(0.0);
        for (std::size_t i = 0; i < fan.points.size(); ++i)
            if (fan.mask[i]) points.push_back(fan.points[i]), centre += fan.points[i];
        centre /= double(points.size());
        const dmat4 start = fusion::randomRigidOffset(std::uint32_t(100 + f), centre, offset);
        const fusion::IntensityRegistrationResult r = fusion::registerFrame(fixed, moving, start, options);
        errorsMm.push_back(fusion::poseDifference(r.referenceFromModality, dmat4(1.0), points).rmsMm);
        startsMm.push_back(fusion::poseDifference(start, dmat4(1.0), points).rmsMm);
        seconds.push_back(r.seconds);
    }
    ASSERT_GE(errorsMm.size(), 20u) << "the spine sweep has 21 frames with a complete chain";
    std::vector<double> sorted = errorsMm;
    std::sort(sorted.begin(), sorted.end());
    const auto at = [&](double p) { return sorted[std::size_t(p * double(sorted.size() - 1) + 0.5)]; };
    double meanSeconds = 0.0;
    for (double s : seconds) meanSeconds += s / double(seconds.size());
    std::size_t within = 0;
    for (double e : errorsMm) within += e <= 2.0;
    std::printf("[ PLUS     ] %zu frames, start %.1f-%.1f mm RMS; error median %.2f, p90 %.2f, max %.2f mm; %zu within 2 mm; %.2f s each\n",
                errorsMm.size(), *std::min_element(startsMm.begin(), startsMm.end()),
                *std::max_element(startsMm.begin(), startsMm.end()), at(0.5), at(0.9), sorted.back(), within, meanSeconds);
    EXPECT_GE(double(within), 0.9 * double(errorsMm.size()));
    EXPECT_LT(at(0.5), 1.0);
}
