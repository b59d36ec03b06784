// GPU pictures against the CPU reference (double precision, same optical model) on small
// phantoms: PSNR >= 40 dB (the bound: about 2.5 grey levels RMS, room for the GPU's
// reduced-precision filtering weights and float arithmetic, far below a wrong sample position,
// matrix or transfer lookup, which costs 15-25 dB). Each picture must also show something.
#include "support/GlFixture.h"
#include "support/ImageCompare.h"
#include "support/SyntheticVolumes.h"

#include "fusion/DefaultScene.h"
#include "fusion/Phantom.h"
#include "fusion/SceneFrame.h"
#include "render/GpuScene.h"
#include "render/RayCaster.h"
#include "render/reference/CpuRayCaster.h"

using namespace phasecast;

namespace {

constexpr double MinPsnr = 40.0;
const ivec2 Size{128, 128};

std::shared_ptr<fusion::VolumeSequence> phantom(int size = 64, int phases = 2) {
    fusion::PhantomOptions o;
    o.size = size;
    o.phases = phases;
    return std::make_shared<fusion::VolumeSequence>(fusion::makeHeartPhantom(o));
}

class RayCastReference : public test::GlTest {
protected:
    // The default camera fits the whole grid; the heart fills more of the picture closer up.
    static fusion::Scene closeUp(fusion::Scene scene) {
        scene.camera.zoom(1.8);
        return scene;
    }
    void expectMatch(const fusion::Scene& scene, double phase, const std::string& name) {
        render::GpuScene gpu;
        gpu.sync(scene);
        render::RayCaster caster;
        const fusion::SceneFrame frame = fusion::frameAt(scene, phase);
        const fusion::RgbaImage gpuImage = caster.render(scene, frame, gpu, Size);
        const fusion::RgbaImage cpuImage = render::reference::renderReference(scene, frame, Size);
        const test::ImageDifference d = test::compareImages(gpuImage, cpuImage);
        std::printf("[ PSNR     ] %s: %.1f dB (max diff %d, mean %.3f)\n", name.c_str(), d.psnr, d.maxDifference, d.meanDifference);
        EXPECT_GT(test::coveredFraction(cpuImage), 0.05) << name << ": the reference shows nothing";
        EXPECT_GE(d.psnr, MinPsnr) << name << ": max diff " << d.maxDifference << ", mean " << d.meanDifference
                                   << "; pictures in " << test::writeFailureImages(name, gpuImage, cpuImage);
        EXPECT_LE(d.maxDifference, test::MaxReferenceDifference)
            << name << ": " << d.psnr << " dB; pictures in " << test::writeFailureImages(name, gpuImage, cpuImage);
        last = gpuImage;
    }
    fusion::RgbaImage last;
};

}  // namespace

TEST_F(RayCastReference, PlainView) {
    fusion::Scene scene = closeUp(fusion::sceneForVolume(phantom()));
    expectMatch(scene, 0.0, "plain");
}

TEST_F(RayCastReference, ObliqueAnisotropicNonCubicVolume) {
    auto seq = test::sampleOnGrid(test::obliqueGeometry(), 1, fusion::phantomIntensity);
    fusion::Scene scene = closeUp(fusion::sceneForVolume(seq));
    scene.camera.orbit(35.0, 20.0);
    expectMatch(scene, 0.0, "oblique");
}

TEST_F(RayCastReference, ClippedViewCutsTheVolumeOpen) {
    fusion::Scene scene = closeUp(fusion::sceneForVolume(phantom()));
    expectMatch(scene, 0.0, "unclipped");
    const fusion::RgbaImage whole = last;
    // Cut away the anterior half (LPS: anterior is -y): the cavities open towards the camera.
    scene.clipPlanes.push_back({dvec3(0.0, 0.0, 0.0), dvec3(0.0, 1.0, 0.0), true});
    expectMatch(scene, 0.0, "clipped");
    EXPECT_LT(test::compareImages(whole, last).psnr, 30.0) << "the clip plane did not change the picture";
}

TEST_F(RayCastReference, CropBoxAndSecondClipPlane) {
    fusion::Scene scene = closeUp(fusion::sceneForVolume(phantom()));
    scene.cropBox = {dvec3(-60.0, -60.0, -25.0), dvec3(60.0, 60.0, 40.0), true};
    scene.clipPlanes.push_back({dvec3(10.0, 0.0, 0.0), glm::normalize(dvec3(-1.0, 0.2, 0.0)), true});
    expectMatch(scene, 0.0, "crop");
}

TEST_F(RayCastReference, SeededJitterMatchesTheReferenceHash) {
    fusion::Scene scene = closeUp(fusion::sceneForVolume(phantom()));
    scene.render.jitter = true;
    scene.render.jitterSeed = 1234;
    expectMatch(scene, 0.0, "jitter");
}

TEST_F(RayCastReference, SignedSixteenBitWithRescale) {
    // As in the ACDC files: int16 raw values (negative) with scl_slope / scl_inter.
    auto src = phantom(48, 1);
    auto seq = std::make_shared<fusion::VolumeSequence>(*src);
    seq->scalarType = fusion::ScalarType::Int16;
    seq->rescaleSlope = 0.5;
    seq->rescaleIntercept = 10000.0;
    auto data = std::make_shared<std::vector<std::byte>>(src->frames[0]->size());
    const auto* in = reinterpret_cast<const std::uint16_t*>(src->frames[0]->data());
    auto* out = reinterpret_cast<std::int16_t*>(data->data());
    for (std::size_t i = 0; i < src->geometry.voxelCount(); ++i) out[i] = std::int16_t(int(in[i]) - 20000);
    seq->frames = {data};
    seq->setEvenPhases();
    fusion::Scene scene = fusion::sceneForVolume(seq);
    expectMatch(scene, 0.0, "int16");
}

TEST_F(RayCastReference, KnownGeometryPutsAMarkerOnItsPixel) {
    // A bright ball at a known world point must land on the pixel the camera projects it to.
    const dvec3 marker(20.0, -5.0, 15.0);
    auto seq = test::sampleOnGrid(test::obliqueGeometry(), 1, [&](const dvec3& p, double) {
        return glm::length(p - marker) < 6.0 ? 1.0 : 0.0;
    });
    fusion::Scene scene = fusion::sceneForVolume(seq);
    scene.volumes[0].transferFunction = fusion::TransferFunction::grayscaleRamp(0.0, 40000.0);
    render::GpuScene gpu;
    gpu.sync(scene);
    render::RayCaster caster;
    const fusion::RgbaImage image = caster.render(scene, fusion::frameAt(scene, 0.0), gpu, Size);
    const dvec4 clip = scene.camera.clipFromView(1.0) * scene.camera.viewFromWorld() * dvec4(marker, 1.0);
    const dvec2 ndc = dvec2(clip) / clip.w;
    const int px = int((ndc.x * 0.5 + 0.5) * Size.x), py = int((1.0 - (ndc.y * 0.5 + 0.5)) * Size.y);
    ASSERT_TRUE(px >= 0 && px < Size.x && py >= 0 && py < Size.y);
    EXPECT_GT(image.at(px, py)[0], 100) << "marker pixel (" << px << "," << py << ") is dark";
    EXPECT_LT(image.at((px + Size.x / 2) % Size.x, (py + Size.y / 2) % Size.y)[0], 10) << "far pixel is bright";
}
