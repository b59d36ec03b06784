// Landmark registration in the viewer under Xvfb, by script: the phantom MR opened alone, its
// short-axis ultrasound plane added (`add`) and shown 6 mm and 8 degrees off its true pose
// (`nudge`), five pairs placed in slice views — the MR point in the axial view through it, the
// plane's point in the plane view, at fractional pixels computed here from the slice geometry —
// one held out as a target (with undo and redo of that), the fit, a capture and a session.
// The pairs come back at the exact points (no snapping to voxels), the fit brings the plane
// back to its true pose with FRE and TRE near zero, the capture shows the markers at their
// pixels (and the reference point of a pair being placed), the session reopened in the viewer
// saves the same pairs with their phase, and the script's table edits (move, delete, target,
// undo) land in the next save.
#include "support/RunCommand.h"
#include "support/TestData.h"

#include "annotations/Annotations.h"
#include "fusion/Layout.h"
#include "fusion/SceneFrame.h"
#include "fusion/Views.h"
#include "io/scene/SceneFile.h"
#include "io/video/PngWriter.h"
#include "render/LayoutRenderer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <regex>

using namespace phasecast;
using test::quoted;
namespace fs = std::filesystem;

namespace {

constexpr ivec2 Window{640, 360};

std::string number(double v) {
    char text[48];
    std::snprintf(text, sizeof text, "%.9f", v);
    return text;
}

// Window pixel (rows top-down) of a world point in view `slot` of the 1x2 layout.
dvec2 windowPixel(const fusion::Scene& scene, const fusion::ViewState& view, std::size_t slot, const dvec3& cursor,
                  const dvec3& world) {
    const std::vector<render::ViewRect> rects = render::layoutViewRects(fusion::LayoutKind::OneByTwo, Window);
    const render::ViewRect& r = rects.at(slot);
    const fusion::SliceGeometry g = fusion::sliceGeometry(scene, fusion::frameAt(scene, 0.0), view, {cursor}, r.size);
    const dvec2 p = g.pixelAt(world);
    return {r.origin.x + p.x, Window.y - (r.origin.y + r.size.y) + p.y};
}

int maxChannelDifference(const std::uint8_t* p, const std::array<std::uint8_t, 3>& c) {
    return std::max({std::abs(p[0] - c[0]), std::abs(p[1] - c[1]), std::abs(p[2] - c[2])});
}

}  // namespace

