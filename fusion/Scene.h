// The scene: every modality (the reference MR volume sequence first, then 3D ultrasound
// volumes and 2D ultrasound planes), their display settings and registrations, the camera,
// clip planes, crop box, render settings and playback. Plain data; `render` draws it.
#pragma once

#include "fusion/Camera.h"
#include "fusion/ColourMap.h"
#include "fusion/Landmarks.h"
#include "fusion/Measurements.h"
#include "fusion/Registration.h"
#include "fusion/Sector.h"
#include "fusion/TransferFunction.h"
#include "fusion/VolumeSequence.h"
#include "fusion/Workspace.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace phasecast::fusion {

// Keeps the half-space the normal points into: dot(x - point, normal) >= 0.
struct ClipPlane {
    dvec3 point{0.0};
    dvec3 normal{1.0, 0.0, 0.0};
    bool enabled = true;
    bool operator==(const ClipPlane&) const = default;
};

// An axis-aligned box in the reference world; outside it nothing is drawn.
struct CropBox {
    dvec3 lo{-1e9};
    dvec3 hi{1e9};
    bool enabled = false;
    bool operator==(const CropBox&) const = default;
};

// Clip planes and a crop box that apply to one layer alone, on top of the scene's: the MR can be
// cut open along an ultrasound plane while the plane itself stays whole.
struct LayerClipping {
    std::vector<ClipPlane> planes;
    CropBox cropBox;
    bool any() const;  // an enabled plane or an enabled crop box
    bool operator==(const LayerClipping&) const = default;
};

// Blinn-Phong gradient shading of one volume layer, lit by a headlight (a directional light
// along the view direction). Gradients are central differences of the voxel grid taken into
// world space, so they are right for anisotropic and oblique volumes.
struct Shading {
    bool enabled = false;
    double ambient = 0.35;
    double diffuse = 0.65;
    double specular = 0.2;
    double shininess = 32.0;
    bool operator==(const Shading&) const = default;
};

// What a 3D view shows along each ray: the composited optical model, or the maximum or minimum
// of each volume's values (MIP, MinIP), classified by its transfer function.
enum class RenderMode { Composite, MaximumIntensity, MinimumIntensity };

// How the samples of overlapping volumes combine at one point of a ray.
enum class OverlapMode {
    Composite,   // opacities combine as independent absorbers, colours weighted by opacity
    MaxOpacity,  // the most opaque sample wins
};

struct RenderSettings {
    double stepScale = 0.5;              // ray step as a fraction of the finest voxel spacing
    double terminationOpacity = 0.99;    // early ray termination
    bool jitter = false;                 // seeded per-pixel offset of the first sample
    std::uint32_t jitterSeed = 1;
    dvec3 background{0.0, 0.0, 0.0};
    OverlapMode overlap = OverlapMode::Composite;
    // Leap over bricks whose voxels all classify as transparent (fusion::BrickGrid). The
    // samples taken are the same ones the full march would take where anything is visible.
    bool skipEmptySpace = true;
    RenderMode mode = RenderMode::Composite;
    bool operator==(const RenderSettings&) const = default;
};

struct Playback {
    double bpm = 60.0;
    std::vector<double> rPeaks;  // seconds; overrides bpm when non-empty
    double speed = 1.0;
    bool loop = true;
    bool playing = true;
    double phase = 0.0;
    // End-diastole / end-systole set by the user (cardiac phases); they override the data's.
    std::optional<double> endDiastolePhase, endSystolePhase;
    bool operator==(const Playback&) const = default;
};

struct VolumeLayer {
    std::string name;
    std::string source;  // file it came from (absolute once read; scene files store it relative)
    std::shared_ptr<const VolumeSequence> sequence;
    TransferFunction transferFunction;
    double opacity = 1.0;
    bool visible = true;
    bool interpolateTime = false;
    Registration registration;
    Shading shading;
    LayerClipping clipping;
    bool operator==(const VolumeLayer&) const = default;
};

