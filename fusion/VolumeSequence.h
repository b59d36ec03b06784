// A sequence of images on one voxel grid (3D + time, or 2D + time with dims.z == 1): the
// frames of one modality, their geometry in the LPS world (mm) and the cardiac phase of each
// frame. Plain data: no OpenGL, no file format.
#pragma once

#include "fusion/Math.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace phasecast::fusion {

enum class ScalarType { UInt8, Int8, UInt16, Int16, Float32 };

std::size_t bytesPerScalar(ScalarType type);
const char* scalarTypeName(ScalarType type);
// The value a normalized texture of this type reads as 1.0 (255, 32767, ...); 1 for float.
double normalizedMax(ScalarType type);

// Where a voxel grid sits in the world: world = origin + direction * (spacing * index).
// Index (0,0,0) is the centre of the first voxel; direction columns are unit axes in LPS.
struct VolumeGeometry {
    ivec3 dims{1, 1, 1};
    dvec3 spacing{1.0, 1.0, 1.0};
    dvec3 origin{0.0, 0.0, 0.0};
    dmat3 direction{1.0};

    dmat4 worldFromIndex() const;
    // Texture coordinates in [0,1]^3 span the grid from the outer edge of the first voxel to
    // the outer edge of the last one: index = tex * dims - 0.5.
    dmat4 worldFromTexture() const;
    dmat4 textureFromWorld() const { return glm::inverse(worldFromTexture()); }
    std::size_t voxelCount() const;
    // Corner-to-corner world bounds of the voxel grid (voxel edges), min and max per axis.
    std::pair<dvec3, dvec3> worldBounds() const;
};

// Where the frame phases came from, for `phasecast info`.
enum class PhaseSource { EvenlySpaced, FileTiming, TriggerTime, Timestamps, AcdcInfo, Scene, MarkedRPeaks };
const char* phaseSourceName(PhaseSource source);

using FrameData = std::shared_ptr<const std::vector<std::byte>>;
// Where a reader takes the buffer of its next frame (`bytes` long; every byte is overwritten): a
// buffer the caller gives back for reuse (a frame whose texture has it already), or empty
// (or of another size) for a new one. Saves a progressive read the first touch of fresh pages.
using FrameBufferSource = std::function<std::shared_ptr<std::vector<std::byte>>(std::size_t bytes)>;

// How a reader read a file, for `phasecast info`: the path it took through the format
// ("NIfTI-2, qform (qfac -1)", "DICOM enhanced multi-frame"), the DICOM SOP class UID when the
// file has one, and notes on what it accepted without using (bytes after the data).
struct ReadReport {
    std::string path;
    std::string sopClassUid;
    std::vector<std::string> notes;
};

// The cardiac timing of a sequence's frames: where each frame falls in the cycle, how long the
// cycle and a frame last, and which frames are end-diastole and end-systole. One value, so that
// code deriving one sequence from another (a simulated plane, a calibrated clip) copies it whole.
struct CardiacTiming {
    // Cardiac phase of each frame in [0,1); same size as the sequence's frames.
    std::vector<double> framePhases;
    PhaseSource phaseSource = PhaseSource::EvenlySpaced;
    // Duration of one frame in ms when the file stores it (0 = unknown).
    double frameTimeMs = 0.0;
    // The cardiac cycle (ms) framePhases are fractions of, where the file's timing gives one
    // (0 = none: the phases are evenly spaced over a cycle of unknown length). cycleAssumed: the
    // file gives frame times but no heart rate, nominal interval, trigger times or R waves, so
    // nothing says the clip is one beat; cycleMs is then the clip's own length taken as one cycle.
    double cycleMs = 0.0;
    bool cycleAssumed = false;
    // End-diastole / end-systole frame indices (0-based) when the data says so, else -1.
    int endDiastoleFrame = -1;
    int endSystoleFrame = -1;

    bool operator==(const CardiacTiming&) const = default;
};

// The timing is a base rather than a member so that its fields keep their names on the sequence
// (seq.framePhases, read in some 400 places); timing() is the whole value, to copy or compare.
class VolumeSequence : public CardiacTiming {
public:
    VolumeGeometry geometry;
    ScalarType scalarType = ScalarType::UInt8;
    int components = 1;  // 1 (scalar) or 3/4 (RGB/RGBA colour, UInt8)
    // physical value = raw * rescaleSlope + rescaleIntercept (NIfTI scl_*, DICOM rescale)
    double rescaleSlope = 1.0;
    double rescaleIntercept = 0.0;
    std::vector<FrameData> frames;
    // False when the file gives no pixel size (uncalibrated ultrasound, plain videos): spacing is 1 mm.
    bool spatiallyCalibrated = true;
    ReadReport readReport;
    // Frames a read could not give: a 4D file cut short after some of its frames, kept open with
    // the frames it had (the viewer). Their entries stay empty and are never drawn from another
    // frame: frameAt() leaves the layer out at their phases, the annotations and the timeline
    // say so, and a capture of one fails (issue 22). Ascending; empty when every frame is in or
    // still arriving. missingReason: why (the reader's error), for those messages.
    std::vector<std::size_t> missingFrames;
    std::string missingReason;

    CardiacTiming& timing() { return *this; }
    const CardiacTiming& timing() const { return *this; }
    std::size_t frameCount() const { return frames.size(); }
    std::size_t bytesPerFrame() const;
    bool isPlanar() const { return geometry.dims.z == 1; }
    bool frameMissing(std::size_t k) const;

    // Physical value (after rescale) of component c of voxel i of frame f.
    double value(std::size_t frame, std::size_t voxel, int component = 0) const;
    // Minimum and maximum physical value over all frames (computed on first call; over the
    // frames on the host while some are not).
    std::pair<double, double> valueRange() const;

    // Gives every frame evenly spaced phases k / n over one cycle of unknown length (cycleMs 0).
    void setEvenPhases();
    // Checks the invariants (frame sizes, phases, positive finite spacing, orthonormal
    // direction); throws std::invalid_argument naming the field.
    void validate() const;
    // The same but for the frames' data: what a sequence read frame by frame is checked for
    // before its first frame is in (frames sized, their entries still empty).
    void validateHeader() const;

private:
    mutable bool rangeValid_ = false;
    mutable std::pair<double, double> range_{0.0, 0.0};
};

}  // namespace phasecast::fusion
