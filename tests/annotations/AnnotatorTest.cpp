// The orientation marker's letters agree with where the camera's projection puts the patient's
// axes, in every standard view; the scale bar drawn into a picture is as long, in pixels, as
// its millimetres at the view's scale; annotations stay inside their boxes; axis ends pointing together (an
// oblique slice's P and S) share one label.
#include "support/GlFixture.h"

#include "annotations/AnnotationContent.h"
#include "annotations/Annotator.h"
#include "fusion/ColourMap.h"
#include "fusion/DefaultScene.h"
#include "fusion/SceneFrame.h"
#include "support/DefaultSceneVolumes.h"
#include "render/gl/Framebuffer.h"

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

using namespace phasecast;
using namespace phasecast::annotations;

namespace {

// Screen direction of world direction d through the camera's projection matrices (an
// implementation independent of the ray basis the marker reads), y down as in pictures.
dvec2 projectedDirection(const fusion::Camera& c, const dvec3& d) {
    const dmat4 clipFromWorld = c.clipFromView(1.0) * c.viewFromWorld();
    const auto ndc = [&](const dvec3& p) {
        const dvec4 q = clipFromWorld * dvec4(p, 1.0);
        return dvec2(q.x / q.w, -q.y / q.w);
    };
    return ndc(c.target + 1.0 * d) - ndc(c.target);
}

}  // namespace

TEST(OrientationMarker, LettersPointWhereTheCameraShowsThePatientAxes) {
    const dvec3 lo(-50.0), hi(50.0);
    const dvec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int v = 0; v < 6; ++v) {
        const fusion::Camera c = fusion::Camera::standardView(fusion::AnatomicalView(v), lo, hi);
        ViewAnnotations a;
        const fusion::RayBasis b = c.rayBasis(1.0);
        a.screenRight = glm::normalize(b.rightStep);
        a.screenUp = glm::normalize(b.upStep);
        a.viewDirection = glm::normalize(b.forward);
        const std::array<MarkerAxis, 3> marker = orientationAxes(a);
        for (int i = 0; i < 3; ++i) {
            const dvec2 seen = projectedDirection(c, axes[i]);
            if (glm::length(seen) < 1e-9) {
                EXPECT_FALSE(marker[i].labelled) << fusion::anatomicalViewName(fusion::AnatomicalView(v)) << " axis " << i;
                continue;
            }
            EXPECT_TRUE(marker[i].labelled);
            EXPECT_GT(glm::dot(glm::normalize(seen), marker[i].tip), 0.999)
                << fusion::anatomicalViewName(fusion::AnatomicalView(v)) << ": " << marker[i].positive << " points the wrong way";
        }
    }
    // The anterior view, by hand: the patient's left on the screen's right, superior up.
    const fusion::Camera anterior = fusion::Camera::standardView(fusion::AnatomicalView::Anterior, lo, hi);
    ViewAnnotations a;
    a.screenRight = glm::normalize(anterior.rayBasis(1.0).rightStep);
    a.screenUp = glm::normalize(anterior.rayBasis(1.0).upStep);
    a.viewDirection = glm::normalize(anterior.rayBasis(1.0).forward);
    const auto m = orientationAxes(a);
    EXPECT_STREQ(m[0].positive, "L");
    EXPECT_NEAR(m[0].tip.x, 1.0, 1e-9);
    EXPECT_NEAR(m[2].tip.y, -1.0, 1e-9);
    EXPECT_FALSE(m[1].labelled) << "A/P is seen end-on from the front";
}

TEST(OrientationMarker, SliceViewsLookIntoTheScreenAsACameraDoes) {
    // An axial slice as radiologists show it (from the feet: left on the right, anterior up)
    // looks along +z (superior), and its marker names L to the right and A up.
    const fusion::Scene scene;
    const ViewAnnotations a = annotationsForSlice(scene, {}, {1, 0, 0}, {0, -1, 0}, 0.5);
    EXPECT_NEAR(glm::dot(a.viewDirection, dvec3(0, 0, 1)), 1.0, 1e-12);
    const auto m = orientationAxes(a);
    EXPECT_NEAR(m[0].tip.x, 1.0, 1e-12) << "L to the right";
    EXPECT_NEAR(m[1].tip.y, 1.0, 1e-12) << "P down, so A up";
    EXPECT_FALSE(m[2].labelled) << "S/I is seen end-on";
    ASSERT_TRUE(a.mmPerPixel);
    EXPECT_EQ(*a.mmPerPixel, 0.5);
    // The same basis from a camera gives the same direction.
    fusion::Camera c;
    c.eye = {0, 0, -100};
    c.target = {0, 0, 0};
    c.up = {0, -1, 0};
    EXPECT_NEAR(glm::dot(glm::normalize(c.rayBasis(1.0).rightStep), dvec3(1, 0, 0)), 1.0, 1e-12);
}

