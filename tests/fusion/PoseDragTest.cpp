// Dragging a modality in a slice view (fusion/PoseDrag): known drags in known views give known
// matrices; the motion composes with the registration for every phase or one phase's key.
#include "fusion/PoseDrag.h"

#include <gtest/gtest.h>

using namespace phasecast;
using namespace phasecast::fusion;

namespace {

// An axial-like view: screen right = +x, screen up = -y (anterior), 0.5 mm per pixel, 200 x 100
// pixels centred on (10, 20, 30): its normal (towards the viewer) is right x up = -z.
SliceGeometry axialView() {
    SliceGeometry g;
    g.centre = {10.0, 20.0, 30.0};
    g.right = {1.0, 0.0, 0.0};
    g.up = {0.0, -1.0, 0.0};
    g.mmPerPixel = 0.5;
    g.size = {200, 100};
    return g;
}

void expectMatrixNear(const dmat4& a, const dmat4& b, double tolerance) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], tolerance) << "column " << c << " row " << r;
}

}  // namespace

TEST(PoseDrag, TranslationIsTheWorldOffsetBetweenThePixelsInTheViewPlane) {
    const SliceGeometry g = axialView();
    // 20 px right and 10 px down: +10 mm along x, +5 mm along y (down is posterior, +y), none along z.
    const dmat4 t = dragTranslation(g, {50.0, 40.0}, {70.0, 50.0});
    expectMatrixNear(t, glm::translate(dmat4(1.0), dvec3(10.0, 5.0, 0.0)), 1e-12);
    // An oblique view: the translation stays in its plane (orthogonal to its normal).
    SliceGeometry o = g;
    o.right = glm::normalize(dvec3(1.0, 0.0, 1.0));
    o.up = dvec3(0.0, 1.0, 0.0);
    const dvec3 offset(dragTranslation(o, {10.0, 10.0}, {40.0, -30.0})[3]);
    EXPECT_NEAR(glm::dot(offset, o.normal()), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(offset), 0.5 * 50.0, 1e-9);  // 30 and 40 px: 50 px at 0.5 mm
}

TEST(PoseDrag, RotationTurnsAboutTheCursorAroundTheNormalByTheSweptAngle) {
    const SliceGeometry g = axialView();
    const dvec3 pivot(12.0, 18.0, 30.0);  // on the view plane
    const dvec2 p = g.pixelAt(pivot);
    // From 20 px right of the pivot to 20 px above it: a quarter turn counter-clockwise on screen.
    const dvec2 from = p + dvec2(20.0, 0.0), to = p + dvec2(0.0, -20.0);
    EXPECT_NEAR(dragAngle(g, pivot, from, to), glm::radians(90.0), 1e-12);
    const dmat4 r = dragRotation(g, pivot, from, to);
    // The world point under the press lands under the release, the pivot stays.
    const dvec3 moved = transformPoint(r, g.worldAt(from));
    EXPECT_NEAR(glm::length(moved - g.worldAt(to)), 0.0, 1e-9);
    EXPECT_NEAR(glm::length(transformPoint(r, pivot) - pivot), 0.0, 1e-12);
    // As a matrix: +90 degrees about -z (the axial normal) through the pivot.
    const dmat4 expected = glm::translate(dmat4(1.0), pivot) * glm::rotate(dmat4(1.0), glm::radians(90.0), dvec3(0, 0, -1)) *
                           glm::translate(dmat4(1.0), -pivot);
    expectMatrixNear(r, expected, 1e-12);
    // A pivot off the plane turns about the same axis line (it passes through the projection).
    const dmat4 off = dragRotation(g, pivot + dvec3(0.0, 0.0, 7.0), from, to);
    expectMatrixNear(off, expected, 1e-12);
    // Clockwise sweeps are negative; a drag from the pivot itself turns nothing.
    EXPECT_NEAR(dragAngle(g, pivot, to, from), glm::radians(-90.0), 1e-12);
    EXPECT_EQ(dragAngle(g, pivot, p, to), 0.0);
}

TEST(PoseDrag, AllPhasesComposesEveryKeyOnePhaseOnlyTheNearestKey) {
    const dmat4 motion = glm::translate(dmat4(1.0), dvec3(1.0, 2.0, 3.0));
    // Identity becomes one key.
    const Registration fromIdentity = movedRegistration({}, motion, std::nullopt, {0.0, 0.5});
    ASSERT_EQ(fromIdentity.referenceFromModality.size(), 1u);
    expectMatrixNear(fromIdentity.referenceFromModality[0], motion, 1e-15);

    Registration reg;
    reg.phases = {0.0, 0.5};
    reg.referenceFromModality = {glm::translate(dmat4(1.0), dvec3(10.0, 0.0, 0.0)),
                                 glm::rotate(dmat4(1.0), glm::radians(30.0), dvec3(0, 0, 1))};
    const Registration all = movedRegistration(reg, motion, std::nullopt, {0.0, 0.25, 0.5, 0.75});
    ASSERT_EQ(all.phases, reg.phases);
    for (std::size_t k = 0; k < 2; ++k) expectMatrixNear(all.referenceFromModality[k], motion * reg.referenceFromModality[k], 1e-12);

    // One phase: a key per reference frame, each what it was, only the one nearest 0.26 moves.
    const Registration one = movedRegistration(reg, motion, 0.26, {0.75, 0.0, 0.5, 0.25});
    ASSERT_EQ(one.phases, (std::vector<double>{0.0, 0.25, 0.5, 0.75}));
    for (std::size_t k = 0; k < 4; ++k) {
        const dmat4 was = reg.at(one.phases[k]);
        expectMatrixNear(one.referenceFromModality[k], k == 1 ? motion * was : was, 1e-12);
    }
    EXPECT_NO_THROW(one.validate());
}
