// Grid geometry, registration interpolation and scene frames.
#include "fusion/Registration.h"
#include "fusion/SceneFrame.h"
#include "fusion/VolumeSequence.h"

#include <gtest/gtest.h>

using namespace phasecast;
using namespace phasecast::fusion;

TEST(VolumeGeometry, WorldFromIndexAndTexture) {
    VolumeGeometry g;
    g.dims = {10, 20, 5};
    g.spacing = {1.5, 0.5, 4.0};
    g.origin = {10, -20, 30};
    g.direction = dmat3(glm::rotate(dmat4(1.0), glm::radians(90.0), dvec3(0, 0, 1)));  // x -> y
    const dvec3 p = transformPoint(g.worldFromIndex(), dvec3(2, 0, 1));
    EXPECT_NEAR(p.x, 10.0, 1e-12);
    EXPECT_NEAR(p.y, -20.0 + 3.0, 1e-12);
    EXPECT_NEAR(p.z, 34.0, 1e-12);
    // Texture (0.5/dims) is the centre of voxel 0.
    const dvec3 q = transformPoint(g.worldFromTexture(), dvec3(0.5 / 10, 0.5 / 20, 0.5 / 5));
    EXPECT_NEAR(glm::length(q - g.origin), 0.0, 1e-12);
    const auto [lo, hi] = g.worldBounds();
    EXPECT_NEAR(hi.z - lo.z, 20.0, 1e-12);
    EXPECT_NEAR(hi.y - lo.y, 15.0, 1e-12);
}

TEST(VolumeSequence, ValidateNamesTheField) {
    VolumeSequence s;
    s.geometry.dims = {2, 2, 2};
    s.geometry.spacing = {1, 0, 1};
    s.frames.push_back(std::make_shared<std::vector<std::byte>>(8));
    s.setEvenPhases();
    try {
        s.validate();
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("spacing"), std::string::npos);
    }
}

TEST(Registration, SlerpBetweenPhases) {
    Registration r;
    r.phases = {0.0, 0.5};
    r.referenceFromModality = {dmat4(1.0), glm::translate(dmat4(1.0), dvec3(10, 0, 0)) *
                                               glm::rotate(dmat4(1.0), glm::radians(40.0), dvec3(0, 0, 1))};
    r.validate();
    const dmat4 m = r.at(0.25);
    EXPECT_NEAR(m[3].x, 5.0, 1e-9);
    const dvec3 x = transformVector(m, dvec3(1, 0, 0));
    EXPECT_NEAR(std::atan2(x.y, x.x), glm::radians(20.0), 1e-9);
    EXPECT_NEAR(glm::length(x), 1.0, 1e-9);
    // Past the last key the cycle wraps back towards the first.
    EXPECT_NEAR(r.at(0.75)[3].x, 5.0, 1e-9);
}

TEST(Registration, RejectsNonInvertibleAndNonAffine) {
    Registration r;
    r.referenceFromModality = {dmat4(0.0)};
    EXPECT_THROW(r.validate(), std::invalid_argument);
    dmat4 m(1.0);
    m[0][3] = 0.5;
    r.referenceFromModality = {m};
    EXPECT_THROW(r.validate(), std::invalid_argument);
}

TEST(SceneFrame, ModalitiesStayInStepWhateverTheirFrameCount) {
    auto make = [](int frames) {
        auto s = std::make_shared<VolumeSequence>();
        s->geometry.dims = {2, 2, 2};
        for (int k = 0; k < frames; ++k) s->frames.push_back(std::make_shared<std::vector<std::byte>>(8));
        s->setEvenPhases();
        return s;
    };
    Scene scene;
    scene.volumes.push_back({});
    scene.volumes[0].sequence = make(20);
    scene.volumes.push_back({});
    scene.volumes[1].sequence = make(43);
    for (int i = 0; i < 200; ++i) {
        const double phi = (i + 0.3) / 200.0;  // off the exact half-way ties
        const SceneFrame f = frameAt(scene, phi);
        EXPECT_EQ(f.volumes[0].frames.a, std::size_t(std::llround(phi * 20)) % 20);
        EXPECT_EQ(f.volumes[1].frames.a, std::size_t(std::llround(phi * 43)) % 43);
    }
}

TEST(Registration, InterpolationKeepsAReflection) {
    // A flip (det < 0), e.g. a RAS/LPS fix baked into the transforms, must survive slerp.
    Registration r;
    r.phases = {0.0, 0.5};
    const dmat4 flip = glm::scale(dmat4(1.0), dvec3(-1.0, 1.0, 1.0));
    r.referenceFromModality = {flip, glm::translate(dmat4(1.0), dvec3(4, 0, 0)) * flip};
    for (double phi : {0.0, 0.25, 0.5}) {
        const dmat4 m = r.at(phi);
        EXPECT_NEAR(glm::determinant(dmat3(m)), -1.0, 1e-9) << phi;
        EXPECT_NEAR(transformVector(m, dvec3(1, 0, 0)).x, -1.0, 1e-9) << phi;
    }
    EXPECT_NEAR(r.at(0.25)[3].x, 2.0, 1e-9);
}

namespace {
dmat3 rotationZ(double degrees) { return dmat3(glm::rotate(dmat4(1.0), glm::radians(degrees), dvec3(0, 0, 1))); }
dmat4 affine(const dmat3& m) { return dmat4(m); }
double maxDifference(const dmat3& a, const dmat3& b) {
    double d = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
    return d;
}
}  // namespace

TEST(Registration, InterpolationOfARotatedStretchedReflection) {
    // A flip with a stretch, rotated 30 and 70 degrees about z: the end points come back as they
    // are, and half-way is the 50-degree rotation of the same flipped stretch.
    const dmat3 stretch = dmat3(glm::scale(dmat4(1.0), dvec3(-2.0, 1.0, 0.5)));
    const dmat4 a = affine(rotationZ(30.0) * stretch), b = affine(rotationZ(70.0) * stretch);
    EXPECT_LT(maxDifference(dmat3(interpolateAffine(a, b, 0.0)), dmat3(a)), 1e-12);
    EXPECT_LT(maxDifference(dmat3(interpolateAffine(a, b, 1.0)), dmat3(b)), 1e-12);
    const dmat3 half = dmat3(interpolateAffine(a, b, 0.5));
    EXPECT_LT(maxDifference(half, rotationZ(50.0) * stretch), 1e-11);
    EXPECT_NEAR(glm::determinant(half), -1.0, 1e-12);
}

TEST(Registration, InterpolationOfANearlySingularTransform) {
    // A slab squeezed to 1e-9 of its thickness: the rotation is still found exactly (an
    // iteration on r + r^-T would need about 30 steps before it even began to converge).
    const dmat3 squeeze = dmat3(glm::scale(dmat4(1.0), dvec3(1.0, 1.0, 1e-9)));
    const dmat4 a = affine(rotationZ(20.0) * squeeze), b = affine(rotationZ(60.0) * squeeze);
    const dmat3 half = dmat3(interpolateAffine(a, b, 0.5));
    EXPECT_LT(maxDifference(half, rotationZ(40.0) * squeeze), 1e-11);
    const dvec3 x = half * dvec3(1, 0, 0);
    EXPECT_NEAR(std::atan2(x.y, x.x), glm::radians(40.0), 1e-12);
    EXPECT_NEAR(glm::length(x), 1.0, 1e-12);
    EXPECT_NEAR((half * dvec3(0, 0, 1)).z, 1e-9, 1e-18);
}
