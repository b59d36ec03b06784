// The user's calibration of ultrasound planes in the viewer (Adjustment.h): the pixel size or
// image depth of a plane without a scale, R peaks marked on the cine's frames and the beat that
// plays; the panel that shows where each plane's scale and timing come from.
#include "viewer/Adjustment.h"

#include "viewer/Modality.h"
#include "viewer/ViewerState.h"

#include "Options.h"
#include "fusion/FanDetection.h"
#include "fusion/PlanePlacement.h"
#include "io/dicom/FanSearchBox.h"
#include "fusion/PhaseMapping.h"
#include "io/InputError.h"
#include "io/UserCalibration.h"
#include "io/scene/ScenePlaneCalibration.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace phasecast::app {

namespace {

fusion::PlaneLayer& planeOf(ViewerState& s, std::size_t m) {
    const ModalityRef ref = modalityAt(s.scene, m);
    if (m >= modalityCount(s.scene) || !ref.plane) throw UsageError("modality " + std::to_string(m) + " is not an ultrasound plane");
    return s.scene.planes[ref.index];
}

// Applies the plane's calibration; a value that does not fit is refused and the old one kept.
void apply(ViewerState& s, fusion::PlaneLayer& p, const fusion::PlaneCalibration& before) {
    try {
        io::applyPlaneCalibration(p, io::rPeakTargetPhase(s.scene));
    } catch (const std::invalid_argument& e) {
        p.calibration = before;
        io::applyPlaneCalibration(p, io::rPeakTargetPhase(s.scene));
        throw io::InputError(p.name, "", e.what());
    }
}

// The frame of the images as read that the plane shows now.
int sourceFrameShown(const ViewerState& s, const fusion::PlaneLayer& p, std::size_t plane) {
    std::size_t shown = 0;
    for (const fusion::PlaneAtPhase& a : s.currentFrame().planes)
        if (a.layer == plane) shown = a.frames.weight < 0.5 ? a.frames.a : a.frames.b;
    const fusion::VolumeSequence* read = io::imagesAsRead(p);
    const auto& peaks = p.calibration.rPeakFrames;
    if (peaks.empty()) return int(shown);
    const std::vector<std::size_t> beat = io::markedBeatFrames(int(read->frameCount()), peaks, p.calibration.beat);
    return int(beat.at(std::min(shown, beat.size() - 1)));
}

bool timingFromUser(const fusion::PlaneLayer& p) {
    const fusion::VolumeSequence* read = io::imagesAsRead(p);
    return read && read->frameCount() > 1 && p.worldFromImage.size() <= 1 && !p.tracking.enabled &&
           (read->phaseSource == fusion::PhaseSource::EvenlySpaced || read->phaseSource == fusion::PhaseSource::FileTiming ||
            !p.calibration.rPeakFrames.empty());
}

}  // namespace

void setPixelSize(ViewerState& s, std::size_t m, double mmPerPixel) {
    fusion::PlaneLayer& p = planeOf(s, m);
    if (!(mmPerPixel >= 0.0 && mmPerPixel < 1000.0)) throw io::InputError(p.name, "mm per pixel", "expected a pixel size in (0, 1000) mm, or 0 for the file's");
    const fusion::PlaneCalibration before = p.calibration;
    const double oldMm = p.images->geometry.spacing.y;
    const fusion::Sector* fan = p.sector == fusion::SectorMode::Fan ? &p.fan : nullptr;
    const dvec3 oldCentre = fusion::placementCentre(p.images->geometry, fan);  // image mm, at the old scale
    p.calibration.mmPerPixel = mmPerPixel;
    apply(s, p, before);
    // The fan is kept in pixels: its radii scale with them (its apex and angles are in pixels already).
    const double ratio = p.images->geometry.spacing.y / oldMm;
    if (p.sector == fusion::SectorMode::Fan && ratio != 1.0) {
        p.fan.nearMm *= ratio;
        if (p.fan.farMm < 1e8) p.fan.farMm *= ratio;
    }
    // A plane with one pose keeps its fan's centre (the image's without a fan) where it was: the
    // picture grows or shrinks in place instead of about its corner pixel.
    if (p.worldFromImage.size() == 1) {
        const dvec3 shift = dmat3(p.worldFromImage[0]) * (oldCentre - fusion::placementCentre(p.images->geometry, fan));
        p.worldFromImage[0][3] += dvec4(shift, 0.0);
    }
    s.report(io::pixelScaleNote(p), io::lacksPixelScale(p));
}

