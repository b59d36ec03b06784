// The review workspace's view model without GL: view names, slice geometry, the linked cursor
// (a click in one view moves the others to the computed world point; scrolling steps one voxel
// or one acquired slice), plane-slice intersection lines on their computed pixels, layouts.
#include "fusion/Layout.h"
#include "fusion/SceneFrame.h"
#include "fusion/Views.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace phasecast;
using namespace phasecast::fusion;

namespace {

std::shared_ptr<VolumeSequence> emptyVolume(const VolumeGeometry& g) {
    auto s = std::make_shared<VolumeSequence>();
    s->geometry = g;
    s->frames.push_back(std::make_shared<std::vector<std::byte>>(g.voxelCount()));
    s->setEvenPhases();
    return s;
}

// Thick-slice cine MR as ACDC has it: 1.5 mm in plane, 10 mm slices, axis-aligned.
Scene thickSliceScene() {
    VolumeGeometry g;
    g.dims = {100, 90, 8};
    g.spacing = {1.5, 1.5, 10.0};
    g.origin = {-70.0, -60.0, -35.0};
    Scene scene;
    VolumeLayer mr;
    mr.sequence = emptyVolume(g);
    scene.volumes.push_back(mr);
    return scene;
}

ViewState viewOf(ViewKind kind) {
    ViewState v;
    v.spec.kind = kind;
    return v;
}

void expectNear(const dvec3& a, const dvec3& b, double tol, const char* what) {
    EXPECT_NEAR(a.x, b.x, tol) << what;
    EXPECT_NEAR(a.y, b.y, tol) << what;
    EXPECT_NEAR(a.z, b.z, tol) << what;
}

}  // namespace

TEST(ViewSpec, NamesParseAndFileNames) {
    for (const char* n : {"3d", "plane:0", "plane:3", "axial", "coronal", "sagittal", "oblique", "acquired"}) {
        const auto v = ViewSpec::parse(n);
        ASSERT_TRUE(v) << n;
        EXPECT_EQ(v->name(), n);
    }
    EXPECT_EQ(ViewSpec::parse("plane:2")->fileName(), "plane-2");
    EXPECT_EQ(*ViewSpec::parse("plane-2"), *ViewSpec::parse("plane:2"));
    EXPECT_FALSE(ViewSpec::parse("plane:"));
    EXPECT_FALSE(ViewSpec::parse("plane:x"));
    EXPECT_FALSE(ViewSpec::parse("Axial"));
    const auto list = parseViewList("3d,plane:0,axial");
    ASSERT_EQ(list.size(), 3u);
    EXPECT_EQ(list[1].kind, ViewKind::Plane);
    EXPECT_THROW(parseViewList("3d,top"), std::invalid_argument);
}

TEST(SliceGeometry, PixelToWorldRoundTripsAndFollowsRadiologicalAxes) {
    const Scene scene = thickSliceScene();
    const SceneFrame frame = frameAt(scene, 0.0);
    const WorldCursor cursor{{3.0, -4.0, 12.0}};
    const SliceGeometry axial = sliceGeometry(scene, frame, viewOf(ViewKind::Axial), cursor, {200, 160});
    // Screen right is patient left (+x), screen down is posterior (+y); the slice holds the cursor.
    const dvec3 a = axial.worldAt({10.5, 20.5}), b = axial.worldAt({11.5, 21.5});
    EXPECT_NEAR(b.x - a.x, axial.mmPerPixel, 1e-9);
    EXPECT_NEAR(b.y - a.y, axial.mmPerPixel, 1e-9);
    EXPECT_NEAR(a.z, 12.0, 1e-9);
    const dvec2 p = axial.pixelAt(a);
    EXPECT_NEAR(p.x, 10.5, 1e-9);
    EXPECT_NEAR(p.y, 20.5, 1e-9);
    // Fitted: the 150 x 135 mm in-plane extent (plus margin) fills the 200 x 160 view.
    EXPECT_NEAR(axial.mmPerPixel, 1.04 * std::max(150.0 / 200, 135.0 / 160), 1e-9);
    const SliceGeometry sagittal = sliceGeometry(scene, frame, viewOf(ViewKind::Sagittal), cursor, {200, 160});
    expectNear(sagittal.normal(), {1, 0, 0}, 1e-12, "sagittal is seen from the patient's left");
    expectNear(axial.normal(), {0, 0, -1}, 1e-12, "axial is seen from the feet");
}

