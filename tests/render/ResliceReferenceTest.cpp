// The slice and plane views' GPU pass against the CPU reference: every slice view kind on an
// oblique, anisotropic volume within 1 grey level; each overlay mode with a second, oblique
// volume; the plane view with temporal blending; crosshair and intersection lines on their
// computed pixels; and views drawn by binding the resident phases, never uploading.
#include "support/GlFixture.h"
#include "support/ImageCompare.h"
#include "support/SyntheticVolumes.h"

#include "fusion/Phantom.h"
#include "fusion/SliceDrawing.h"
#include "render/Bindings.h"
#include "render/GpuScene.h"
#include "render/ShaderPreprocessor.h"
#include "render/ReslicePass.h"
#include "render/reference/CpuReslice.h"

using namespace phasecast;
using fusion::ViewKind;

namespace {

const ivec2 Size{96, 80};

fusion::Scene obliqueScene(int frames = 2) {
    fusion::Scene scene;
    fusion::VolumeLayer mr;
    mr.name = "MR";
    mr.sequence = test::sampleOnGrid(test::obliqueGeometry(), frames, fusion::phantomIntensity);
    scene.volumes.push_back(mr);
    scene.workspace.crosshair = false;
    scene.workspace.intersectionLines = false;
    // A window narrower than the data (a real reading window), so that clamping shows too.
    fusion::editVolumeStyle(scene.workspace, 0).window = 30000.0;
    fusion::editVolumeStyle(scene.workspace, 0).level = 17000.0;
    scene.workspace.cursor = fusion::WorldCursor{{4.0, -6.0, 3.0}};
    return scene;
}

fusion::ViewState view(ViewKind kind, int plane = 0) {
    fusion::ViewState v;
    v.spec = {kind, plane};
    return v;
}

class ResliceReference : public test::GlTest {
protected:
    // Draws `v` on the GPU into a target larger than the view (at an offset, as layouts do) and
    // on the CPU; returns the GPU picture of the view and checks the difference.
    fusion::RgbaImage expectMatch(const fusion::Scene& scene, double phase, const fusion::ViewState& v,
                                  const std::string& name, int maxDifference = 1) {
        render::GpuScene gpu;
        gpu.sync(scene);
        const fusion::SceneFrame frame = fusion::frameAt(scene, phase);
        const fusion::SliceDrawing drawing = fusion::describeSlice(scene, frame, v, Size);
        render::gl::Framebuffer target(Size.x + 20, Size.y + 10);
        render::ReslicePass pass;
        pass.draw(scene, frame, gpu, drawing, target, {{13, 7}, Size});
        const fusion::RgbaImage whole = target.read();
        fusion::RgbaImage g(Size.x, Size.y);
        // Rows top-down: the view's top row is row (target height - 7 - Size.y).
        const int top = target.height() - 7 - Size.y;
        for (int y = 0; y < Size.y; ++y)
            for (int x = 0; x < Size.x; ++x) std::copy_n(whole.at(13 + x, top + y), 4, g.at(x, y));
        const fusion::RgbaImage c = render::reference::resliceReference(scene, frame, drawing);
        const auto d = test::compareImages(g, c);
        std::printf("[ RESLICE  ] %s: max diff %d, mean %.3f\n", name.c_str(), d.maxDifference, d.meanDifference);
        if (std::getenv("PHASECAST_DUMP")) test::writeFailureImages("dbg-" + name, g, c);
        EXPECT_GT(test::coveredFraction(c), 0.15) << name << ": the reference shows almost nothing";
        EXPECT_LE(d.maxDifference, maxDifference) << name << ": pictures in " << test::writeFailureImages(name, g, c);
        return g;
    }
};

}  // namespace

TEST_F(ResliceReference, EverySliceKindOnAnObliqueAnisotropicVolumeWithinOneGreyLevel) {
    fusion::Scene scene = obliqueScene();
    std::vector<fusion::RgbaImage> pictures;
    for (ViewKind k : {ViewKind::Axial, ViewKind::Coronal, ViewKind::Sagittal, ViewKind::Oblique, ViewKind::Acquired})
        pictures.push_back(expectMatch(scene, 0.0, view(k), fusion::ViewSpec{k, 0}.name()));
    // The views are different sections, not one picture five times.
    for (std::size_t i = 1; i < pictures.size(); ++i)
        EXPECT_GT(test::compareImages(pictures[0], pictures[i]).meanDifference, 3.0) << i;
    // Zoomed and panned; and the next phase through temporal blending between the two frames.
    fusion::ViewState zoomed = view(ViewKind::Coronal);
    zoomed.zoom = 2.5;
    zoomed.panMm = {12.0, -7.0};
    expectMatch(scene, 0.0, zoomed, "coronal-zoomed");
    scene.volumes[0].interpolateTime = true;
    expectMatch(scene, 0.3, view(ViewKind::Sagittal), "sagittal-blended");
}

