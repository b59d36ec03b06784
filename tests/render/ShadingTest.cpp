// Gradient shading (Blinn-Phong, headlight) against the CPU reference, on the phantom and on an
// oblique anisotropic grid (where a gradient left in texture space would tilt every normal), and
// on a ball of known geometry: the side facing the light is brighter than the side turned away,
// the brightness is symmetric about the ball's centre whatever the grid, and ambient alone scales
// the unshaded picture exactly.
#include "support/GlFixture.h"
#include "support/PhantomScene.h"
#include "support/ReferenceMatch.h"
#include "support/SyntheticVolumes.h"

#include "fusion/DefaultScene.h"
#include "fusion/Phantom.h"

using namespace phasecast;

namespace {

const ivec2 Size{128, 128};
const dvec3 BallCentre(2.0, -3.0, 1.0);  // obliqueGeometry() is centred here
constexpr double BallRadius = 35.0;

fusion::Shading lit(double ambient, double diffuse, double specular) {
    fusion::Shading s;
    s.enabled = true;
    s.ambient = ambient;
    s.diffuse = diffuse;
    s.specular = specular;
    return s;
}

// `top`: the value where the transfer function ends (the ball's inside is 40000); a lower one
// steepens the ball's gradient in transfer units.
fusion::Scene ballScene(double top = 40000.0) {
    auto seq = test::sampleOnGrid(test::obliqueGeometry(), 1, test::ball(BallCentre, BallRadius, 8.0));
    fusion::Scene scene = fusion::sceneForVolume(seq);
    // Framed on the grid's box, as the pixels below were chosen for: the ball's zeros fill
    // about 90 % of the grid, padding by fusion/VolumePadding.h, and the default camera now
    // frames the ball alone.
    const auto [lo, hi] = seq->geometry.worldBounds();
    const fusion::Camera grid = fusion::Camera::standardView(fusion::AnatomicalView::Anterior, lo, hi);
    scene.camera.eye = grid.target + glm::normalize(scene.camera.eye - scene.camera.target) * grid.distance();
    scene.camera.target = grid.target;
    // White throughout, opaque from the middle of the edge on (the sphere of radius r): unshaded,
    // the ball is a flat white disc; shaded, its surface is lit by its normals.
    scene.volumes[0].transferFunction.points = {{0.0, {1.0, 1.0, 1.0, 0.0}},
                                                {0.3 * top, {1.0, 1.0, 1.0, 0.0}},
                                                {0.5 * top, {1.0, 1.0, 1.0, 1.0}},
                                                {top, {1.0, 1.0, 1.0, 1.0}}};
    scene.volumes[0].transferFunction.unitDistanceMm = 1.0;
    scene.camera.orbit(25.0, 15.0);
    scene.camera.zoom(2.5);
    return scene;
}

// The pixel (column, row from the top) a world point projects to.
ivec2 pixelOf(const fusion::Scene& scene, const dvec3& p) {
    const dvec4 clip = scene.camera.clipFromView(double(Size.x) / Size.y) * scene.camera.viewFromWorld() * dvec4(p, 1.0);
    const dvec2 ndc = dvec2(clip) / clip.w;
    return {int((ndc.x * 0.5 + 0.5) * Size.x), int((1.0 - (ndc.y * 0.5 + 0.5)) * Size.y)};
}

double brightness(const fusion::RgbaImage& image, ivec2 p) {
    double sum = 0.0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) sum += image.at(p.x + dx, p.y + dy)[0];
    return sum / 9.0;
}

class Shading : public test::GlTest {};

}  // namespace

TEST_F(Shading, PhantomMatchesTheReference) {
    fusion::Scene scene = test::phantomScene(64, 1, 1.8);
    scene.volumes[0].shading = lit(0.3, 0.7, 0.4);
    test::expectReferenceMatch(scene, 0.0, Size, "shaded-phantom");
}