TEST(WorldCursor, AClickInAxialMovesCoronalAndSagittalToTheComputedPoint) {
    const Scene scene = thickSliceScene();
    const SceneFrame frame = frameAt(scene, 0.0);
    WorldCursor cursor = centredCursor(scene);
    const ivec2 size{200, 160};
    const SliceGeometry axial = sliceGeometry(scene, frame, viewOf(ViewKind::Axial), cursor, size);
    const dvec2 click{37.5, 121.25};
    // Computed by hand from the view's centre and scale: x grows to the right, y downwards.
    const dvec3 expected{axial.centre.x + (click.x - 100.0) * axial.mmPerPixel,
                         axial.centre.y + (click.y - 80.0) * axial.mmPerPixel, cursor.world.z};
    cursor = clickCursor(axial, click);
    expectNear(cursor.world, expected, 1e-9, "cursor");

    const SliceGeometry coronal = sliceGeometry(scene, frame, viewOf(ViewKind::Coronal), cursor, size);
    const SliceGeometry sagittal = sliceGeometry(scene, frame, viewOf(ViewKind::Sagittal), cursor, size);
    // Every pixel of coronal lies at y = cursor y, every pixel of sagittal at x = cursor x.
    for (const dvec2 px : {dvec2(0.5, 0.5), dvec2(150.5, 20.5), dvec2(199.5, 159.5)}) {
        EXPECT_NEAR(coronal.worldAt(px).y, expected.y, 1e-9);
        EXPECT_NEAR(sagittal.worldAt(px).x, expected.x, 1e-9);
    }
    // Their crosshairs (the cursor's pixel) are where the point projects.
    const dvec2 onCoronal = coronal.pixelAt(cursor.world);
    EXPECT_NEAR(onCoronal.x, 100.0 + (expected.x - coronal.centre.x) / coronal.mmPerPixel, 1e-9);
    EXPECT_NEAR(onCoronal.y, 80.0 - (expected.z - coronal.centre.z) / coronal.mmPerPixel, 1e-9);
    expectNear(coronal.worldAt(onCoronal), expected, 1e-9, "coronal crosshair");
    expectNear(sagittal.worldAt(sagittal.pixelAt(cursor.world)), expected, 1e-9, "sagittal crosshair");
    // The views stay put: the picture centre does not jump to the click.
    EXPECT_NEAR(coronal.centre.x, axial.centre.x, 1e-9);
}

TEST(WorldCursor, ScrollingStepsOneVoxelOrOneAcquiredSlice) {
    const Scene scene = thickSliceScene();
    const SceneFrame frame = frameAt(scene, 0.0);
    const WorldCursor cursor{{0.0, 0.0, 1.0}};
    const ViewState axialView = viewOf(ViewKind::Axial);
    const SliceGeometry axial = sliceGeometry(scene, frame, axialView, cursor, {64, 64});
    // Along z the grid's voxel is 10 mm; axial's normal points to the feet.
    EXPECT_NEAR(scrollCursor(scene, frame, axialView, axial, cursor, 1).world.z, 1.0 - 10.0, 1e-9);
    const ViewState coronalView = viewOf(ViewKind::Coronal);
    const SliceGeometry coronal = sliceGeometry(scene, frame, coronalView, cursor, {64, 64});
    EXPECT_NEAR(scrollCursor(scene, frame, coronalView, coronal, cursor, 2).world.y, -3.0, 1e-9);

    // Acquired: the cursor lands on slice centres, one slice per step, clamped to the stack.
    const ViewState acquiredView = viewOf(ViewKind::Acquired);
    EXPECT_EQ(acquiredSlice(scene, frame, cursor), 4);  // z = 1 is nearest slice 4 (z = 5)
    const SliceGeometry acquired = sliceGeometry(scene, frame, acquiredView, cursor, {64, 64});
    EXPECT_NEAR(acquired.distance({0.0, 0.0, 5.0}), 0.0, 1e-9) << "the view shows slice 4's centre";
    const WorldCursor next = scrollCursor(scene, frame, acquiredView, acquired, cursor, -1);
    const int nextSlice = acquiredSlice(scene, frame, next);
    EXPECT_EQ(std::abs(nextSlice - 4), 1);
    EXPECT_NEAR(next.world.z, -35.0 + 10.0 * nextSlice, 1e-9);
    EXPECT_EQ(acquiredSlice(scene, frame, scrollCursor(scene, frame, acquiredView, acquired, cursor, 100)) % 7, 0);
}

TEST(WorldCursor, ObliqueGridStepsByItsSpacingAlongTheNormal) {
    Scene scene = thickSliceScene();
    VolumeGeometry g = scene.volumes[0].sequence->geometry;
    g.direction = dmat3(glm::rotate(dmat4(1.0), glm::radians(30.0), dvec3(1, 0, 0)));
    scene.volumes[0].sequence = emptyVolume(g);
    const SceneFrame frame = frameAt(scene, 0.0);
    const ViewState view = viewOf(ViewKind::Axial);
    const WorldCursor c{{0, 0, 0}};
    const SliceGeometry axial = sliceGeometry(scene, frame, view, c, {64, 64});
    // Along z: the j axis (1.5 mm, sin 30 = 0.5 along z) needs 3 mm; the k axis needs 10/cos 30.
    EXPECT_NEAR(glm::length(scrollCursor(scene, frame, view, axial, c, 1).world), 3.0, 1e-9);
}