TEST_F(ResliceReference, OverlayModesWithASecondObliqueVolume) {
    fusion::Scene scene = obliqueScene(1);
    fusion::VolumeGeometry g = test::obliqueGeometry();
    g.dims = {30, 30, 30};
    g.spacing = {1.9, 1.9, 1.9};
    g.direction = dmat3(glm::rotate(dmat4(1.0), glm::radians(-40.0), glm::normalize(dvec3(1.0, 0.2, -0.3))));
    g.origin = dvec3(4.0, -6.0, 3.0) - g.direction * (dvec3(g.dims - 1) * g.spacing * 0.5);  // centred on the cursor
    fusion::VolumeLayer us;
    us.name = "3D US";
    us.sequence = test::sampleOnGrid(g, 1, [](const dvec3& p, double) { return 0.5 + 0.5 * std::sin(p.x * 0.15) * std::cos(p.z * 0.12); });
    scene.volumes.push_back(us);
    fusion::LayerSliceStyle& s = fusion::editVolumeStyle(scene.workspace, 1);
    s.window = 40000.0;
    s.level = 20000.0;
    std::vector<fusion::RgbaImage> pictures;
    for (fusion::OverlayMode m : {fusion::OverlayMode::Blend, fusion::OverlayMode::Checkerboard, fusion::OverlayMode::ColourFusion,
                                  fusion::OverlayMode::Edges, fusion::OverlayMode::Swipe, fusion::OverlayMode::Flicker}) {
        s.mode = m;
        s.checkerMm = 7.0;
        s.swipe = 0.55;
        // Edge strength is 4x a difference of two windowed samples, each within half a grey
        // level of the reference: up to 4 grey levels of edge colour.
        const int tolerance = m == fusion::OverlayMode::Edges ? 4 : 1;
        pictures.push_back(expectMatch(scene, 0.0, view(ViewKind::Coronal), std::string("coronal-") + fusion::overlayModeName(m), tolerance));
    }
    // Each mode shows something else (flicker at t = 0 shows the overlay, as blend at full
    // opacity would; it differs from blend at 0.5).
    for (std::size_t i = 0; i < pictures.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            EXPECT_GT(test::compareImages(pictures[i], pictures[j]).meanDifference, 0.5) << i << " vs " << j;
    // Flicker's other half period shows the MR alone.
    s.mode = fusion::OverlayMode::Flicker;
    s.flickerHz = 2.0;
    const fusion::SceneFrame frame = fusion::frameAt(scene, 0.0);
    const auto hidden = fusion::describeSlice(scene, frame, view(ViewKind::Coronal), Size, 0.3);
    EXPECT_EQ(hidden.volumes[1].modeParameter, 0.0);
}

TEST_F(ResliceReference, PlaneViewWithItsFrameOverTheVolumes) {
    fusion::Scene scene = obliqueScene();
    fusion::PlaneLayer plane;
    plane.name = "US";
    plane.images = test::makePlane(dvec3(3.0, 2.0, -4.0), glm::normalize(dvec3(1, 0.3, 0)), glm::normalize(dvec3(0, 0.2, -1)), 90.0, 64, 2);
    plane.interpolateTime = true;
    scene.planes.push_back(plane);
    fusion::LayerSliceStyle& s = fusion::editPlaneStyle(scene.workspace, 0);
    for (fusion::OverlayMode m : {fusion::OverlayMode::Blend, fusion::OverlayMode::ColourFusion, fusion::OverlayMode::Checkerboard}) {
        s.mode = m;
        // Colour fusion shows the plane through the hot map, whose slope is 3 on each channel,
        // weighted by the gray itself: the GPU's 8-bit bilinear weights on the RGBA8 plane
        // texels (half a grey level) come out as up to 2 grey levels there.
        const int tolerance = m == fusion::OverlayMode::ColourFusion ? 2 : 1;
        expectMatch(scene, 0.25, view(ViewKind::Plane), std::string("plane-") + fusion::overlayModeName(m), tolerance);
    }
}

TEST_F(ResliceReference, CrosshairAndIntersectionLinesOnTheirComputedPixels) {
    fusion::Scene scene = obliqueScene(1);
    scene.workspace.crosshair = true;
    scene.workspace.intersectionLines = true;
    fusion::PlaneLayer plane;
    plane.images = test::makePlane(dvec3(0.0, 0.0, 0.0), dvec3(0, 1, 0), dvec3(0, 0, -1), 80.0, 32, 1);  // x = 0
    scene.planes.push_back(plane);
    render::GpuScene gpu;
    gpu.sync(scene);
    const fusion::SceneFrame frame = fusion::frameAt(scene, 0.0);
    const fusion::SliceDrawing drawing = fusion::describeSlice(scene, frame, view(ViewKind::Axial), Size);
    render::gl::Framebuffer target(Size.x, Size.y);
    render::ReslicePass pass;
    pass.draw(scene, frame, gpu, drawing, target, {{0, 0}, Size});
    const fusion::RgbaImage image = target.read();
    const auto is = [&](int x, int y, const dvec3& c) {
        const std::uint8_t* p = image.at(x, y);
        return std::abs(p[0] - std::lround(c.r * 255)) <= 1 && std::abs(p[1] - std::lround(c.g * 255)) <= 1 &&
               std::abs(p[2] - std::lround(c.b * 255)) <= 1;
    };
    // The plane x = 0 crosses axial along a column; the cursor's x and y give the crosshair.
    const double column = drawing.geometry.pixelAt(dvec3(0.0, 0.0, 3.0)).x;
    const dvec2 cursor = drawing.geometry.pixelAt(scene.workspace.cursor->world);
    const dvec3 lineColour = fusion::planeLineColour(0);
    int onLine = 0;
    for (int y = 0; y < Size.y; ++y) {
        const int x = int(std::floor(column));
        const double planeTop = drawing.geometry.pixelAt(dvec3(0.0, -40.0, 3.0)).y;
        const double planeBottom = drawing.geometry.pixelAt(dvec3(0.0, 40.0, 3.0)).y;
        if (y + 0.5 < planeTop + 1 || y + 0.5 > planeBottom - 1) continue;
        EXPECT_TRUE(is(x, y, lineColour)) << "row " << y << " column " << x;
        EXPECT_FALSE(is(x + 2, y, lineColour)) << "row " << y;
        ++onLine;
    }
    EXPECT_GT(onLine, 20);
    const int crossRow = int(std::floor(cursor.y));
    for (int x = 0; x < Size.x; ++x)
        if (std::abs(x + 0.5 - cursor.x) > 6 && std::abs(x + 0.5 - column) > 2)
            EXPECT_TRUE(is(x, crossRow, fusion::CrosshairColour)) << "crosshair at column " << x;
}

TEST_F(ResliceReference, ViewsBindResidentPhasesWithoutUploading) {
    fusion::Scene scene = obliqueScene(4);
    render::GpuScene gpu;
    gpu.sync(scene);
    const std::size_t uploads = gpu.uploadCount();
    render::gl::Framebuffer target(Size.x, Size.y);
    render::ReslicePass pass;
    fusion::RgbaImage previous;
    for (int k = 0; k < 4; ++k) {
        const fusion::SceneFrame frame = fusion::frameAt(scene, k / 4.0);
        pass.draw(scene, frame, gpu, fusion::describeSlice(scene, frame, view(ViewKind::Axial), Size), target, {{0, 0}, Size});
        const fusion::RgbaImage now = target.read();
        if (k > 0) EXPECT_GT(test::compareImages(now, previous).meanDifference, 0.1) << "phase " << k << " shows the last one";
        previous = now;
    }
    EXPECT_EQ(gpu.uploadCount(), uploads);
}

// Every variant the reslice pass can ask for compiles and links (a shipped shader that fails is
// a test failure): each overlay mode for a volume above the reference and for the plane, with
// and without temporal blending, no volume at all, the most volumes; and the line pass.
TEST_F(ResliceReference, EveryVariantCompiles) {
    std::vector<std::vector<std::string>> variants;
    for (int mode = 0; mode < 6; ++mode)
        for (bool blend : {false, true}) {
            std::vector<std::string> d = {"NUM_VOLUMES 2", "VOLUME_MODES 0," + std::to_string(mode), "PLANE_OVERLAY",
                                          "PLANE_MODE " + std::to_string(mode)};
            if (blend) d.push_back("TEMPORAL_BLEND");
            variants.push_back(d);
        }
    variants.push_back({"NUM_VOLUMES 0", "PLANE_OVERLAY", "PLANE_MODE 3"});
    variants.push_back({"NUM_VOLUMES 0"});
    variants.push_back({"NUM_VOLUMES " + std::to_string(PC_MAX_VOLUMES), "VOLUME_MODES 0,3,1,2"});
    for (const auto& d : variants) {
        try {
            render::gl::Program::buildCompute("reslice.comp", d);
        } catch (const render::ShaderError& e) {
            std::string v;
            for (const auto& s : d) v += s + "; ";
            ADD_FAILURE() << "variant " << v << "\n" << e.what();
        }
    }
    EXPECT_NO_THROW(render::gl::Program::buildCompute("lines.comp", {}));
}
