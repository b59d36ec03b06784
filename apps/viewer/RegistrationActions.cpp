// Viewer actions of issue 11: adding a modality (a plane, cine or volume file) to the open
// scene instead of replacing it, and the intensity registration of `phasecast register` as a
// button and a script command (the same fusion/registration code, every phase, warm-started).
#include "Options.h"
#include "viewer/Modality.h"
#include "viewer/ViewerState.h"

#include "fusion/Clipping.h"
#include "fusion/DefaultScene.h"
#include "fusion/FanDetection.h"
#include "fusion/registration/PhaseRegistration.h"
#include "io/InputError.h"
#include "io/UserCalibration.h"
#include "io/dicom/FanSearchBox.h"
#include "io/scene/ScenePlaneCalibration.h"
#include "fusion/PlanePlacement.h"
#include "io/VolumeReader.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace phasecast::app {

namespace fs = std::filesystem;


namespace {
// Whether the user cut the MR open already: the cut a short-axis stack opens with
// (fusion::acquiredSliceCut) is not theirs and gives way to a plane's.
bool cutByTheUser(const ViewerState& s) {
    const fusion::LayerClipping& c = s.scene.volumes[0].clipping;
    if (c.planes.empty()) return false;
    const std::optional<fusion::ClipPlane> opening = fusion::acquiredSliceCut(*s.scene.volumes[0].sequence, s.home);
    return !(opening && c.planes.size() == 1 && glm::distance(c.planes[0].point, opening->point) < 1e-9 &&
             glm::distance(c.planes[0].normal, opening->normal) < 1e-9);
}

// A plane added inside the MR is hidden in 3D by the MR's opaque tissue: the MR is cut open along
// it (as the script's `cut` does), unless the user cut it already or the plane lies outside it
// (not placed yet), where a cut would only hide half the heart (issue 22).
void cutReferenceOpenAtAddedPlane(ViewerState& s) {
    fusion::VolumeLayer& mr = s.scene.volumes[0];
    const std::size_t plane = s.scene.planes.size() - 1;
    const fusion::SceneFrame frame = fusion::frameAt(s.scene, s.clock.phase());
    if (cutByTheUser(s) || frame.volumes.empty() || frame.volumes[0].layer != 0) return;
    const auto shown = std::find_if(frame.planes.begin(), frame.planes.end(), [&](const fusion::PlaneAtPhase& p) { return p.layer == plane; });
    if (shown == frame.planes.end()) return;
    const dvec3 inMr = transformPoint(frame.volumes[0].textureFromWorld, transformPoint(shown->worldFromTexture, dvec3(0.5)));
    if (glm::any(glm::lessThan(inMr, dvec3(0.0))) || glm::any(glm::greaterThan(inMr, dvec3(1.0)))) return;
    mr.clipping.planes = {fusion::clipAlongPlane(s.scene, plane, s.clock.phase(), s.scene.camera.eye)};
    s.report("the MR is cut open along " + s.scene.planes[plane].name + " so that it shows in 3D (Modalities panel: remove its own clip plane to close it)");
}
}  // namespace

void addModality(ViewerState& s, const fs::path& file) {
    if (s.scene.volumes.empty()) throw io::InputError(file, "", "open a reference volume (the MR) before adding modalities");
    auto seq = std::make_shared<fusion::VolumeSequence>(io::readVolumeSequence(file));
    const std::string name = file.stem().stem().string();  // "echo.nii.gz" -> "echo"
    const std::string source = fs::absolute(file).lexically_normal().string();
    const bool calibrated = seq->spatiallyCalibrated;
    if (seq->isPlanar()) {
        fusion::PlaneLayer p;
        p.name = name;
        p.source = source;
        p.images = std::move(seq);
        // Without a scale of its own: the assumed cardiac depth (io/UserCalibration.h).
        io::applyPlaneCalibration(p, io::rPeakTargetPhase(s.scene));
        // The fan from the pixels at that scale (the burnt-in text and ECG stay out), inside the
        // DICOM ultrasound region where the file has one; the non-zero rule otherwise.
        io::detectPlaneFan(p);
        s.scene.planes.push_back(std::move(p));
        // A file that does not place the plane: centred on the cursor, in the MR's acquired plane.
        std::string where;
        if (fusion::needsPlacement(s.scene.planes.back())) {
            fusion::placePlaneAtCursor(s.scene, s.scene.planes.size() - 1, fusion::EchoView::Acquired);
            s.adjust.echoViews[s.scene.planes.size() - 1] = fusion::EchoView::Acquired;
            where = "; placed on the cursor in the MR's acquired slice plane (Modalities panel: echo view)";
        }
        cutReferenceOpenAtAddedPlane(s);
        // Where the scale came from (a warning when there is none: the calibration panel asks for it).
        const fusion::PlaneLayer& added = s.scene.planes.back();
        s.report("added " + name + where + "; " + io::pixelScaleNote(added), io::lacksPixelScale(added));
        return;
    } else {
        fusion::Scene one = fusion::sceneForVolume(seq, name, source);
        s.scene.volumes.push_back(std::move(one.volumes[0]));
    }
    s.report("added " + name + (calibrated ? "" : " (warning: no voxel size in the file, shown at 1 mm per voxel)"));
}

void registerModality(ViewerState& s, std::size_t m, fusion::RegistrationMetric metric) {
    if (s.arriving) {  // the MR's frames are still being read: the metric would see some of them
        s.report("registration waits until every frame of the MR is read", true);
        return;
    }
    if (m == 0 || m >= modalityCount(s.scene)) throw UsageError("register: pick a modality other than the reference");
    const ModalityRef ref = modalityAt(s.scene, m);
    const fusion::MovingLayer layer{ref.plane, ref.index};
    fusion::IntensityRegistrationOptions options;
    fusion::LayerRegistration result;
    try {
        options = fusion::layerRegistrationOptions(s.scene, layer, metric);
        result = fusion::registerLayer(s.scene, layer, {}, std::nullopt, options);
    } catch (const std::invalid_argument& e) {
        throw io::InputError(*fieldsOf(s.scene, m).name, "", e.what());
    }
    *fieldsOf(s.scene, m).registration = result.registration;
    double before = 0.0, after = 0.0, seconds = 0.0;
    std::size_t refused = 0;
    for (const auto& r : result.results) {
        before += r.fit.metricBefore, after += r.fit.metricAfter, seconds += r.fit.seconds;
        refused += !r.applied;
    }
    const double n = double(std::max<std::size_t>(result.results.size(), 1));
    char text[256];
    std::snprintf(text, sizeof text, "registered %s over %zu phases (%s): metric %.4f -> %.4f, %.2f s per phase", fieldsOf(s.scene, m).name->c_str(),
                  result.results.size(), fusion::registrationMetricName(metric), before / n, after / n, seconds / n);
    if (refused > 0) {
        // The verdict of the first refused key says why (fusion/registration/RegistrationVerdict).
        for (const auto& r : result.results)
            if (!r.applied) {
                const std::string why = r.fit.verdict.summary(r.fit.translationMm, r.fit.rotationDegrees, options.verdict);
                std::snprintf(text + std::strlen(text), sizeof text - std::strlen(text), "; %zu poor key(s) NOT applied (%s)", refused,
                              why.c_str());
                break;
            }
    }
    s.report(text, refused > 0);
}

}  // namespace phasecast::app