TEST(PlaneIntersection, LinesLandOnTheComputedPixels) {
    Scene scene = thickSliceScene();
    // A 60 x 40 mm ultrasound frame in the plane x = 12 (a sagittal plane): u along +y, v along
    // -z (image rows going down), centred at (12, 5, 0).
    auto images = std::make_shared<VolumeSequence>();
    images->geometry.dims = {60, 40, 1};
    images->geometry.spacing = {1.0, 1.0, 1.0};
    images->geometry.direction = dmat3(dvec3(0, 1, 0), dvec3(0, 0, -1), dvec3(-1, 0, 0));
    images->geometry.origin = dvec3(12.0, 5.0 - 29.5, 19.5);
    images->frames.push_back(std::make_shared<std::vector<std::byte>>(60 * 40));
    images->setEvenPhases();
    PlaneLayer plane;
    plane.images = images;
    scene.planes.push_back(plane);
    const SceneFrame frame = frameAt(scene, 0.0);
    const WorldCursor cursor{{0.0, 0.0, 7.0}};
    const SliceGeometry axial = sliceGeometry(scene, frame, viewOf(ViewKind::Axial), cursor, {200, 160});
    const auto line = planeIntersection(frame, 0, axial);
    ASSERT_TRUE(line);
    // A vertical line at x = 12 mm, from y = -25 to y = 35 mm (the frame's edges).
    const double column = 100.0 + (12.0 - axial.centre.x) / axial.mmPerPixel;
    EXPECT_NEAR(line->a.x, column, 1e-9);
    EXPECT_NEAR(line->b.x, column, 1e-9);
    const double top = 80.0 + (-25.0 - axial.centre.y) / axial.mmPerPixel;
    const double bottom = 80.0 + (35.0 - axial.centre.y) / axial.mmPerPixel;
    EXPECT_NEAR(std::min(line->a.y, line->b.y), top, 1e-9);
    EXPECT_NEAR(std::max(line->a.y, line->b.y), bottom, 1e-9);
    // Coronal at y = 0 cuts it along z from -20.5 + ... : a vertical line at x = 12 there too.
    const SliceGeometry coronal = sliceGeometry(scene, frame, viewOf(ViewKind::Coronal), cursor, {200, 160});
    const auto c = planeIntersection(frame, 0, coronal);
    ASSERT_TRUE(c);
    EXPECT_NEAR(std::min(c->a.y, c->b.y), 80.0 - (20.0 - coronal.centre.z) / coronal.mmPerPixel, 1e-9);
    EXPECT_NEAR(std::max(c->a.y, c->b.y), 80.0 - (-20.0 - coronal.centre.z) / coronal.mmPerPixel, 1e-9);
    // A parallel slice (sagittal at x = 0) does not cross it; the cursor above the frame's top
    // edge in axial does not either.
    EXPECT_FALSE(planeIntersection(frame, 0, sliceGeometry(scene, frame, viewOf(ViewKind::Sagittal), cursor, {64, 64})));
    EXPECT_FALSE(planeIntersection(frame, 0, sliceGeometry(scene, frame, viewOf(ViewKind::Axial), WorldCursor{{0, 0, 30}}, {64, 64})));
}

TEST(PlaneView, ShowsThePlaneFrameFitted) {
    Scene scene = thickSliceScene();
    auto images = std::make_shared<VolumeSequence>();
    images->geometry.dims = {80, 40, 1};
    images->geometry.spacing = {0.5, 0.5, 1.0};
    images->geometry.origin = {1.0, 2.0, 3.0};
    images->frames.push_back(std::make_shared<std::vector<std::byte>>(80 * 40));
    images->setEvenPhases();
    PlaneLayer plane;
    plane.images = images;
    scene.planes.push_back(plane);
    const SceneFrame frame = frameAt(scene, 0.0);
    ViewState v = viewOf(ViewKind::Plane);
    const SliceGeometry g = sliceGeometry(scene, frame, v, {}, {160, 100});
    // The 40 x 20 mm frame fits the 160 x 100 view at 0.25 mm per pixel; pixel (0, 0) of the
    // frame sits at the view's top-left corner region, rows going down.
    EXPECT_NEAR(g.mmPerPixel, 0.25, 1e-12);
    const dvec2 p = g.pixelAt(images->geometry.origin);
    EXPECT_NEAR(p.x, 1.0, 1e-9);             // half a frame pixel (0.25 mm) = 1 view pixel
    EXPECT_NEAR(p.y, 10.0 + 1.0, 1e-9);      // the frame is 80 view pixels high of 100
    v.spec.plane = 1;
    EXPECT_THROW(sliceGeometry(scene, frame, v, {}, {16, 16}), std::invalid_argument);
}

