// The march tables of a scene's volume layers (TransferFunction::marchTable: the layer's
// transfer function, opacity-scaled and corrected for the step), made when what a table depends
// on changes and kept under that as a struct key. Prepare once, then draw: the renderer asks
// for them every frame, and a frame at rest evaluates none (evaluations() counts them).
#pragma once

#include "fusion/Scene.h"

#include <cstdint>
#include <vector>

namespace phasecast::fusion {

// What one layer's march table is made from.
struct MarchTableKey {
    TransferFunction transferFunction;
    double opacity = 1.0;
    double stepMm = 1.0;
    bool operator==(const MarchTableKey&) const = default;
};

class MarchTables {
public:
    // Brings the tables in step with the scene's volume layers (one a layer, in order); true
    // when any table was made anew or the number of layers changed.
    bool update(const Scene& scene);
    const std::vector<glm::vec4>& table(std::size_t layer) const { return tables_.at(layer); }
    // Bumped each time layer `layer`'s table is made anew: what a cache derived from it keys on.
    std::uint64_t generation(std::size_t layer) const { return generations_.at(layer); }
    std::size_t size() const { return tables_.size(); }
    // marchTable evaluations since creation.
    std::uint64_t evaluations() const { return evaluations_; }

private:
    std::vector<MarchTableKey> keys_;
    std::vector<std::vector<glm::vec4>> tables_;
    std::vector<std::uint64_t> generations_;
    std::uint64_t evaluations_ = 0, nextGeneration_ = 1;
};

}  // namespace phasecast::fusion
