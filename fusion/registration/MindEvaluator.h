// The direct MIND-SSC metric of a registration level (the MR resliced at the moving grid's
// samples, its descriptors, their agreement with the ultrasound's) computed elsewhere than on the
// CPU: render/RegistrationMetricPass does it in compute shaders. registerFrame hands it each
// level's grid and the ultrasound's descriptors once, then asks for one pose after another; the
// optimiser is the same. The CPU path (mindSscSimilarity on FixedVolume::resample's samples) is
// the reference the implementation is tested against.
#pragma once

#include "fusion/registration/RegistrationSamples.h"

#include <vector>

namespace phasecast::fusion {

class MindEvaluator {
public:
    virtual ~MindEvaluator() = default;
    // The level: the moving grid (its regular lattice, mask and smoothing), the ultrasound's
    // descriptors on it (channels per sample, mindSscDescriptors over the grid's mask) and the
    // fixed MR at the grid's smoothing (FixedVolume::smoothedValues).
    virtual void setLevel(const FixedVolume& fixed, const MovingGrid& grid, const std::vector<float>& usDescriptors, int channels) = 0;
    // mindSscSimilarity of the level's samples at the pose, and the share of the grid's mask
    // inside the MR there (what registerFrame compares with its minimum overlap).
    virtual double similarity(const dmat4& referenceFromModality, double* overlap) = 0;
};

// The same on the CPU, from the CPU path's own pieces (FixedVolume::resample, mindSscSimilarity):
// with it, registerFrame recomputes the MR's descriptors at every evaluation of every level, as
// the GPU pass does, instead of its coarsest level's descriptor lattice (register-bench
// --metric mind-direct measures what that costs and gains).
class CpuMindEvaluator : public MindEvaluator {
public:
    void setLevel(const FixedVolume& fixed, const MovingGrid& grid, const std::vector<float>& usDescriptors, int channels) override;
    double similarity(const dmat4& referenceFromModality, double* overlap) override;

private:
    const FixedVolume* fixed_ = nullptr;
    MovingGrid grid_;
    std::vector<float> us_;
    int channels_ = 0;
    MetricSamples samples_;
};

}  // namespace phasecast::fusion