TEST_F(Shading, ObliqueAnisotropicGridMatchesTheReference) {
    auto seq = test::sampleOnGrid(test::obliqueGeometry(), 2, fusion::phantomIntensity);
    fusion::Scene scene = fusion::sceneForVolume(seq);
    scene.camera.zoom(1.8);
    scene.camera.orbit(35.0, 20.0);
    scene.volumes[0].shading = lit(0.25, 0.75, 0.3);
    scene.volumes[0].interpolateTime = true;  // the gradient blends the two frames too
    test::expectReferenceMatch(scene, 0.25, Size, "shaded-oblique");
}

TEST_F(Shading, LitSideOfABallIsBrighterThanItsFarSide) {
    fusion::Scene scene = ballScene();
    scene.volumes[0].shading = lit(0.1, 0.9, 0.0);
    const test::MatchedPictures m = test::expectReferenceMatch(scene, 0.0, Size, "shaded-ball");

    // The headlight shines along the view: the middle of the disc faces it, the rim is turned
    // away (its normal at acos(0.85) ~ 58 degrees from the light at 0.85 of the radius).
    const fusion::RayBasis b = scene.camera.rayBasis(1.0);
    const dvec3 right = glm::normalize(b.rightStep), up = glm::normalize(b.upStep);
    const ivec2 centre = pixelOf(scene, BallCentre);
    const double r = 0.85 * BallRadius;
    const ivec2 rim[4] = {pixelOf(scene, BallCentre + r * right), pixelOf(scene, BallCentre - r * right),
                          pixelOf(scene, BallCentre + r * up), pixelOf(scene, BallCentre - r * up)};
    for (const fusion::RgbaImage* image : {&m.reference, &m.gpu}) {
        const double middle = brightness(*image, centre);
        EXPECT_GT(middle, 200.0);
        double lo = 255.0, hi = 0.0;
        for (const ivec2& p : rim) {
            const double v = brightness(*image, p);
            EXPECT_LT(v, middle - 50.0) << "rim pixel (" << p.x << "," << p.y << ") is not darker than the lit middle";
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        // World-space normals: the ball looks the same all round although its grid is oblique and
        // 2.3 x 3.1 x 5.7 mm (texture-space gradients differ by 2.5x between axes).
        EXPECT_LT(hi - lo, 20.0) << "rim brightness " << lo << ".." << hi << ": normals are not world normals";
    }

    // Unshaded, the same ball is a flat white disc: the difference is the shading's.
    scene.volumes[0].shading.enabled = false;
    const test::MatchedPictures flat = test::expectReferenceMatch(scene, 0.0, Size, "unshaded-ball");
    EXPECT_NEAR(brightness(flat.gpu, centre), brightness(flat.gpu, rim[0]), 3.0);
}

TEST_F(Shading, AmbientAloneScalesTheUnshadedPicture) {
    // Over half the value range the ball's edge is a surface everywhere (>= 0.17 transfer units
    // per mm on every axis, above PC_SURFACE_GRADIENT), so it is fully lit.
    fusion::Scene scene = ballScene(20000.0);
    const test::MatchedPictures flat = test::expectReferenceMatch(scene, 0.0, Size, "ambient-unshaded");
    scene.volumes[0].shading = lit(0.5, 0.0, 0.0);
    const test::MatchedPictures half = test::expectReferenceMatch(scene, 0.0, Size, "ambient-only");
    // Compositing is linear in colour over a black background: every pixel of the disc halves
    // (inside 0.7 of its radius, where the ray meets the surface squarely and the gradient is
    // that of a surface, PC_SURFACE_GRADIENT or more).
    const fusion::RayBasis b = scene.camera.rayBasis(1.0);
    const ivec2 centre = pixelOf(scene, BallCentre);
    const double radiusPx = glm::length(dvec2(pixelOf(scene, BallCentre + BallRadius * glm::normalize(b.rightStep)) - centre));
    int worst = 0, compared = 0;
    for (int y = 0; y < Size.y; ++y)
        for (int x = 0; x < Size.x; ++x) {
            if (glm::length(dvec2(x, y) - dvec2(centre)) > 0.7 * radiusPx) continue;
            worst = std::max(worst, std::abs(2 * int(half.gpu.at(x, y)[0]) - int(flat.gpu.at(x, y)[0])));
            ++compared;
        }
    EXPECT_GT(compared, 500);
    EXPECT_LE(worst, 3);
}
