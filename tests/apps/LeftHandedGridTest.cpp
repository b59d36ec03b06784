// A left-handed NIfTI (qfac = -1: the same voxels in the world, the k order reversed, the
// reflection in the direction matrix) must look and behave like its right-handed twin through
// everything that samples a volume: the GPU ray caster, the CPU reference, picking and the
// ultrasound simulator. Both files are written here, read by io::readVolumeSequence.
#include "support/GlFixture.h"
#include "support/ImageCompare.h"
#include "support/SyntheticVolumes.h"
#include "support/TestData.h"
#include "support/TestNifti.h"

#include "fusion/DefaultScene.h"
#include "fusion/RayPick.h"
#include "fusion/SceneFrame.h"
#include "fusion/SimulatedUltrasound.h"
#include "fusion/registration/SimulatedTrials.h"
#include "io/scene/PhantomScene.h"
#include "io/VolumeReader.h"
#include "render/GpuScene.h"
#include "render/LayoutRenderer.h"
#include "render/RayCaster.h"
#include "render/reference/CpuRayCaster.h"

#include <fstream>

using namespace phasecast;

namespace {

// As in tests/render/RayCastReferenceTest.cpp: 40 dB is about 2.5 grey levels RMS, room for
// float arithmetic; a mirrored sample position or a wrong matrix costs 15-25 dB.
constexpr double MinPsnr = 40.0;
const ivec2 Size{128, 128};

struct Twins {
    std::shared_ptr<fusion::VolumeSequence> right, left;
};

// The phantom on an oblique anisotropic grid, written right-handed and mirrored, and read back.
Twins readTwins() {
    const auto dir = test::scratchDir("left-handed-twins");
    const auto source = test::sampleOnGrid(test::obliqueGeometry(), 2, fusion::phantomIntensity);
    const auto write = [&](const fusion::VolumeSequence& s, const char* name) {
        std::ofstream(dir / name, std::ios::binary) << test::niftiBytes(s);
        return std::make_shared<fusion::VolumeSequence>(io::readVolumeSequence(dir / name));
    };
    Twins t{write(*source, "right.nii"), write(test::reversedSlices(*source), "left.nii")};
    return t;
}

// The same scene (camera, transfer function) with the other twin as its volume.
fusion::Scene withVolume(fusion::Scene scene, std::shared_ptr<const fusion::VolumeSequence> seq) {
    scene.volumes[0].sequence = std::move(seq);
    return scene;
}

fusion::Scene twinScene(const Twins& t) {
    fusion::Scene scene = fusion::sceneForVolume(t.right);
    scene.camera.zoom(1.8);
    scene.camera.orbit(35.0, 20.0);
    return scene;
}

class LeftHandedGrid : public test::GlTest {};

}  // namespace

TEST(LeftHandedGridIo, TheTwinsAreMirrorImagesOfOneAnother) {
    const Twins t = readTwins();
    ASSERT_GT(glm::determinant(t.right->geometry.direction), 0.0);
    ASSERT_LT(glm::determinant(t.left->geometry.direction), 0.0);
    // First slice of the left file is the last of the right one.
    const ivec3 d = t.right->geometry.dims;
    const std::size_t slice = std::size_t(d.x) * d.y;
    for (std::size_t v : {std::size_t(0), slice / 2 + 3})
        EXPECT_EQ(t.left->value(1, v), t.right->value(1, v + slice * std::size_t(d.z - 1)));
}

TEST(LeftHandedGridIo, GetsTheSameDefaultViewAsItsTwin) {
    // The grid's slices are thick (5.7 mm against 2.3 mm): the default view looks along them.
    const Twins t = readTwins();
    const fusion::Camera a = fusion::sceneForVolume(t.right).camera, b = fusion::sceneForVolume(t.left).camera;
    // The NIfTI header holds float32 offsets and quaternions: 1e-3 mm is far above their
    // rounding (~1e-5 mm here) and far below a camera on the other side (~hundreds of mm).
    EXPECT_LT(glm::distance(a.eye, b.eye), 1e-3);
    EXPECT_LT(glm::distance(a.target, b.target), 1e-3);
    EXPECT_LT(glm::distance(a.up, b.up), 1e-6);
}

TEST(LeftHandedGridIo, GetsTheSameSimulatedPlanesAsItsTwin) {
    // simulate-us's default poses: the slice plane and two planes across the slices.
    const Twins t = readTwins();
    const auto a = io::centralPlanePoses(*t.right), b = io::centralPlanePoses(*t.left);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        SCOPED_TRACE(a[i].name);
        EXPECT_LT(glm::distance(a[i].pose.origin, b[i].pose.origin), 1e-3);  // float32 header fields, as above
        EXPECT_LT(glm::distance(a[i].pose.uAxis, b[i].pose.uAxis), 1e-6);
        EXPECT_LT(glm::distance(a[i].pose.vAxis, b[i].pose.vAxis), 1e-6);
    }
}

TEST(LeftHandedGridIo, GetsTheSameRegistrationTrialPlaneAsItsTwin) {
    // The simulated registration trials' oblique plane: a mirrored one (beam and fan apex on
    // the other side) is another, harder trial, and broke the exactness tests on ACDC.
    const Twins t = readTwins();
    const fusion::PlanePose a = fusion::obliqueTrialPlane(*t.right).pose, b = fusion::obliqueTrialPlane(*t.left).pose;
    ASSERT_EQ(a.size, b.size);
    EXPECT_LT(glm::distance(a.origin, b.origin), 1e-3);  // float32 header fields, as above
    EXPECT_LT(glm::distance(a.uAxis, b.uAxis), 1e-6);
    EXPECT_LT(glm::distance(a.vAxis, b.vAxis), 1e-6);
}