TEST(LandmarkViewer, AddAPlanePlacePairsInSliceViewsFitAndCapture) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY: the viewer tests need a window (run under xvfb-run)";
    const fs::path dir = test::scratchDir("landmark-viewer");
    ASSERT_EQ(test::runPhasecast("phantom --out " + quoted((dir / "ph").string()) + " --size 32 --phases 4").exitCode, 0);
    const fs::path mr = dir / "ph" / "mr.nii.gz", plane = dir / "ph" / "us-short-axis.nii.gz";
    const auto view = [&](const fs::path& file, const std::string& script) {
        return test::runPhasecast("view " + quoted(file.string()) + " --size 640x360 --script " + quoted(script));
    };
    const std::string setUp = "pause; frame 0; add " + plane.string() + "; nudge 1 6 -4 3 0 0 8 all; layout 1x2; views axial,plane:0; ";

    // The scene the script makes before placing anything: where the views put each point.
    const auto before = view(mr, setUp + "save " + (dir / "before.json").string() + "; quit");
    ASSERT_EQ(before.exitCode, 0) << before.output;
    const fusion::Scene offPose = io::readScene(dir / "before.json");
    ASSERT_EQ(offPose.planes.size(), 1u);
    const dmat4 nudged = offPose.planes[0].registration.at(0.0);
    const dmat4 planeFromTexture = fusion::frameAt(offPose, 0.0).planes.at(0).worldFromTexture;  // shown (nudged)
    const dmat4 ownFromTexture = glm::inverse(nudged) * planeFromTexture;                        // its true pose
    const fusion::ViewState axial{*fusion::ViewSpec::parse("axial")}, planeView{*fusion::ViewSpec::parse("plane:0")};

    // Five points of the plane's image (in its own world: where the phantom really is), off the
    // MR's voxel centres.
    const dvec2 uv[5] = {{0.41, 0.46}, {0.61, 0.39}, {0.56, 0.63}, {0.37, 0.60}, {0.50, 0.52}};
    std::vector<dvec3> truth;
    std::string script = setUp;
    for (int k = 0; k < 5; ++k) {
        const dvec3 x = transformPoint(ownFromTexture, dvec3(uv[k], 0.5));
        truth.push_back(x);
        const dvec2 ref = windowPixel(offPose, axial, 0, x, x);
        const dvec2 mod = windowPixel(offPose, planeView, 1, x, transformPoint(nudged, x));
        script += "cursor " + number(x.x) + " " + number(x.y) + " " + number(x.z) + "; pick ref " + number(ref.x) + " " +
                  number(ref.y) + "; pick mod " + number(mod.x) + " " + number(mod.y) + "; ";
    }
    const fs::path session = dir / "session.json", capture = dir / "capture.png";
    script += "target; undo; redo; fit; save " + session.string() + "; capture " + capture.string() + "; quit";
    const auto placed = view(mr, script);
    ASSERT_EQ(placed.exitCode, 0) << placed.output;

    // The fit: FRE and TRE (pair 5 held out) near zero, as the points are consistent.
    std::smatch fit;
    ASSERT_TRUE(std::regex_search(placed.output, fit, std::regex("landmark fit: FRE ([0-9.]+) mm, TRE ([0-9.]+) mm"))) << placed.output;
    EXPECT_LT(std::stod(fit[1]), 1e-3);
    EXPECT_LT(std::stod(fit[2]), 1e-3);
    EXPECT_NE(placed.output.find("undo: target pair 5\nredo: target pair 5"), std::string::npos) << placed.output;

    // The pairs: the exact points under the pixels, in the session with their phase.
    const fusion::Scene fitted = io::readScene(session);
    ASSERT_EQ(fitted.landmarks.size(), 5u);
    const fusion::VolumeGeometry& grid = fitted.volumes[0].sequence->geometry;
    const dmat4 indexFromWorld = glm::inverse(grid.worldFromIndex());
    double offVoxelCentres = 0.0;
    for (int k = 0; k < 5; ++k) {
        const fusion::SceneLandmark& l = fitted.landmarks[k];
        EXPECT_EQ(l.modality, "us-short-axis");
        EXPECT_EQ(l.phase, 0.0);
        EXPECT_EQ(l.target, k == 4) << k;
        EXPECT_LT(glm::length(l.reference - truth[k]), 1e-5) << "reference point " << k + 1;
        EXPECT_LT(glm::length(l.moving - truth[k]), 1e-5) << "plane point " << k + 1 << " in the plane's own world";
        const dvec3 index = transformPoint(indexFromWorld, l.reference);
        offVoxelCentres = std::max(offVoxelCentres, glm::length(index - glm::round(index)));
    }
    EXPECT_GT(offVoxelCentres, 0.2) << "the points are not voxel centres: nothing was snapped";

    // The registration: from 6 mm and 8 degrees off back to the plane's true pose.
    const dmat4 after = fitted.planes[0].registration.at(0.0);
    for (const dvec3 corner : {dvec3(0, 0, 0.5), dvec3(1, 0, 0.5), dvec3(0, 1, 0.5), dvec3(1, 1, 0.5)}) {
        const dvec3 own = transformPoint(ownFromTexture, corner);
        EXPECT_GT(glm::length(transformPoint(nudged, own) - own), 5.0) << "it was off before";
        EXPECT_LT(glm::length(transformPoint(after, own) - own), 1e-3) << "and is on its pose after the fit";
    }

    // The capture after the fit: in the plane view each pair's markers at its point (the plane's
    // on top of the MR's, which it now meets), in the axial view through pair 5 its markers.
    const fusion::RgbaImage picture = io::readPng(capture);
    ASSERT_EQ(picture.width, Window.x);
    const auto colourAt = [&](dvec2 p) { return picture.at(int(std::floor(p.x)), int(std::floor(p.y))); };
    for (int k = 0; k < 5; ++k) {
        const dvec2 p = windowPixel(fitted, planeView, 1, truth[4], truth[k]);
        EXPECT_LE(maxChannelDifference(colourAt(p), annotations::MovingLandmarkColour), 8) << "plane view, pair " << k + 1;
    }
    EXPECT_LE(maxChannelDifference(colourAt(windowPixel(fitted, axial, 0, truth[4], truth[4])), annotations::MovingLandmarkColour), 8)
        << "axial view, pair 5";

    // The session reopened and saved again keeps the pairs as they were; then the script's edits.
    const auto again = view(session, "pause; save " + (dir / "again.json").string() +
                                         "; landmark move 1 ref 1.5 -2.25 3; landmark delete 2; landmark target 1 on; undo; save " +
                                         (dir / "edited.json").string() + "; quit");
    ASSERT_EQ(again.exitCode, 0) << again.output;
    const fusion::Scene reopened = io::readScene(dir / "again.json");
    ASSERT_EQ(reopened.landmarks.size(), 5u);
    for (int k = 0; k < 5; ++k) {
        EXPECT_EQ(reopened.landmarks[k].reference, fitted.landmarks[k].reference);
        EXPECT_EQ(reopened.landmarks[k].moving, fitted.landmarks[k].moving);
        EXPECT_EQ(reopened.landmarks[k].phase, fitted.landmarks[k].phase);
        EXPECT_EQ(reopened.landmarks[k].target, fitted.landmarks[k].target);
    }
    const fusion::Scene edited = io::readScene(dir / "edited.json");
    ASSERT_EQ(edited.landmarks.size(), 4u) << "pair 2 deleted";
    EXPECT_EQ(edited.landmarks[0].reference, dvec3(1.5, -2.25, 3));
    EXPECT_FALSE(edited.landmarks[0].target) << "its target mark undone";
    EXPECT_EQ(edited.landmarks[1].reference, fitted.landmarks[2].reference);

    // Refused: a plane's point in another slice view, a point outside the MR.
    const auto outside = view(mr, setUp + "pick ref 2 180; quit");  // the axial view's margin
    EXPECT_EQ(outside.exitCode, 2) << outside.output;
    EXPECT_NE(outside.output.find("outside"), std::string::npos) << outside.output;
    const dvec2 ref0 = windowPixel(offPose, axial, 0, truth[0], truth[0]);
    const fs::path pending = dir / "pending.png";
    const auto wrongView = view(mr, setUp + "cursor " + number(truth[0].x) + " " + number(truth[0].y) + " " + number(truth[0].z) +
                                        "; pick ref " + number(ref0.x) + " " + number(ref0.y) + "; capture " + pending.string() +
                                        "; pick mod " + number(ref0.x) + " " + number(ref0.y) + "; quit");
    EXPECT_EQ(wrongView.exitCode, 2) << wrongView.output;
    EXPECT_NE(wrongView.output.find("in its plane view (plane:0)"), std::string::npos) << wrongView.output;
    // While its pair is being placed, the reference point is shown as pair 1's marker.
    EXPECT_LE(maxChannelDifference(io::readPng(pending).at(int(ref0.x), int(ref0.y)), annotations::ReferenceLandmarkColour), 8);
}