// Which pixels of a 2D ultrasound frame are part of the scan (the fan): derived from the frame
// (its non-zero region, closed over speckle holes), every pixel, or an explicit fan geometry.
enum class SectorMode { NonZero, All, Fan };

// Per-frame poses read from a tracked (PLUS) sequence: worldFromImage = world <- Image through
// the sequence's transforms and the calibration. Kept so that a saved scene says "tracked"
// instead of a matrix per frame.
struct PoseTracking {
    bool enabled = false;
    std::string calibration;          // PLUS device-set XML or transform file with probeFromImage
    std::string world = "Reference";  // the coordinate frame the poses map into
    bool operator==(const PoseTracking&) const = default;
};

// What the user gave a plane whose images carry no pixel scale or no cardiac timing of their
// own (issue 11); io/UserCalibration.h applies it to the images as read.
struct PlaneCalibration {
    double mmPerPixel = 0.0;       // square pixels of this size; 0: the images' own scale
    std::vector<int> rPeakFrames;  // frames of the images as read with an R peak, ascending
    int beat = 0;                  // the marked beat that plays: 0 is from the first R peak to the second
    bool any() const { return mmPerPixel > 0.0 || !rPeakFrames.empty(); }
    bool operator==(const PlaneCalibration&) const = default;
};

struct PlaneLayer {
    std::string name;
    std::string source;
    PoseTracking tracking;
    std::shared_ptr<const VolumeSequence> images;  // 2D frames (dims.z == 1)
    // Per-frame pose in the modality world (tracked probes), or one for all, or none.
    std::vector<dmat4> worldFromImage;
    double window = 0.0, level = 0.0;  // window 0 = the full value range
    ColorMap colorMap = ColorMap::Gray;
    SectorMode sector = SectorMode::NonZero;
    Sector fan;  // the scan sector when sector == SectorMode::Fan (apex in pixels, angles, depths in mm)
    double opacity = 0.8;
    bool visible = true;
    bool interpolateTime = false;
    Registration registration;
    LayerClipping clipping;
    PlaneCalibration calibration;
    // The images as read, when `calibration` made `images` from them (scaled, one beat); null
    // otherwise.
    std::shared_ptr<const VolumeSequence> sourceImages;
    bool operator==(const PlaneLayer&) const = default;
};

struct Scene {
    // 2: the review workspace (layout, views, cursor, slice styles); 1 still loads.
    static constexpr int Version = 2;
    std::vector<VolumeLayer> volumes;  // volumes[0] is the reference modality
    std::vector<PlaneLayer> planes;
    Camera camera;
    std::vector<ClipPlane> clipPlanes;
    CropBox cropBox;
    RenderSettings render;
    Playback playback;
    Workspace workspace;  // layout, views, cursor and slice styles of the review workspace
    std::vector<SceneLandmark> landmarks;  // registration landmark pairs, with their phase
    std::vector<Measurement> measurements;  // distances and angles (fusion/Measurements.h)
    // Every field, the data compared by identity (the same sequence objects): scene files and
    // tests compare settings this way, with the data pointers cleared.
    bool operator==(const Scene&) const = default;

    // What worldBounds() bounds of each volume: its whole grid, or its voxels that carry signal
    // over its frames (fusion/VolumePadding.h signalBounds: a 3D ultrasound sector without its
    // zero padding; the whole grid where a volume has no padding). Planes count whole either way.
    enum class BoundsOf { Grids, Signal };
    // World bounds of every visible modality (volumes and planes) over the cycle: at every
    // frame phase of every layer, so that tracked planes and per-phase registrations count.
    std::pair<dvec3, dvec3> worldBounds(BoundsOf what = BoundsOf::Grids) const;
    // The reference modality: the first volume, or in a plane-only scene the first plane; null
    // when the scene has neither.
    const VolumeSequence* referenceSequence() const;
    // The frame count of the reference modality (what `step` walks through); 1 without one.
    std::size_t referenceFrameCount() const;
    // The world-space ray step in mm: stepScale times the finest spacing of the visible volumes.
    double stepMm() const;
};

}  // namespace phasecast::fusion