TEST(Layout, RectanglesTileTheTargetAndSlotsAreFound) {
    const ivec2 target{301, 200};
    for (LayoutKind k : {LayoutKind::Single, LayoutKind::OneByTwo, LayoutKind::TwoByTwo, LayoutKind::OnePlusThree,
                         LayoutKind::PlaneCheck}) {
        const std::vector<PixelRect> rects = layoutRects(k, target);
        ASSERT_EQ(rects.size(), layoutSlots(k)) << layoutName(k);
        EXPECT_EQ(parseLayout(layoutName(k)), k);
        long area = 0;
        for (std::size_t i = 0; i < rects.size(); ++i) {
            const PixelRect& r = rects[i];
            EXPECT_GE(r.origin.x, 0);
            EXPECT_GE(r.origin.y, 0);
            EXPECT_LE(r.origin.x + r.size.x, target.x);
            EXPECT_LE(r.origin.y + r.size.y, target.y);
            area += long(r.size.x) * r.size.y;
            // The centre of each rectangle (in top-down coordinates) finds its slot.
            const dvec2 centre(r.origin.x + 0.5 * r.size.x, target.y - r.origin.y - 0.5 * r.size.y);
            const auto hit = slotAt(rects, target, centre);
            ASSERT_TRUE(hit);
            EXPECT_EQ(hit->slot, i);
            EXPECT_NEAR(hit->pixel.x, 0.5 * r.size.x, 1e-9);
            for (std::size_t j = 0; j < i; ++j) {
                const PixelRect& o = rects[j];
                const bool apart = r.origin.x >= o.origin.x + o.size.x || o.origin.x >= r.origin.x + r.size.x ||
                                   r.origin.y >= o.origin.y + o.size.y || o.origin.y >= r.origin.y + r.size.y;
                EXPECT_TRUE(apart) << layoutName(k) << " slots " << i << " and " << j << " overlap";
            }
        }
        // Only the gaps are left uncovered.
        EXPECT_GT(area, long(target.x) * target.y * 95 / 100) << layoutName(k);
    }
    // 2x2: the 3D view is at the top left.
    const auto r = layoutRects(LayoutKind::TwoByTwo, target);
    EXPECT_EQ(r[0].origin.x, 0);
    EXPECT_EQ(r[0].origin.y + r[0].size.y, target.y);
    EXPECT_EQ(defaultLayoutViews(LayoutKind::TwoByTwo, 0)[1].kind, ViewKind::Axial);
    EXPECT_EQ(defaultLayoutViews(LayoutKind::PlaneCheck, 2)[1].kind, ViewKind::Plane);
}

// The gaps the layout renderer fills: with the views they cover every pixel of the target
// exactly once (counted pixel by pixel, so an overlap or a hole fails), at odd and even sizes.
TEST(Layout, GapsAndViewsCoverEveryPixelOnce) {
    for (const ivec2 target : {ivec2{301, 200}, ivec2{1920, 1080}, ivec2{7, 5}, ivec2{2, 2}}) {
        for (LayoutKind k : {LayoutKind::Single, LayoutKind::OneByTwo, LayoutKind::TwoByTwo, LayoutKind::OnePlusThree,
                             LayoutKind::PlaneCheck}) {
            const std::vector<PixelRect> views = layoutRects(k, target), gaps = uncoveredRects(views, target);
            std::vector<int> cover(std::size_t(target.x) * target.y, 0);
            const auto paint = [&](const PixelRect& r) {
                for (int y = r.origin.y; y < r.origin.y + r.size.y; ++y)
                    for (int x = r.origin.x; x < r.origin.x + r.size.x; ++x)
                        if (x >= 0 && y >= 0 && x < target.x && y < target.y) ++cover[std::size_t(y) * target.x + x];
            };
            for (const PixelRect& r : gaps) {
                EXPECT_GT(r.size.x, 0);
                EXPECT_GT(r.size.y, 0);
                paint(r);
            }
            for (const PixelRect& r : views) paint(r);
            EXPECT_EQ(std::count(cover.begin(), cover.end(), 1), long(cover.size()))
                << layoutName(k) << " at " << target.x << "x" << target.y;
            if (k == LayoutKind::Single) {
                EXPECT_TRUE(gaps.empty());
            }
        }
    }
    // 2x2 at full HD: the gaps are the two 2-pixel strips of the cross, a few bands of them.
    const auto gaps = uncoveredRects(layoutRects(LayoutKind::TwoByTwo, {1920, 1080}), {1920, 1080});
    long area = 0;
    for (const PixelRect& r : gaps) area += long(r.size.x) * r.size.y;
    EXPECT_EQ(area, 2L * 1080 + 2L * 1920 - 4);
    EXPECT_LE(gaps.size(), 5u);
}
