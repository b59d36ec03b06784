#include "io/UserCalibration.h"

#include "io/FramePhases.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace phasecast::io {

namespace {
void checkPeaks(int frameCount, const std::vector<int>& peaks) {
    for (std::size_t i = 0; i < peaks.size(); ++i) {
        if (peaks[i] < 0 || peaks[i] >= frameCount)
            throw std::invalid_argument("R-peak frame " + std::to_string(peaks[i]) + " is not a frame of the cine (0-" +
                                        std::to_string(frameCount - 1) + ")");
        if (i > 0 && !(peaks[i] > peaks[i - 1])) throw std::invalid_argument("R-peak frames must be strictly ascending");
    }
}
}  // namespace

std::vector<double> markedRPeakPhases(int frameCount, const std::vector<int>& rPeakFrames, double endDiastolePhase) {
    checkPeaks(frameCount, rPeakFrames);
    if (rPeakFrames.empty()) return {};
    std::vector<double> times, peaks(rPeakFrames.begin(), rPeakFrames.end());
    for (int k = 0; k < frameCount; ++k) times.push_back(double(k));
    // One peak: the cine is one cycle, so the next R comes a cine's length later.
    if (peaks.size() == 1) peaks.push_back(peaks[0] + double(frameCount));
    std::vector<double> phases = phasesFromRPeaks(times, peaks);
    for (double& p : phases) {
        p += endDiastolePhase;
        p -= std::floor(p);
        if (!(p >= 0.0 && p < 1.0)) p = 0.0;  // rounding up to 1.0
    }
    return phases;
}

int markedBeatCount(int frameCount, const std::vector<int>& rPeakFrames) {
    checkPeaks(frameCount, rPeakFrames);
    if (rPeakFrames.size() <= 1) return int(rPeakFrames.size());
    return int(rPeakFrames.size()) - 1;
}

std::vector<std::size_t> markedBeatFrames(int frameCount, const std::vector<int>& rPeakFrames, int beat) {
    const int beats = markedBeatCount(frameCount, rPeakFrames);
    if (beat < 0 || beat >= beats)
        throw std::invalid_argument("beat " + std::to_string(beat) + " is not marked (" +
                                    (beats == 0 ? std::string("no R peaks") : "beats 0-" + std::to_string(beats - 1)) + ")");
    std::vector<std::size_t> frames;
    const int first = rPeakFrames.size() == 1 ? 0 : rPeakFrames[std::size_t(beat)];
    const int end = rPeakFrames.size() == 1 ? frameCount : rPeakFrames[std::size_t(beat) + 1];
    for (int k = first; k < end; ++k) frames.push_back(std::size_t(k));
    return frames;
}

const fusion::VolumeSequence* imagesAsRead(const fusion::PlaneLayer& layer) {
    return layer.sourceImages ? layer.sourceImages.get() : layer.images.get();
}

void applyPlaneCalibration(fusion::PlaneLayer& layer, double endDiastolePhase) {
    if (!layer.sourceImages) layer.sourceImages = layer.images;
    if (!layer.sourceImages) throw std::invalid_argument("the plane has no images");
    const fusion::PlaneCalibration& c = layer.calibration;
    const fusion::VolumeSequence& read = *layer.sourceImages;
    const double assumed = lacksPixelScale(layer) ? assumedMmPerPixel(read.geometry.dims.y) : 0.0;
    if (!c.any() && assumed == 0.0) {
        layer.images = layer.sourceImages;
        layer.sourceImages.reset();
        return;
    }
    if (c.mmPerPixel < 0.0 || !std::isfinite(c.mmPerPixel)) throw std::invalid_argument("the pixel size must be positive");
    if (c.mmPerPixel > 0.0 && layer.tracking.enabled)
        throw std::invalid_argument("a tracked plane's pixel size is in its PLUS transforms (ImageToProbe)");
    auto out = std::make_shared<fusion::VolumeSequence>(read);
    if (c.mmPerPixel > 0.0) out->geometry.spacing.x = out->geometry.spacing.y = c.mmPerPixel;
    else if (assumed > 0.0) out->geometry.spacing.x = out->geometry.spacing.y = assumed;
    if (!c.rPeakFrames.empty()) {
        if (layer.worldFromImage.size() > 1 || layer.tracking.enabled)
            throw std::invalid_argument("R peaks are marked on cines with one pose for all frames (a tracked sequence has its "
                                        "own timestamps)");
        const int n = int(read.frameCount());
        const std::vector<double> phases = markedRPeakPhases(n, c.rPeakFrames, endDiastolePhase);
        const std::vector<std::size_t> beat = markedBeatFrames(n, c.rPeakFrames, c.beat);
        out->frames.clear();
        out->framePhases.clear();
        for (std::size_t k : beat) {
            out->frames.push_back(read.frames[k]);
            out->framePhases.push_back(phases[k]);
        }
        out->phaseSource = fusion::PhaseSource::MarkedRPeaks;
        out->cycleMs = 0.0;  // the marks give phases, not the beat's length in ms
        out->cycleAssumed = false;
        // The beat starts at its R peak (end-diastole) where it has one; systole is not marked.
        out->endDiastoleFrame = c.rPeakFrames.size() == 1 ? c.rPeakFrames[0] : 0;
        out->endSystoleFrame = -1;
    }
    out->validate();
    layer.images = std::move(out);
}

bool lacksPixelScale(const fusion::PlaneLayer& layer) {
    const fusion::VolumeSequence* read = imagesAsRead(layer);
    return read && !read->spatiallyCalibrated && !layer.tracking.enabled && !(layer.calibration.mmPerPixel > 0.0);
}

std::string pixelScaleNote(const fusion::PlaneLayer& layer) {
    const fusion::VolumeSequence* read = imagesAsRead(layer);
    char text[640];
    if (!read) return layer.name + ": no images";
    const int rows = read->geometry.dims.y;
    if (layer.calibration.mmPerPixel > 0.0)
        std::snprintf(text, sizeof text, "%s: pixel size entered by the user: %.4f mm per pixel (image depth %.1f mm)",
                      layer.name.c_str(), layer.calibration.mmPerPixel, rows * layer.calibration.mmPerPixel);
    else if (layer.tracking.enabled)
        std::snprintf(text, sizeof text, "%s: pixel size from the PLUS calibration (ImageToProbe)", layer.name.c_str());
    else if (read->spatiallyCalibrated)
        std::snprintf(text, sizeof text, "%s: pixel size from the file: %.4f x %.4f mm per pixel", layer.name.c_str(),
                      read->geometry.spacing.x, read->geometry.spacing.y);
    else
        std::snprintf(text, sizeof text,
                      "warning: %s has no pixel size (no DICOM Pixel Spacing, no ultrasound region (0018,6011) in cm, no "
                      "PLUS calibration): shown at an assumed image depth of %.0f mm, a typical adult echo depth (%.4f mm per "
                      "pixel over %d rows), until you enter mm per pixel or the image depth",
                      layer.name.c_str(), kAssumedImageDepthMm, assumedMmPerPixel(rows), rows);
    return text;
}

std::vector<std::string> pixelScaleWarnings(const fusion::Scene& scene) {
    std::vector<std::string> warnings;
    for (const fusion::PlaneLayer& p : scene.planes)
        if (lacksPixelScale(p)) warnings.push_back(pixelScaleNote(p));
    return warnings;
}

}  // namespace phasecast::io
