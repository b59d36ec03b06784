// Intensity-based registration of one modality of a scene to the reference MR at each cardiac
// phase: one key per frame of the moving modality (per frame of the MR when the moving
// modality has a single frame), each registered to the MR frame nearest its phase. The first
// key starts from the given pose (landmarks, a transform file, or the current registration);
// each following key starts from the last good result before it (a poor one never seeds the
// next). Each key carries its verdict, with the errors of the layer's landmark pairs in the
// scene; a poor result is not applied unless accepted. The viewer and `phasecast register`
// share this.
#pragma once

#include "fusion/Scene.h"
#include "fusion/registration/IntensityRegistration.h"

#include <functional>
#include <optional>
#include <string>

namespace phasecast::fusion {

struct MovingLayer {
    bool plane = true;      // scene.planes[index], else scene.volumes[index] (index >= 1)
    std::size_t index = 0;
};
// The plane or (non-reference) volume layer with this name.
std::optional<MovingLayer> findMovingLayer(const Scene& scene, const std::string& name);

struct PhaseKey {
    double phase = 0.0;
    std::size_t movingFrame = 0;
    std::size_t referenceFrame = 0;
};
std::vector<PhaseKey> registrationKeys(const Scene& scene, MovingLayer layer);

// The options for a layer: realUltrasoundOptions() on levels of about 2 and 1 mm of its first
// key's frame as placed (a plane's placement carries its calibration's scale).
IntensityRegistrationOptions layerRegistrationOptions(const Scene& scene, MovingLayer layer, RegistrationMetric metric);

// The moving frame of a key: its images, voxel -> modality world, and scan sector.
MovingFrame movingFrameOf(const Scene& scene, MovingLayer layer, const PhaseKey& key);

struct PhaseResult {
    PhaseKey key;
    dmat4 start{1.0};
    IntensityRegistrationResult fit;  // fit.verdict says whether it is poor
    bool applied = true;              // false: poor and not accepted, the key kept its pose
};

// The scene's landmark pairs of a layer (every phase pooled): fit pairs and targets.
LandmarkCheck layerLandmarks(const Scene& scene, const std::string& layerName);

struct LayerPolicy {
    bool acceptPoor = false;  // apply poor results too (they still never seed the next key)
};

struct LayerRegistration {
    Registration registration;          // every key; unregistered keys keep their pose
    std::vector<PhaseResult> results;   // the registered keys, in order
};

// `selected`: indices into registrationKeys() (empty: all). `start`: the first key's start
// (nothing: the layer's current registration at that phase).
using PhaseProgress = std::function<void(std::size_t done, std::size_t total, const PhaseResult& last)>;
LayerRegistration registerLayer(const Scene& scene, MovingLayer layer, const std::vector<std::size_t>& selected,
                                const std::optional<dmat4>& start, const IntensityRegistrationOptions& options,
                                const PhaseProgress& progress = {}, const LayerPolicy& policy = {});

}  // namespace phasecast::fusion
