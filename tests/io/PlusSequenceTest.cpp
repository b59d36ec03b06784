// PLUS tracked sequences: the real spine-phantom sweep mapped through its transform chain
// must land on the volume PLUS reconstructed from it; synthetic chains check the composition
// and inversion by name, and status flags.
#include "TestImages.h"

#include "io/Describe.h"
#include "io/InputError.h"
#include "io/tracked/TrackedSequenceReader.h"
#include "io/VolumeReader.h"
#include "support/TestData.h"

#include <cmath>

using namespace phasecast;
using namespace phasecast::test;

namespace {

const char* SpineSweep = "us-tracked-plus/SpinePhantomFreehand.igs.mha";
const char* SpineConfig = "us-tracked-plus/config/PlusDeviceSet_SpinePhantomFreehandReconstructionOnly.xml";
const char* SpineVolume = "us-tracked-plus/SpinePhantomFreehandReconstructed.mha";

// Normalized correlation between frame pixels and the volume at their world positions
// (nearest voxel) over pixels where both have data, with the frame displaced by `shift` mm in the world.
double correlation(const fusion::TrackedSequence& t, const fusion::VolumeSequence& volume, const std::string& world,
                   const std::function<dvec3(std::size_t frame)>& shift) {
    const dmat4 volumeIndexFromWorld = glm::inverse(volume.geometry.worldFromIndex());
    const ivec3 d = t.images.geometry.dims, vd = volume.geometry.dims;
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, n = 0;
    for (std::size_t f = 0; f < t.frames.size(); f += 2) {
        bool ok = false;
        const auto worldFromIndex = t.worldFromIndex(f, world, &ok);
        if (!worldFromIndex || !ok) continue;
        const dvec3 offset = shift(f);
        for (int y = 0; y < d.y; y += 4)
            for (int x = 0; x < d.x; x += 4) {
                const dvec3 w = transformPoint(*worldFromIndex, dvec3(x, y, 0)) + offset;
                const dvec3 vi = glm::round(transformPoint(volumeIndexFromWorld, w));
                if (vi.x < 0 || vi.y < 0 || vi.z < 0 || vi.x >= vd.x || vi.y >= vd.y || vi.z >= vd.z) continue;
                const double a = t.images.value(f, std::size_t(y) * d.x + x);
                const double b = volume.value(0, (std::size_t(vi.z) * vd.y + std::size_t(vi.y)) * vd.x + std::size_t(vi.x));
                // Only where both hold data: inside the fan and inside the swept volume, so that
                // the score measures structure, not the outline of the sweep.
                if (a <= 0.0 || b <= 0.0) continue;
                sx += a; sy += b; sxx += a * a; syy += b * b; sxy += a * b; n += 1;
            }
    }
    if (n < 1000) return 0.0;
    const double cov = sxy / n - sx / n * sy / n;
    return cov / std::sqrt((sxx / n - sx * sx / n / n) * (syy / n - sy * sy / n / n));
}

}  // namespace

TEST(PlusSequence, SpinePhantomReadsFramesTransformsAndTimestamps) {
    PHASECAST_REQUIRE_DATA(SpineSweep);
    io::TrackedSequenceOptions options;
    options.calibration = dataDir() / SpineConfig;
    const auto t = io::readTrackedSequence(dataDir() / SpineSweep, options);
    EXPECT_EQ(t.images.geometry.dims, ivec3(820, 616, 1));
    ASSERT_EQ(t.frames.size(), 21u);
    EXPECT_EQ(t.images.frameCount(), 21u);
    const auto names = t.transformNames();
    for (const char* n : {"ImageToProbe", "ProbeToTracker", "ReferenceToTracker", "StylusToTracker", "PhantomToReference"})
        EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
    EXPECT_NEAR(t.frames[0].timestampSeconds, 215.102186, 1e-6);
    EXPECT_GT(t.frames[20].timestampSeconds, t.frames[0].timestampSeconds);
    EXPECT_NEAR(t.frames[0].transforms.at("ProbeToTracker").toFromFrom[3][0], 172.641, 1e-9);  // row 0, column 3
    EXPECT_EQ(t.okFrameCount("Reference"), 21u);
    // The calibration's scale: about 0.08 mm per pixel.
    const dmat4 probeFromImage = t.staticTransforms.at("ImageToProbe");
    EXPECT_NEAR(glm::length(dvec3(probeFromImage[0])), 0.08, 0.01);
    // TrackerFromReference = inverse(ReferenceToTracker): composing both ways gives identity.
    const auto referenceFromTracker = t.transform(3, "Tracker", "Reference");
    ASSERT_TRUE(referenceFromTracker);
    const dmat4 id = *referenceFromTracker * t.frames[3].transforms.at("ReferenceToTracker").toFromFrom;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(id[c][r], c == r ? 1.0 : 0.0, 1e-9);
}