TEST(OrientationMarker, EndsPointingTogetherShareOneLabel) {
    // The default oblique slice (an axial one tilted 30 degrees about x): screen up is mostly
    // posterior, partly superior, so P and S would be drawn on top of each other, and A and I.
    const fusion::Scene scene;
    const dvec3 up = glm::normalize(dvec3(0, 0.866, 0.5));
    const ViewAnnotations a = annotationsForSlice(scene, {}, {1, 0, 0}, up, 0.5);
    const std::vector<MarkerLabel> labels = markerLabels(orientationAxes(a));
    std::vector<std::string> texts;
    for (const MarkerLabel& l : labels) texts.push_back(l.text);
    EXPECT_EQ(texts, (std::vector<std::string>{"L", "R", "PS", "AI"})) << "longest projection first, then its companion";
    for (std::size_t i = 0; i < labels.size(); ++i)
        for (std::size_t j = i + 1; j < labels.size(); ++j)
            EXPECT_LT(glm::dot(glm::normalize(labels[i].tip), glm::normalize(labels[j].tip)), std::cos(glm::radians(35.0)))
                << labels[i].text << " and " << labels[j].text << " apart";
    // Axis-aligned views keep one letter an end.
    const std::vector<MarkerLabel> axial = markerLabels(orientationAxes(annotationsForSlice(scene, {}, {1, 0, 0}, {0, -1, 0}, 0.5)));
    ASSERT_EQ(axial.size(), 4u);
    for (const MarkerLabel& l : axial) EXPECT_EQ(l.text.size(), 1u) << l.text;
}

TEST(ScaleBar, NiceLengthsUpToAFifthOfTheView) {
    EXPECT_DOUBLE_EQ(chooseScaleBar(0.37, 400).mm, 20.0);  // a fifth is 29.6 mm
    EXPECT_EQ(chooseScaleBar(0.37, 400).pixels, 54);       // 20 / 0.37 = 54.05
    EXPECT_DOUBLE_EQ(chooseScaleBar(1.5, 640).mm, 100.0);  // 192 mm
    EXPECT_EQ(chooseScaleBar(1.5, 640).pixels, 67);
    EXPECT_DOUBLE_EQ(chooseScaleBar(0.08, 820).mm, 10.0);  // tracked ultrasound, 13.1 mm
    EXPECT_EQ(chooseScaleBar(0.0, 400).pixels, 0);
}

class AnnotatorGl : public test::GlTest {
protected:
    // A picture of one flat colour, annotated, read back.
    static fusion::RgbaImage annotated(Annotator& annotator, ivec2 size, render::ViewRect rect, const ViewAnnotations& a,
                                       const float background[4]) {
        render::gl::Framebuffer target(size.x, size.y);
        glClearNamedFramebufferfv(target.id(), GL_COLOR, 0, background);
        annotator.draw(target, rect, a);
        return target.read();
    }
};

// Longest run of white pixels along any row of the box: the bar (its label is text, shorter).
int longestWhiteRun(const fusion::RgbaImage& image, const Box& box) {
    int best = 0;
    for (int y = box.y; y < box.y + box.h; ++y) {
        int run = 0;
        for (int x = box.x; x < box.x + box.w; ++x) {
            const std::uint8_t* p = image.at(x, y);
            run = (p[0] == 255 && p[1] == 255 && p[2] == 255) ? run + 1 : 0;
            best = std::max(best, run);
        }
    }
    return best;
}

TEST_F(AnnotatorGl, ScaleBarIsItsMillimetresLongAtTheViewsScale) {
    Annotator annotator;
    const float black[4] = {0, 0, 0, 1};
    // A slice view in the right half of a 2-view picture: 400 px wide at 0.37 mm per pixel, and
    // one 640 px wide at 1.5 mm per pixel.
    struct Case { ivec2 size; render::ViewRect rect; double mmPerPixel; int expectedPixels; };
    for (const Case& c : {Case{{800, 300}, {{400, 0}, {400, 300}}, 0.37, 54}, Case{{640, 480}, {{0, 0}, {640, 480}}, 1.5, 67}}) {
        ViewAnnotations a;
        a.mmPerPixel = c.mmPerPixel;
        const AnnotationLayout l = annotator.layout(c.size, c.rect, a);
        ASSERT_EQ(l.bar.pixels, c.expectedPixels);
        ASSERT_FALSE(l.scaleBar.empty());
        EXPECT_TRUE(l.view.contains(l.scaleBar.x, l.scaleBar.y) && l.view.contains(l.scaleBar.x + l.scaleBar.w - 1, l.scaleBar.y + l.scaleBar.h - 1))
            << "the bar lies in its view";
        const fusion::RgbaImage image = annotated(annotator, c.size, c.rect, a, black);
        EXPECT_EQ(longestWhiteRun(image, l.scaleBar), int(std::lround(l.bar.mm / c.mmPerPixel)))
            << l.bar.mm << " mm at " << c.mmPerPixel << " mm/pixel";
    }
}

