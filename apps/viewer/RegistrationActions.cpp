// Viewer actions of issue 11: adding a modality (a plane, cine or volume file) to the open
// scene instead of replacing it, and the intensity registration of `phasecast register` as a
// button and a script command (the same fusion/registration code, every phase, warm-started).
#include "Options.h"
#include "viewer/Modality.h"
#include "viewer/ViewerState.h"

#include "fusion/DefaultScene.h"
#include "fusion/FanDetection.h"
#include "fusion/registration/PhaseRegistration.h"
#include "io/InputError.h"
#include "io/UserCalibration.h"
#include "io/dicom/FanSearchBox.h"
#include "io/scene/ScenePlaneCalibration.h"
#include "fusion/PlanePlacement.h"
#include "io/VolumeReader.h"

#include <cstdio>
#include <cstring>

namespace phasecast::app {

namespace fs = std::filesystem;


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