TEST(PlusSequence, SpineFramesFallOnTheReconstructedVolume) {
    PHASECAST_REQUIRE_DATA(SpineSweep);
    PHASECAST_REQUIRE_DATA(SpineVolume);
    io::TrackedSequenceOptions options;
    options.calibration = dataDir() / SpineConfig;
    const auto t = io::readTrackedSequence(dataDir() / SpineSweep, options);
    const auto volume = io::readVolumeSequence(dataDir() / SpineVolume);
    // PLUS reconstructs in the Reference frame (its default ReferenceCoordinateFrame).
    const std::string world = "Reference";
    const double aligned = correlation(t, volume, world, [](std::size_t) { return dvec3(0.0); });
    // 5 mm along each frame's own lateral axis (image x) and along its normal.
    const double lateral = correlation(t, volume, world, [&](std::size_t f) {
        return 5.0 * glm::normalize(dvec3((*t.worldFromImage(f, world))[0]));
    });
    const double depth = correlation(t, volume, world, [&](std::size_t f) {
        return 5.0 * glm::normalize(dvec3((*t.worldFromImage(f, world))[1]));
    });
    RecordProperty("aligned", std::to_string(aligned));
    std::printf("correlation aligned %.3f, 5 mm lateral %.3f, 5 mm depth %.3f\n", aligned, lateral, depth);
    // Measured: 0.978 aligned, 0.89 / 0.85 shifted (the phantom's structures are smooth, so a
    // shift lowers the score by ~0.1, and the misfit 1 - r grows five-fold).
    EXPECT_GT(aligned, 0.95);
    EXPECT_GT(aligned, lateral + 0.05);
    EXPECT_GT(aligned, depth + 0.05);
    EXPECT_LT(1.0 - aligned, 0.4 * (1.0 - std::max(lateral, depth)));
}

TEST(PlusSequence, NwireStylusIsFlaggedInvalidButImageChainIsOk) {
    PHASECAST_REQUIRE_DATA("us-tracked-plus/NwirePhantomFreehand.igs.mha");
    io::TrackedSequenceOptions options;
    options.calibration = dataDir() / "us-tracked-plus/config/PlusDeviceSet_NwirePhantomFreehand_vtkVolumeReconstructorTest2.xml";
    const auto j = io::describe(dataDir() / "us-tracked-plus/NwirePhantomFreehand.igs.mha", options);
    EXPECT_EQ(j["frames"], 97);
    EXPECT_EQ(j["format"], "PLUS sequence (MetaImage)");
    std::map<std::string, int> ok;
    for (const auto& e : j["tracked"]["transforms"]) ok[e["name"]] = e["okFrames"];
    EXPECT_EQ(ok.at("StylusToTracker"), 0);  // every frame says INVALID
    EXPECT_EQ(ok.at("ProbeToTracker"), 97);
    EXPECT_EQ(j["tracked"]["okFramesImageTo"]["Reference"], 97);
    EXPECT_NE(io::describeText(j).find("StylusToTracker: 0 frames OK"), std::string::npos);
}

