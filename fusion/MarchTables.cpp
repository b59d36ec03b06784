#include "fusion/MarchTables.h"

namespace phasecast::fusion {

bool MarchTables::update(const Scene& scene) {
    const std::size_t n = scene.volumes.size();
    bool changed = n != tables_.size();
    keys_.resize(n);
    tables_.resize(n);
    generations_.resize(n, 0);
    const double stepMm = scene.stepMm();  // one for every layer: the march's step
    for (std::size_t i = 0; i < n; ++i) {
        const VolumeLayer& layer = scene.volumes[i];
        const bool same = generations_[i] != 0 && keys_[i].opacity == layer.opacity && keys_[i].stepMm == stepMm &&
                          keys_[i].transferFunction == layer.transferFunction;
        if (same) continue;
        keys_[i] = {layer.transferFunction, layer.opacity, stepMm};
        tables_[i] = layer.transferFunction.marchTable(layer.opacity, stepMm);
        generations_[i] = nextGeneration_++;
        ++evaluations_;
        changed = true;
    }
    return changed;
}

}  // namespace phasecast::fusion
