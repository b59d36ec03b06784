// A tracked 2D ultrasound sequence as plain data: the frames (a VolumeSequence with
// dims.z == 1 whose geometry places pixels in the "Image" coordinate frame), and per frame its
// timestamp, image status and named transforms with their status, plus static transforms
// (the spatial calibration ImageToProbe) that hold for every frame.
//
// Transform names follow PLUS: "ProbeToTracker" is the matrix that maps Probe coordinates to
// Tracker coordinates, i.e. trackerFromProbe in this code's aFromB naming. Chains between any
// two coordinate frames are found through the named transforms, inverting where needed
// (TrackerToReference = inverse(ReferenceToTracker)).
#pragma once

#include "fusion/Math.h"
#include "fusion/VolumeSequence.h"

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace phasecast::fusion {

struct TrackedTransform {
    dmat4 toFromFrom{1.0};  // for "ProbeToTracker": trackerFromProbe
    bool ok = true;         // the tracker's status for this frame was OK
};

struct TrackedFrame {
    double timestampSeconds = 0.0;
    bool imageOk = true;
    std::map<std::string, TrackedTransform> transforms;  // by PLUS name, e.g. "ProbeToTracker"
    // The frame's other fields, as written (PLUS's custom frame fields: FrameNumber,
    // UnfilteredTimestamp, ...; a live recording's EcgSamples, EcgRPeaks, IgtlStatus1, IgtlString1).
    std::map<std::string, std::string> fields;
};

// One ECG sample of a live recording: its time (the sender's time base, as the frames') and value.
struct EcgSample {
    double seconds = 0.0;
    double millivolts = 0.0;
};

// Splits "ProbeToTracker" into {"Probe", "Tracker"}: at the one "To" followed by a capital
// letter, as PLUS does. Returns nullopt for names without exactly one such split.
std::optional<std::pair<std::string, std::string>> splitTransformName(const std::string& name);

class TrackedSequence {
public:
    VolumeSequence images;                            // one frame per TrackedFrame, dims.z == 1
    std::vector<TrackedFrame> frames;
    std::map<std::string, dmat4> staticTransforms;    // by name, e.g. "ImageToProbe" -> probeFromImage
    // A live recording's ECG (phasecast receive/view --record): every sample that arrived, and
    // the R peaks detected live, both in time order. Empty for other sequences.
    std::vector<EcgSample> ecg;
    std::vector<double> rPeakSeconds;

    // Names of all per-frame and static transforms, sorted.
    std::vector<std::string> transformNames() const;

    // toFromFrom for one frame, composed from named transforms; nullopt when no chain links
    // the two coordinate frames. `ok`, when given, is set to whether every link of the chain
    // had status OK in this frame (and the image itself is OK).
    std::optional<dmat4> transform(std::size_t frame, const std::string& from, const std::string& to,
                                   bool* ok = nullptr) const;

    // worldFromImage for a frame, where the world is the coordinate frame `world` (normally
    // "Reference", or "Tracker"): maps Image coordinates (pixels, via images.geometry for
    // index -> Image) into it.
    std::optional<dmat4> worldFromImage(std::size_t frame, const std::string& world = "Reference", bool* ok = nullptr) const;
    // worldFromIndex of frame's pixels: worldFromImage * imageFromIndex.
    std::optional<dmat4> worldFromIndex(std::size_t frame, const std::string& world = "Reference", bool* ok = nullptr) const;

    // How many frames have a complete chain Image -> world with every status OK.
    std::size_t okFrameCount(const std::string& world = "Reference") const;
};

}  // namespace phasecast::fusion
