// MIP and MinIP: against the CPU reference on the phantom, and on volumes of known values, where
// the projected pixel is the transfer function at the ray's extreme with the layer's own opacity
// (the table's step correction undone), whatever the step.
#include "support/GlFixture.h"
#include "support/PhantomScene.h"
#include "support/ReferenceMatch.h"
#include "support/SyntheticVolumes.h"

#include "fusion/DefaultScene.h"
#include "fusion/Phantom.h"

using namespace phasecast;

namespace {

const ivec2 Size{112, 112};
const dvec3 Centre(2.0, -3.0, 1.0);  // obliqueGeometry() is centred here

fusion::Scene phantomScene() {
    return test::phantomScene(56, 1, 1.6);
}

// Opaque grey: colour = value, opacity 1 (so the projected pixel is the value itself).
fusion::TransferFunction opaqueGrey() {
    fusion::TransferFunction tf;
    tf.points = {{0.0, {0.0, 0.0, 0.0, 1.0}}, {40000.0, {1.0, 1.0, 1.0, 1.0}}};
    return tf;
}

int centrePixel(const fusion::Scene& scene, const fusion::RgbaImage& image) {
    const dvec4 clip = scene.camera.clipFromView(double(Size.x) / Size.y) * scene.camera.viewFromWorld() * dvec4(Centre, 1.0);
    const dvec2 ndc = dvec2(clip) / clip.w;
    return image.at(int((ndc.x * 0.5 + 0.5) * Size.x), int((1.0 - (ndc.y * 0.5 + 0.5)) * Size.y))[0];
}

class ProjectionModes : public test::GlTest {};

}  // namespace

TEST_F(ProjectionModes, MaximumIntensityMatchesTheReference) {
    fusion::Scene scene = phantomScene();
    const fusion::RgbaImage composite = test::expectReferenceMatch(scene, 0.0, Size, "composite").gpu;
    scene.render.mode = fusion::RenderMode::MaximumIntensity;
    const fusion::RgbaImage mip = test::expectReferenceMatch(scene, 0.0, Size, "mip").gpu;
    EXPECT_LT(test::compareImages(composite, mip).psnr, 30.0) << "MIP looks like the composited picture";
}

TEST_F(ProjectionModes, MinimumIntensityInACropBoxMatchesTheReference) {
    fusion::Scene scene = phantomScene();
    scene.volumes[0].transferFunction = opaqueGrey();
    scene.cropBox = {dvec3(-45.0, -35.0, -40.0), dvec3(45.0, 35.0, 40.0), true};
    scene.render.mode = fusion::RenderMode::MinimumIntensity;
    test::expectReferenceMatch(scene, 0.0, Size, "minip");
}

TEST_F(ProjectionModes, MipPixelIsTheTransferFunctionAtTheMaximumWhateverTheStep) {
    // A ball of value 0.5 in an empty grid, a grey ramp transfer function: colour 0.5 and
    // opacity 0.5 at the maximum, so the pixel is 0.25 * 255 over black, at any step.
    auto seq = test::sampleOnGrid(test::obliqueGeometry(), 1, [](const dvec3& p, double) {
        return glm::length(p - Centre) < 20.0 ? 0.5 : 0.0;
    });
    fusion::Scene scene = fusion::sceneForVolume(seq);
    scene.volumes[0].transferFunction = fusion::TransferFunction::grayscaleRamp(0.0, 40000.0);
    scene.render.mode = fusion::RenderMode::MaximumIntensity;
    scene.camera.zoom(2.5);
    for (double stepScale : {0.5, 0.2}) {
        scene.render.stepScale = stepScale;
        const test::MatchedPictures m = test::expectReferenceMatch(scene, 0.0, Size, "mip-ball", 40.0);
        EXPECT_NEAR(centrePixel(scene, m.gpu), 0.25 * 255.0, 2.0) << "step scale " << stepScale;
        EXPECT_NEAR(centrePixel(scene, m.reference), 0.25 * 255.0, 1.0) << "step scale " << stepScale;
    }
}

TEST_F(ProjectionModes, MinIpShowsADarkHoleInABrightBlock) {
    auto seq = test::sampleOnGrid(test::obliqueGeometry(), 1, [](const dvec3& p, double) {
        return glm::length(p - Centre) < 20.0 ? 0.25 : 1.0;
    });
    fusion::Scene scene = fusion::sceneForVolume(seq);
    scene.volumes[0].transferFunction = opaqueGrey();
    scene.render.mode = fusion::RenderMode::MinimumIntensity;
    const test::MatchedPictures m = test::expectReferenceMatch(scene, 0.0, Size, "minip-hole");
    EXPECT_NEAR(centrePixel(scene, m.gpu), 0.25 * 255.0, 2.0);
    EXPECT_GT(test::coveredFraction(m.gpu, 3 * 200), 0.05) << "the block around the hole is not white";
}