void setEchoView(ViewerState& s, std::size_t m, fusion::EchoView view) {
    fusion::PlaneLayer& p = planeOf(s, m);
    if (p.tracking.enabled || p.worldFromImage.size() > 1)
        throw io::InputError(p.name, "echo view", "a tracked plane is placed by its tracking");
    fusion::placePlaneAtCursor(s.scene, modalityAt(s.scene, m).index, view);
    s.adjust.echoViews[modalityAt(s.scene, m).index] = view;
    s.report(p.name + ": laid out in the " + fusion::echoViewName(view) + " view, centred on the cursor");
}

void markRPeak(ViewerState& s, std::size_t m, std::optional<int> frame) {
    fusion::PlaneLayer& p = planeOf(s, m);
    const int k = frame ? *frame : sourceFrameShown(s, p, modalityAt(s.scene, m).index);
    const fusion::PlaneCalibration before = p.calibration;
    auto& peaks = p.calibration.rPeakFrames;
    if (std::find(peaks.begin(), peaks.end(), k) == peaks.end()) {
        peaks.push_back(k);
        std::sort(peaks.begin(), peaks.end());
    }
    // The beat that played stays the one played where it still exists.
    p.calibration.beat = std::clamp(p.calibration.beat, 0, std::max(0, int(peaks.size()) - 2));
    apply(s, p, before);
    s.report(p.name + ": R peak at frame " + std::to_string(k) + " (" + std::to_string(peaks.size()) + " marked, beat " +
             std::to_string(p.calibration.beat) + " plays)");
}

void clearRPeaks(ViewerState& s, std::size_t m) {
    fusion::PlaneLayer& p = planeOf(s, m);
    const fusion::PlaneCalibration before = p.calibration;
    p.calibration.rPeakFrames.clear();
    p.calibration.beat = 0;
    apply(s, p, before);
    s.report(p.name + ": R peaks cleared, frames evenly spaced over one cycle again");
}

void chooseBeat(ViewerState& s, std::size_t m, int beat) {
    fusion::PlaneLayer& p = planeOf(s, m);
    const fusion::PlaneCalibration before = p.calibration;
    p.calibration.beat = beat;
    apply(s, p, before);
    s.report(p.name + ": beat " + std::to_string(beat) + " plays");
}

std::optional<double> markedRPeakPhase(const ViewerState& s, std::size_t m) {
    const ModalityRef ref = modalityAt(s.scene, m);
    if (m >= modalityCount(s.scene) || !ref.plane || s.scene.planes[ref.index].calibration.rPeakFrames.empty()) return std::nullopt;
    return io::rPeakTargetPhase(s.scene);
}