TEST(PlusSequence, ChainsComposeByNameAndStatusesFlagFrames) {
    const auto dir = scratchDir("plus-synthetic");
    // Two 3x2 frames; frame 1's probe tracking is MISSING.
    const dmat4 trackerFromProbe = glm::translate(dmat4(1.0), dvec3(10, 0, 0)) * glm::rotate(dmat4(1.0), 0.5, dvec3(0, 0, 1));
    const dmat4 trackerFromReference = glm::translate(dmat4(1.0), dvec3(0, -4, 2));
    const auto row = [](const dmat4& m) {
        std::string s;
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) s += " " + std::to_string(m[c][r]);
        return s;
    };
    std::string header = "ObjectType = Image\nNDims = 3\nBinaryData = True\nCompressedData = False\nDimSize = 3 2 2\n"
                         "Kinds = domain domain list\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\n";
    for (int f = 0; f < 2; ++f) {
        char p[32];
        std::snprintf(p, sizeof p, "Seq_Frame%04d_", f);
        header += std::string(p) + "ProbeToTrackerTransform =" + row(trackerFromProbe) + "\n";
        header += std::string(p) + "ProbeToTrackerTransformStatus = " + (f == 1 ? "MISSING" : "OK") + "\n";
        header += std::string(p) + "ReferenceToTrackerTransform =" + row(trackerFromReference) + "\n";
        header += std::string(p) + "Timestamp = " + std::to_string(1.0 + 0.25 * f) + "\n";
        header += std::string(p) + "ImageStatus = OK\n";
    }
    writeBytes(dir / "calib.txt", "# probeFromImage\n0.5 0 0 1\n0 0.5 0 2\n0 0 0.5 3\n0 0 0 1\n");
    writeBytes(dir / "synthetic.igs.mha", header + "ElementDataFile = LOCAL\n" + std::string(12, '\x01'));
    io::TrackedSequenceOptions options;
    options.calibration = dir / "calib.txt";
    options.heartRateBpm = 60.0;
    const auto t = io::readTrackedSequence(dir / "synthetic.igs.mha", options);
    bool ok0 = false, ok1 = true;
    const auto m0 = t.worldFromImage(0, "Reference", &ok0);
    const auto m1 = t.worldFromImage(1, "Reference", &ok1);
    ASSERT_TRUE(m0 && m1);
    EXPECT_TRUE(ok0);
    EXPECT_FALSE(ok1);  // flagged, not silently used
    EXPECT_EQ(t.okFrameCount("Reference"), 1u);
    const dmat4 probeFromImage = t.staticTransforms.at("ImageToProbe");
    const dvec3 expected = transformPoint(glm::inverse(trackerFromReference) * trackerFromProbe * probeFromImage, dvec3(2, 1, 0));
    EXPECT_LT(glm::distance(transformPoint(*m0, dvec3(2, 1, 0)), expected), 1e-5);
    // Phases from timestamps at 60 bpm: 0.25 s apart is a quarter cycle.
    EXPECT_EQ(t.images.phaseSource, fusion::PhaseSource::Timestamps);
    EXPECT_NEAR(t.images.framePhases[1] - t.images.framePhases[0], 0.25, 1e-9);
    EXPECT_NEAR(t.images.frameTimeMs, 250.0, 1e-6);
}

TEST(PlusSequence, FrameFieldsBeyondTheImageAreRefused) {
    const auto dir = scratchDir("plus-beyond");
    writeBytes(dir / "bad.igs.mha", "ObjectType = Image\nNDims = 3\nDimSize = 2 2 1\nKinds = domain domain list\nElementType = MET_UCHAR\n"
                                    "Seq_Frame0005_Timestamp = 3\nElementDataFile = LOCAL\n" + std::string(4, '\0'));
    try {
        io::readTrackedSequence(dir / "bad.igs.mha");
        FAIL() << "expected InputError";
    } catch (const io::InputError& e) {
        EXPECT_EQ(e.field(), "Seq_Frame0005_Timestamp");
    }
}
