#include "render/SceneLimits.h"

#include "bindings.glsl"

#include <stdexcept>
#include <string>

namespace phasecast::render {

std::size_t maxVolumeLayers() { return PC_MAX_VOLUMES; }
std::size_t maxPlaneLayers() { return PC_MAX_PLANES; }

void checkLayerCounts(std::size_t volumes, std::size_t planes) {
    if (volumes > maxVolumeLayers())
        throw std::invalid_argument("at most " + std::to_string(maxVolumeLayers()) + " volume modalities, found " +
                                    std::to_string(volumes));
    if (planes > maxPlaneLayers())
        throw std::invalid_argument("at most " + std::to_string(maxPlaneLayers()) + " plane modalities, found " +
                                    std::to_string(planes));
}

}  // namespace phasecast::render
