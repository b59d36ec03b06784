// Per-layer clipping: the MR cut open along an ultrasound plane while the plane stays whole. The
// plane's pixels are exactly those of the plane drawn alone, while a scene-wide clip at the same
// place would have cut the plane away; the MR's own crop box and clip planes match the reference.
#include "support/GlFixture.h"
#include "support/PhantomScene.h"
#include "support/ReferenceMatch.h"
#include "support/SyntheticVolumes.h"

#include "fusion/DefaultScene.h"
#include "fusion/Phantom.h"

using namespace phasecast;

namespace {

const ivec2 Size{112, 96};
const dvec3 Blue(0.0, 0.0, 1.0);

fusion::Scene fusedScene() {
    fusion::Scene scene = test::phantomScene(48, 1, 1.6);
    scene.render.background = Blue;
    // An opaque plane through the heart, facing the default anterior camera (which looks along +y).
    fusion::PlaneLayer plane;
    plane.name = "US";
    plane.images = test::makePlane(dvec3(0.0, 0.0, 0.0), dvec3(1, 0, 0), dvec3(0, 0, -1), 100.0, 64, 1);
    plane.sector = fusion::SectorMode::All;
    plane.opacity = 1.0;
    scene.planes.push_back(plane);
    return scene;
}

// Cuts away what lies in front of the plane (y < 0): the posterior half stays.
fusion::ClipPlane behindThePlane(double offsetMm = 0.0) { return {dvec3(0.0, offsetMm, 0.0), dvec3(0.0, 1.0, 0.0), true}; }

bool isBackground(const fusion::RgbaImage& image, int x, int y) {
    const std::uint8_t* p = image.at(x, y);
    return p[0] == 0 && p[1] == 0 && p[2] == 255;
}

class LayerClipping : public test::GlTest {};

}  // namespace

TEST_F(LayerClipping, MrCutOpenAlongThePlaneKeepsThePlaneWhole) {
    fusion::Scene scene = fusedScene();
    const fusion::RgbaImage whole = test::expectReferenceMatch(scene, 0.0, Size, "uncut").gpu;

    fusion::Scene planeAlone = scene;
    planeAlone.volumes[0].visible = false;
    const fusion::RgbaImage plane = test::expectReferenceMatch(planeAlone, 0.0, Size, "plane-alone").gpu;

    scene.volumes[0].clipping.planes.push_back(behindThePlane());
    const fusion::RgbaImage cut = test::expectReferenceMatch(scene, 0.0, Size, "mr-cut").gpu;

    std::size_t planePixels = 0, hiddenInWhole = 0, differ = 0;
    for (int y = 0; y < Size.y; ++y)
        for (int x = 0; x < Size.x; ++x) {
            if (isBackground(plane, x, y)) continue;
            ++planePixels;
            for (int c = 0; c < 3; ++c) differ += std::abs(int(cut.at(x, y)[c]) - int(plane.at(x, y)[c])) > 1;
            hiddenInWhole += std::abs(int(whole.at(x, y)[0]) - int(plane.at(x, y)[0])) > 8;
        }
    ASSERT_GT(planePixels, std::size_t(Size.x * Size.y / 6));
    EXPECT_EQ(differ, 0u) << "the cut MR covers part of the plane";
    EXPECT_GT(hiddenInWhole, planePixels / 2) << "uncut, the MR should hide most of the plane";
    EXPECT_LT(test::compareImages(whole, cut).psnr, 25.0) << "the MR was not cut";

    // The same cut for every layer removes the plane too (a scene-wide clip 1 mm behind it).
    fusion::Scene global = fusedScene();
    global.clipPlanes.push_back(behindThePlane(1.0));
    const fusion::RgbaImage globallyCut = test::expectReferenceMatch(global, 0.0, Size, "global-cut").gpu;
    std::size_t planeShown = 0;
    for (int y = 0; y < Size.y; ++y)
        for (int x = 0; x < Size.x; ++x)
            planeShown += !isBackground(plane, x, y) && globallyCut.at(x, y)[0] == plane.at(x, y)[0] &&
                          globallyCut.at(x, y)[2] == plane.at(x, y)[2];
    EXPECT_LT(planeShown, planePixels / 10);
}

TEST_F(LayerClipping, LayerCropBoxAndPlanesMatchTheReference) {
    fusion::Scene scene = fusedScene();
    scene.planes[0].opacity = 0.6;
    scene.volumes[0].clipping.cropBox = {dvec3(-50.0, -10.0, -30.0), dvec3(40.0, 60.0, 45.0), true};
    scene.volumes[0].clipping.planes.push_back({dvec3(5.0, 0.0, 0.0), glm::normalize(dvec3(-1.0, 0.3, 0.1)), true});
    // The plane's own crop keeps its upper half; the scene's clip applies on top.
    scene.planes[0].clipping.cropBox = {dvec3(-1e3, -1e3, -5.0), dvec3(1e3, 1e3, 1e3), true};
    scene.clipPlanes.push_back({dvec3(0.0, 0.0, -30.0), dvec3(0.0, 0.0, 1.0), true});
    test::expectReferenceMatch(scene, 0.0, Size, "layer-crop");
}