TEST_F(LeftHandedGrid, RendersTheSamePictureAsItsRightHandedTwin) {
    const Twins t = readTwins();
    const fusion::Scene right = twinScene(t), left = withVolume(right, t.left);
    for (double phase : {0.0, 0.5}) {
        render::GpuScene gpuRight, gpuLeft;
        gpuRight.sync(right);
        gpuLeft.sync(left);
        render::RayCaster caster;
        const auto rightImage = caster.render(right, fusion::frameAt(right, phase), gpuRight, Size);
        const auto leftImage = caster.render(left, fusion::frameAt(left, phase), gpuLeft, Size);
        const auto leftReference = render::reference::renderReference(left, fusion::frameAt(left, phase), Size);
        const std::string name = "left-handed-phase-" + std::to_string(int(phase * 10));
        EXPECT_GT(test::coveredFraction(rightImage), 0.05) << "the right-handed picture shows nothing";
        const test::ImageDifference twins = test::compareImages(leftImage, rightImage);
        const test::ImageDifference reference = test::compareImages(leftImage, leftReference);
        std::printf("[ PSNR     ] %s: twins %.1f dB, against the CPU reference %.1f dB\n", name.c_str(), twins.psnr, reference.psnr);
        EXPECT_GE(twins.psnr, MinPsnr) << "pictures in " << test::writeFailureImages(name, leftImage, rightImage);
        EXPECT_GE(reference.psnr, MinPsnr) << "pictures in " << test::writeFailureImages(name + "-reference", leftImage, leftReference);
    }
}

TEST_F(LeftHandedGrid, ReslicesTheSameSlicesAsItsRightHandedTwin) {
    const Twins t = readTwins();
    fusion::Scene right = twinScene(t);
    // The cursor on a voxel centre of one slice (not half-way between two, where each grid
    // would round to its own neighbour).
    const fusion::VolumeGeometry& g = right.volumes[0].sequence->geometry;
    right.workspace.cursor = fusion::WorldCursor{transformPoint(g.worldFromIndex(), dvec3((g.dims.x - 1) * 0.5, (g.dims.y - 1) * 0.5, double(g.dims.z / 2)))};
    const fusion::Scene left = withVolume(right, t.left);
    render::GpuScene gpuRight, gpuLeft;
    gpuRight.sync(right);
    gpuLeft.sync(left);
    render::LayoutRenderer renderer;
    for (fusion::ViewKind kind : {fusion::ViewKind::Axial, fusion::ViewKind::Coronal, fusion::ViewKind::Sagittal,
                                  fusion::ViewKind::Acquired}) {
        fusion::ViewState view;
        view.spec.kind = kind;
        const auto rightImage = renderer.renderSingle(right, fusion::frameAt(right, 0.0), gpuRight, view, Size);
        const auto leftImage = renderer.renderSingle(left, fusion::frameAt(left, 0.0), gpuLeft, view, Size);
        const std::string name = "left-handed-" + view.spec.name();
        EXPECT_GT(test::coveredFraction(rightImage), 0.05) << name << ": the slice shows nothing";
        const test::ImageDifference twins = test::compareImages(leftImage, rightImage);
        std::printf("[ PSNR     ] %s: twins %.1f dB (max diff %d)\n", name.c_str(), twins.psnr, twins.maxDifference);
        // The same world points sampled from mirrored grids: the same slice (the acquired view
        // follows the stack's own axes, which the twins share up to the sign of k).
        EXPECT_GE(twins.psnr, MinPsnr) << "pictures in " << test::writeFailureImages(name, leftImage, rightImage);
    }
}

TEST(LeftHandedGridIo, PicksTheSamePointAsItsTwin) {
    const Twins t = readTwins();
    const fusion::Scene right = twinScene(t), left = withVolume(right, t.left);
    int hits = 0;
    for (const dvec2 pixel : {dvec2(64, 64), dvec2(50, 70), dvec2(80, 58)}) {
        const fusion::PickRay ray = fusion::rayThroughPixel(right.camera, Size, pixel);
        const auto a = fusion::pickVolume(right, fusion::frameAt(right, 0.0), 0, ray, 0.3);
        const auto b = fusion::pickVolume(left, fusion::frameAt(left, 0.0), 0, ray, 0.3);
        ASSERT_EQ(a.has_value(), b.has_value());
        if (!a) continue;
        ++hits;
        // Within one ray step of each other (the resolution pickVolume promises).
        EXPECT_LT(glm::distance(a->world, b->world), right.stepMm() + 1e-6);
    }
    EXPECT_GE(hits, 2) << "the rays missed the heart: the test proves nothing";
}

TEST(LeftHandedGridIo, SimulatesTheSameUltrasoundAsItsTwin) {
    const Twins t = readTwins();
    fusion::UltrasoundSimulation sim;
    sim.pose.size = {64, 64};
    sim.pose.pixelSizeMm = {1.5, 1.5};
    sim.pose.origin = dvec3(-48.0, -48.0, 4.0);
    sim.speckle.enabled = false;
    sim.valueLo = 0.0;
    sim.valueHi = 40000.0;
    const auto a = fusion::simulatePlane(*t.right, sim), b = fusion::simulatePlane(*t.left, sim);
    ASSERT_EQ(a.frameCount(), b.frameCount());
    std::size_t lit = 0;
    for (std::size_t f = 0; f < a.frameCount(); ++f)
        for (std::size_t v = 0; v < a.geometry.voxelCount(); ++v) {
            EXPECT_NEAR(a.value(f, v), b.value(f, v), 1.0) << "frame " << f << " pixel " << v;
            lit += a.value(f, v) > 20 ? 1 : 0;
        }
    EXPECT_GT(lit, a.geometry.voxelCount() / 10) << "the plane missed the heart: the test proves nothing";
}