void drawCalibrationPanel(ViewerState& s) {
    if (s.scene.planes.empty()) {
        ImGui::TextDisabled("no ultrasound plane");
        return;
    }
    for (std::size_t i = 0; i < s.scene.planes.size(); ++i) {
        fusion::PlaneLayer& p = s.scene.planes[i];
        if (!p.images) continue;
        const std::size_t m = s.scene.volumes.size() + i;
        ImGui::PushID(int(i));
        ImGui::Separator();
        ImGui::TextUnformatted(p.name.c_str());
        ImGui::PushTextWrapPos(0.0f);
        if (io::lacksPixelScale(p)) ImGui::TextColored(ImVec4(1, 0.75f, 0.3f, 1), "%s", io::pixelScaleNote(p).c_str());
        else ImGui::TextDisabled("%s", io::pixelScaleNote(p).c_str());
        ImGui::PopTextWrapPos();
        const int rows = p.images->geometry.dims.y;
        // A scale from the file can be overridden, tucked away; a missing one is asked for.
        const bool ask = io::lacksPixelScale(p) || p.calibration.mmPerPixel > 0.0;
        if (ask || ImGui::TreeNode("enter another scale")) {
        ImGui::SetNextItemWidth(90);
        ImGui::InputFloat("mm per pixel", &s.adjust.mmPerPixel, 0.0f, 0.0f, "%.4f");
        ImGui::SameLine();
        // Sizes from the form must be positive (0 would mean "the file's scale").
        if (ImGui::Button("set##mm")) guarded(s, [&] { setPixelSize(s, m, s.adjust.mmPerPixel > 0.0f ? s.adjust.mmPerPixel : -1.0); });
        ImGui::SetNextItemWidth(90);
        ImGui::InputFloat("image depth (mm)", &s.adjust.depthMm, 0.0f, 0.0f, "%.1f");
        ImGui::SameLine();
        // Depth = rows x mm per pixel: the depth the scanner shows on its ruler.
        if (ImGui::Button("set##depth"))
            guarded(s, [&] { setPixelSize(s, m, s.adjust.depthMm > 0.0f ? double(s.adjust.depthMm) / std::max(rows, 1) : -1.0); });
        if (p.calibration.mmPerPixel > 0.0) {
            ImGui::SameLine();
            if (ImGui::Button("file's scale")) guarded(s, [&] { setPixelSize(s, m, 0.0); });
        }
        if (!ask) ImGui::TreePop();
        }
        if (ImGui::Button(p.sector == fusion::SectorMode::Fan ? "detect the fan again" : "detect the fan")) {
            // From the frames at their scale, in the DICOM region (fusion/FanDetection); the whole
            // image when nothing varies.
            const bool found = io::detectPlaneFan(p);
            if (!found) p.sector = fusion::SectorMode::Fan, p.fan = fusion::Sector{};
            s.report(p.name + (found ? ": fan detected" : ": no fan found in the frames; the fan covers the image"));
        }
        if (p.sector == fusion::SectorMode::Fan) {
            const dvec2 apex = fusion::fanApex(p.fan, {p.images->geometry.dims.x, rows});
            const std::string far = p.fan.farMm > 1e8 ? std::string("the image's edge") : std::to_string(int(p.fan.farMm)) + " mm";
            ImGui::TextWrapped("fan: apex (%.0f, %.0f) px, edges at %.1f and %.1f deg, from %.1f mm to %s", apex.x, apex.y,
                               fusion::leftEdgeDegrees(p.fan), fusion::rightEdgeDegrees(p.fan), p.fan.nearMm, far.c_str());
        }
        ImGui::PopID();
    }
    ImGui::Checkbox("edit the fan with handles in plane views", &s.adjust.editFan);
    ImGui::Checkbox("move / rotate handles in slice views", &s.adjust.handles);
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("drag the square to move the selected modality, the ring to rotate it about the cursor; or "
                        "Ctrl+drag (move), Ctrl+Shift+drag (rotate) anywhere in a slice view");
    ImGui::PopTextWrapPos();
}

// The R-peak row of the playback panel: for each cine without R-wave timing of its own (evenly
// spaced frames, or frame times without R waves: the reader's FileTiming covers both).
void drawRPeakControls(ViewerState& s) {
    for (std::size_t i = 0; i < s.scene.planes.size(); ++i) {
        fusion::PlaneLayer& p = s.scene.planes[i];
        if (!timingFromUser(p)) continue;
        const std::size_t m = s.scene.volumes.size() + i;
        const int n = int(io::imagesAsRead(p)->frameCount());
        ImGui::PushID(int(1000 + i));
        const auto& peaks = p.calibration.rPeakFrames;
        ImGui::PushTextWrapPos(0.0f);
        if (peaks.empty() && io::imagesAsRead(p)->phaseSource == fusion::PhaseSource::EvenlySpaced) {
            ImGui::TextColored(ImVec4(1, 0.75f, 0.3f, 1), "%s: no frame times or R waves: mark the R peak(s)", p.name.c_str());
        } else if (peaks.empty()) {
            ImGui::TextDisabled("%s: frame times, no R waves: R peaks marked here place its beats", p.name.c_str());
        } else {
            std::string list;
            for (int k : peaks) list += (list.empty() ? "" : ", ") + std::to_string(k);
            ImGui::Text("%s: R at frame %s of %d", p.name.c_str(), list.c_str(), n);
        }
        ImGui::PopTextWrapPos();
        if (ImGui::Button("mark R here")) guarded(s, [&] { markRPeak(s, m, std::nullopt); });
        if (!peaks.empty()) {
            ImGui::SameLine();
            if (ImGui::Button("clear R")) guarded(s, [&] { clearRPeaks(s, m); });
        }
        const int beats = io::markedBeatCount(n, peaks);
        if (beats > 1) {
            ImGui::SameLine();
            int beat = p.calibration.beat;
            ImGui::SetNextItemWidth(80);
            if (ImGui::SliderInt("beat", &beat, 0, beats - 1)) guarded(s, [&] { chooseBeat(s, m, beat); });
        }
        ImGui::PopID();
    }
}

}  // namespace phasecast::app
