// The layout renderer: every pixel of a layout is a gap's (the gap colour) or one view's, and
// each view's pixels are those the view draws alone into a target of its rectangle's size; the
// 3D view's differ only where the cursor's marker is drawn over it, after every view. A view of
// a hidden plane is one flat colour. (The gaps and empty views are compute fills, not clears:
// docs/PERFORMANCE.md.)
#include "support/GlFixture.h"
#include "support/PhantomScene.h"

#include "fusion/DefaultScene.h"
#include "fusion/Layout.h"
#include "fusion/Phantom.h"
#include "fusion/PhantomUltrasound.h"
#include "fusion/SceneFrame.h"
#include "fusion/Workspace.h"
#include "render/GpuScene.h"
#include "render/LayoutRenderer.h"

#include <cstring>

using namespace phasecast;

namespace {

class LayoutRendering : public test::GlTest {};

const ivec2 Size{301, 200};  // odd: the gaps are not symmetric

bool pixelIs(const fusion::RgbaImage& image, int x, int y, const std::uint8_t (&rgba)[4]) {
    return std::memcmp(image.at(x, y), rgba, 4) == 0;
}

// Pixels of the view rectangle `r` (GL origin, y up) in `layout` that differ from `alone`.
int differingPixels(const fusion::RgbaImage& layout, const fusion::PixelRect& r, const fusion::RgbaImage& alone) {
    int differ = 0;
    const int top = layout.height - (r.origin.y + r.size.y);
    for (int y = 0; y < r.size.y; ++y)
        for (int x = 0; x < r.size.x; ++x)
            if (std::memcmp(layout.at(r.origin.x + x, top + y), alone.at(x, y), 4) != 0) ++differ;
    return differ;
}

}  // namespace

TEST_F(LayoutRendering, GapsAreFilledAndEveryViewIsItsOwnPicture) {
    fusion::Scene scene = test::phantomScene(48, 2);
    scene.workspace.layout = fusion::LayoutKind::TwoByTwo;
    render::GpuScene gpu;
    gpu.sync(scene);
    render::LayoutRenderer renderer;
    const fusion::SceneFrame frame = fusion::frameAt(scene, 0.0);
    const fusion::RgbaImage picture = renderer.render(scene, frame, gpu, Size);

    const std::vector<fusion::PixelRect> cells = fusion::layoutRects(scene.workspace.layout, Size);
    const std::uint8_t gap[4] = {48, 48, 52, 255};
    long gapPixels = 0;
    for (const fusion::PixelRect& g : fusion::uncoveredRects(cells, Size))
        for (int y = 0; y < g.size.y; ++y)
            for (int x = 0; x < g.size.x; ++x, ++gapPixels)
                ASSERT_TRUE(pixelIs(picture, g.origin.x + x, Size.y - 1 - (g.origin.y + y), gap))
                    << "gap pixel " << g.origin.x + x << "," << g.origin.y + y;
    EXPECT_EQ(gapPixels, long(Size.x) * Size.y - [&] {
        long views = 0;
        for (const auto& c : cells) views += long(c.size.x) * c.size.y;
        return views;
    }());

    const std::vector<fusion::ViewState> views = fusion::slotViews(scene.workspace, scene.planes.size());
    ASSERT_EQ(views.size(), cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const fusion::RgbaImage alone = renderer.renderSingle(scene, frame, gpu, views[i], cells[i].size);
        const int differ = differingPixels(picture, cells[i], alone);
        const long area = long(cells[i].size.x) * cells[i].size.y;
        if (views[i].spec.isSlice()) {
            EXPECT_EQ(differ, 0) << views[i].spec.name();
        } else {
            // The cursor's marker over the 3D view: a few strokes, drawn after the slice views.
            EXPECT_GT(differ, 10) << "the 3D view must carry the cursor's marker";
            EXPECT_LT(differ, area / 20) << "only the marker differs from the 3D view alone";
        }
    }
}

TEST_F(LayoutRendering, AHiddenPlanesViewIsEmpty) {
    fusion::Scene scene = test::phantomScene(48, 2);
    scene.planes.push_back(fusion::phantomPlaneLayer(
        "apical 4-chamber", fusion::simulatePhantomView(fusion::phantomApicalFourChamber(0.6, 64), 2, fusion::SpeckleOptions{})));
    scene.planes.back().visible = false;
    scene.workspace.layout = fusion::LayoutKind::PlaneCheck;
    render::GpuScene gpu;
    gpu.sync(scene);
    render::LayoutRenderer renderer;
    const fusion::RgbaImage picture = renderer.render(scene, fusion::frameAt(scene, 0.0), gpu, Size);
    const std::vector<fusion::ViewState> views = fusion::slotViews(scene.workspace, scene.planes.size());
    ASSERT_EQ(views.at(1).spec.kind, fusion::ViewKind::Plane);
    const fusion::PixelRect r = fusion::layoutRects(scene.workspace.layout, Size)[1];
    const std::uint8_t empty[4] = {16, 16, 20, 255};
    for (int y = 0; y < r.size.y; ++y)
        for (int x = 0; x < r.size.x; ++x)
            ASSERT_TRUE(pixelIs(picture, r.origin.x + x, Size.y - 1 - (r.origin.y + y), empty)) << x << "," << y;
}
