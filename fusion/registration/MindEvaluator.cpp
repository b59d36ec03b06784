#include "fusion/registration/MindEvaluator.h"

#include <stdexcept>

namespace phasecast::fusion {

void CpuMindEvaluator::setLevel(const FixedVolume& fixed, const MovingGrid& grid, const std::vector<float>& usDescriptors, int channels) {
    fixed_ = &fixed;
    grid_ = grid;
    us_ = usDescriptors;
    channels_ = channels;
}

double CpuMindEvaluator::similarity(const dmat4& referenceFromModality, double* overlap) {
    if (!fixed_) throw std::logic_error("mind evaluator: no level set");
    fixed_->resample(grid_, referenceFromModality, samples_);
    std::size_t masked = 0, both = 0;
    for (std::size_t i = 0; i < samples_.size(); ++i) masked += samples_.mask[i] != 0, both += samples_.counts(i);
    *overlap = masked ? double(both) / double(masked) : 0.0;
    return mindSscSimilarity(samples_, us_, channels_);
}

}  // namespace phasecast::fusion
