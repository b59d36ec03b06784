// The fused ray march against the CPU reference: translucent planes in front of, inside and
// behind a volume (each composited at its exact depth), two overlapping volumes in both overlap
// modes, a clipped fusion view, temporal blending, colour planes. Each >= 40 dB, and the
// configurations must differ from each other where they should (a plane's depth shows).
#include "support/GlFixture.h"
#include "support/PhantomScene.h"
#include "support/ImageCompare.h"
#include "support/SyntheticVolumes.h"

#include "fusion/DefaultScene.h"
#include "fusion/Phantom.h"
#include "fusion/PlaneTexels.h"
#include "fusion/SceneFrame.h"
#include "render/GpuScene.h"
#include "render/RayCaster.h"
#include "render/reference/CpuRayCaster.h"

using namespace phasecast;

namespace {

constexpr double MinPsnr = 40.0;  // as in RayCastReferenceTest: ~2.5 grey levels RMS
const ivec2 Size{112, 96};

class FusionReference : public test::GlTest {
protected:
    static fusion::Scene baseScene(int phases = 1) {
        return test::phantomScene(48, phases, 1.6);
    }
    // A plane facing the camera (the default anterior camera looks along +y), at depth y.
    static fusion::PlaneLayer facingPlane(double y, int frames = 1, bool colour = false) {
        fusion::PlaneLayer p;
        p.name = "US";
        p.images = test::makePlane(dvec3(0.0, y, 0.0), dvec3(1, 0, 0), dvec3(0, 0, -1), 110.0, 64, frames, colour);
        p.opacity = 0.6;
        return p;
    }
    fusion::RgbaImage expectMatch(const fusion::Scene& scene, double phase, const std::string& name) {
        render::GpuScene gpu;
        gpu.sync(scene);
        render::RayCaster caster;
        const fusion::SceneFrame frame = fusion::frameAt(scene, phase);
        const fusion::RgbaImage g = caster.render(scene, frame, gpu, Size);
        const fusion::RgbaImage c = render::reference::renderReference(scene, frame, Size);
        const auto d = test::compareImages(g, c);
        std::printf("[ PSNR     ] %s: %.1f dB (max diff %d)\n", name.c_str(), d.psnr, d.maxDifference);
        EXPECT_GT(test::coveredFraction(c), 0.05) << name;
        EXPECT_GE(d.psnr, MinPsnr) << name << ": pictures in " << test::writeFailureImages(name, g, c);
        EXPECT_LE(d.maxDifference, test::MaxReferenceDifference) << name << ": pictures in " << test::writeFailureImages(name, g, c);
        return g;
    }
};

}  // namespace

TEST_F(FusionReference, TranslucentPlaneInFrontInsideAndBehind) {
    std::vector<fusion::RgbaImage> pictures;
    for (double y : {-70.0, 0.0, 70.0}) {  // anterior of the heart, through it, posterior
        fusion::Scene scene = baseScene();
        scene.planes.push_back(facingPlane(y));
        pictures.push_back(expectMatch(scene, 0.0, "plane-y" + std::to_string(int(y))));
    }
    // In front the plane veils the heart; behind, the heart hides part of the plane; inside
    // the heart's front half lies over the plane: three different pictures.
    EXPECT_LT(test::compareImages(pictures[0], pictures[1]).psnr, 30.0);
    EXPECT_LT(test::compareImages(pictures[1], pictures[2]).psnr, 30.0);
    EXPECT_LT(test::compareImages(pictures[0], pictures[2]).psnr, 30.0);
}

TEST_F(FusionReference, ObliquePlaneAndColourPlane) {
    fusion::Scene scene = baseScene();
    fusion::PlaneLayer p;
    p.images = test::makePlane(dvec3(5, 0, 5), glm::normalize(dvec3(1, 0.4, 0.2)), glm::normalize(dvec3(0, 0.3, -1)), 100, 80, 1);
    p.opacity = 0.7;
    scene.planes.push_back(p);
    scene.planes.push_back(facingPlane(30.0, 1, true));
    scene.planes.back().opacity = 0.5;
    expectMatch(scene, 0.0, "oblique-colour");
}

TEST_F(FusionReference, TwoOverlappingVolumesBothModes) {
    fusion::Scene scene = baseScene();
    // A second, coarser volume of the same anatomy, shifted and tilted, with its own function.
    fusion::VolumeGeometry g = test::obliqueGeometry();
    auto us = test::sampleOnGrid(g, 1, [](const dvec3& p, double phi) { return fusion::phantomIntensity(p + dvec3(6, 0, 0), phi); });
    fusion::VolumeLayer layer;
    layer.sequence = us;
    layer.transferFunction = fusion::TransferFunction::ultrasound(0.0, 40000.0);
    layer.transferFunction.unitDistanceMm = 2.0;
    scene.volumes.push_back(layer);
    const auto composite = expectMatch(scene, 0.0, "overlap-composite");
    scene.render.overlap = fusion::OverlapMode::MaxOpacity;
    const auto maxOpacity = expectMatch(scene, 0.0, "overlap-max");
    EXPECT_LT(test::compareImages(composite, maxOpacity).psnr, 45.0) << "the overlap modes should differ";
}