TEST_F(AnnotatorGl, DrawsOnlyInsideItsBoxesAndEachBoxShowsSomething) {
    Annotator annotator;
    const float grey[4] = {0.2f, 0.3f, 0.4f, 1.0f};
    const ivec2 size{640, 480};
    const render::ViewRect rect{{0, 0}, size};
    ViewAnnotations a;
    a.phase = 0.25;
    a.frames = {{"MR", 7, 30}, {"echo", 3, 43}};
    a.event = fusion::CardiacEvent::EndSystole;
    a.mmPerPixel = 0.5;
    a.legend = {{"MR", "transfer function", {{{0, 0, 0}}, {{255, 128, 0}}}}};
    const AnnotationLayout l = annotator.layout(size, rect, a);
    const fusion::RgbaImage image = annotated(annotator, size, rect, a, grey);
    render::gl::Framebuffer plain(size.x, size.y);
    glClearNamedFramebufferfv(plain.id(), GL_COLOR, 0, grey);
    const fusion::RgbaImage background = plain.read();
    std::vector<int> changedIn(l.all().size(), 0);
    int changedOutside = 0;
    for (int y = 0; y < size.y; ++y)
        for (int x = 0; x < size.x; ++x) {
            const bool changed = std::memcmp(image.at(x, y), background.at(x, y), 4) != 0;
            bool inside = false;
            for (std::size_t i = 0; i < l.all().size(); ++i)
                if (l.all()[i].contains(x, y)) {
                    inside = true;
                    changedIn[i] += changed;
                }
            changedOutside += changed && !inside;
        }
    EXPECT_EQ(changedOutside, 0);
    const char* names[] = {"timing", "tag", "marker", "scale bar", "legend"};
    for (std::size_t i = 0; i < changedIn.size(); ++i) EXPECT_GT(changedIn[i], 50) << names[i];
    // Boxes do not overlap one another: each keeps its corner.
    for (std::size_t i = 0; i < l.all().size(); ++i)
        for (std::size_t j = i + 1; j < l.all().size(); ++j) {
            const Box p = l.all()[i], q = l.all()[j];
            EXPECT_TRUE(p.x + p.w <= q.x || q.x + q.w <= p.x || p.y + p.h <= q.y || q.y + q.h <= p.y) << names[i] << " / " << names[j];
        }
}

// The legend says what a view shows: beside a slice view, the volume in its slice style (grey by
// default, or the colour map set), not the transfer function's red ramp that the 3D view marches.
TEST(AnnotationLegend, ASliceViewsLegendShowsTheSlicesColourMapAndTheThreeDViewsTheTransferFunction) {
    fusion::VolumeGeometry g;
    g.dims = {8, 8, 8};
    const fusion::Scene scene = fusion::sceneForVolume(test::floatVolume(g, [](ivec3 i) { return double(i.x); }), "MR");
    const fusion::SceneFrame frame = fusion::frameAt(scene, 0.0);
    const ViewAnnotations slice = annotationsForSlice(scene, frame, {1, 0, 0}, {0, 0, 1}, 1.0);
    ASSERT_EQ(slice.legend.size(), 1u);
    EXPECT_EQ(slice.legend[0].colourMap, "grey");
    ASSERT_FALSE(slice.legend[0].ramp.empty());
    for (const auto& c : slice.legend[0].ramp) EXPECT_TRUE(c[0] == c[1] && c[1] == c[2]) << "grey swatches";
    EXPECT_LT(int(slice.legend[0].ramp.front()[0]), int(slice.legend[0].ramp.back()[0])) << "dark to bright";
    EXPECT_EQ(annotations3d(scene, frame, scene.camera).legend.at(0).colourMap, "transfer function");
    fusion::Scene hot = scene;
    fusion::editVolumeStyle(hot.workspace, 0).colorMap = fusion::ColorMap::Hot;
    EXPECT_EQ(annotationsForSlice(hot, frame, {1, 0, 0}, {0, 0, 1}, 1.0).legend.at(0).colourMap,
              fusion::colourMapLabel(fusion::ColorMap::Hot));
}
