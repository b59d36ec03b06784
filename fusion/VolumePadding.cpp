#include "fusion/VolumePadding.h"

#include <algorithm>
#include <cmath>

namespace phasecast::fusion {

namespace {
// The sample the padding is judged on (as the default transfer function's percentiles take).
constexpr std::size_t PaddingSamples = 200000;

std::vector<double> stridedSamples(const VolumeSequence& s, std::size_t frame, std::size_t maxSamples) {
    const std::size_t n = s.geometry.voxelCount();
    const std::size_t stride = std::max<std::size_t>(1, n / std::max<std::size_t>(maxSamples, 1));
    std::vector<double> values;
    values.reserve(n / stride + 1);
    for (std::size_t i = 0; i < n; i += stride) {
        const double v = s.value(frame, i, 0);
        if (std::isfinite(v)) values.push_back(v);
    }
    return values;
}
}  // namespace

std::optional<double> paddingValue(const VolumeSequence& s, std::size_t frame) {
    const std::vector<double> values = stridedSamples(s, frame, PaddingSamples);
    if (values.empty()) return std::nullopt;
    const double lowest = *std::min_element(values.begin(), values.end());
    const auto count = std::size_t(std::count(values.begin(), values.end(), lowest));
    // More than half: a value that frequent is not a tail of the data's histogram but a fill.
    // All of them: a constant frame is its own data.
    if (2 * count > values.size() && count < values.size()) return lowest;
    return std::nullopt;
}

std::vector<double> signalSamples(const VolumeSequence& s, std::size_t frame, std::size_t maxSamples) {
    std::vector<double> values = stridedSamples(s, frame, maxSamples);
    if (const std::optional<double> padding = paddingValue(s, frame)) std::erase(values, *padding);
    return values;
}

}  // namespace phasecast::fusion