TEST_F(FusionReference, ClippedFusionView) {
    fusion::Scene scene = baseScene();
    scene.planes.push_back(facingPlane(10.0));
    scene.planes.push_back(facingPlane(-30.0));
    scene.clipPlanes.push_back({dvec3(0, -5, 0), dvec3(0, 1, 0), true});  // cuts away the front plane too
    scene.cropBox = {dvec3(-70, -70, -50), dvec3(70, 70, 60), true};
    expectMatch(scene, 0.0, "clipped-fusion");
}

TEST_F(FusionReference, TemporalBlendingOfVolumesAndPlanes) {
    fusion::Scene scene = baseScene(4);
    scene.volumes[0].interpolateTime = true;
    scene.planes.push_back(facingPlane(0.0, 5));
    scene.planes.back().interpolateTime = true;
    const fusion::SceneFrame f = fusion::frameAt(scene, 0.3);
    ASSERT_GT(f.volumes[0].frames.weight, 0.1);
    ASSERT_GT(f.planes[0].frames.weight, 0.1);
    expectMatch(scene, 0.3, "temporal-blend");
}

TEST_F(FusionReference, ExplicitFanSectorMakesTheRestOfThePlaneTransparent) {
    // A frame with no zeros (a scan exported with its surround filled): the fan comes from the
    // explicit sector geometry, not from the pixels.
    fusion::Scene scene = baseScene();
    fusion::PlaneLayer p = facingPlane(-60.0);
    auto filled = std::make_shared<fusion::VolumeSequence>(*p.images);
    auto data = std::make_shared<std::vector<std::byte>>(*filled->frames[0]);
    for (auto& b : *data) b = std::byte(std::max<int>(int(b), 60));
    filled->frames = {data};
    p.images = filled;
    p.sector = fusion::SectorMode::Fan;
    p.fan.halfAngleDegrees = 30.0;
    p.fan.nearMm = 10.0;
    p.fan.farMm = 90.0;
    const fusion::PlaneTexels texels = fusion::planeTexels(*p.images, 0, p.sector, p.fan);
    const int w = p.images->geometry.dims.x;
    EXPECT_TRUE(texels.inSector(w / 2, 40)) << "on the beam axis, 40 px deep";
    EXPECT_FALSE(texels.inSector(2, 10)) << "top-left corner, outside the fan";
    EXPECT_FALSE(texels.inSector(w / 2, 2)) << "nearer than nearMm";
    scene.planes.push_back(p);
    const auto fan = expectMatch(scene, 0.0, "fan-sector");
    scene.planes.back().sector = fusion::SectorMode::All;
    const auto rectangle = expectMatch(scene, 0.0, "no-sector");
    EXPECT_LT(test::compareImages(fan, rectangle).psnr, 30.0) << "the fan geometry did not shape the plane";
}

TEST_F(FusionReference, SixteenBitPlaneKeepsDetailBelowAnEightBitStep) {
    // A uint16 plane over the full 0..65535 range whose detail is a checkerboard of 60 levels
    // (a quarter of one 8-bit step): windowed onto that detail, it must show black and white
    // squares, which an 8-bit texture would have flattened into one grey.
    fusion::Scene scene = baseScene();
    scene.volumes[0].visible = false;
    fusion::PlaneLayer p = facingPlane(-60.0);
    auto seq = std::make_shared<fusion::VolumeSequence>(*p.images);
    seq->scalarType = fusion::ScalarType::UInt16;
    const int w = seq->geometry.dims.x, h = seq->geometry.dims.y;
    auto data = std::make_shared<std::vector<std::byte>>(std::size_t(w) * h * 2);
    auto* v = reinterpret_cast<std::uint16_t*>(data->data());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) v[std::size_t(y) * w + x] = std::uint16_t(30000 + (((x / 8) + (y / 8)) % 2) * 60);
    v[0] = 0;
    v[1] = 65535;  // the value range spans the whole 16 bits
    seq->frames = {data};
    p.images = seq;
    p.sector = fusion::SectorMode::All;
    p.opacity = 1.0;
    p.window = 60.0;
    p.level = 30030.0;
    scene.planes.push_back(p);
    const fusion::RgbaImage image = expectMatch(scene, 0.0, "plane-16-bit");
    int dark = 0, bright = 0;
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
        dark += image.pixels[i] < 40;
        bright += image.pixels[i] > 215;
    }
    EXPECT_GT(dark, int(image.pixels.size() / 4 / 10)) << "no black squares: the detail was quantized away";
    EXPECT_GT(bright, int(image.pixels.size() / 4 / 10)) << "no white squares: the detail was quantized away";
}
