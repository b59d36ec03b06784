#include "io/GridGeometry.h"

#include "io/InputError.h"

#include <cmath>

namespace phasecast::io {

fusion::VolumeGeometry gridGeometry(const ivec3& dims, const std::vector<dvec3>& steps, const dvec3& origin,
                                    const std::filesystem::path& file, const std::string& field) {
    if (steps.size() < 2 || steps.size() > 3) throw InputError(file, field, "expected 2 or 3 spatial axes");
    fusion::VolumeGeometry g;
    g.dims = dims;
    for (std::size_t c = 0; c < steps.size(); ++c) {
        const double len = glm::length(steps[c]);
        if (!(std::isfinite(len) && len > 1e-9))
            throw InputError(file, field, "axis " + std::to_string(c) + " has zero, negative or non-finite spacing");
        g.spacing[int(c)] = len;
        g.direction[int(c)] = steps[c] / len;
    }
    if (steps.size() == 2) {
        const dvec3 n = glm::cross(g.direction[0], g.direction[1]);
        if (glm::length(n) < 1e-3) throw InputError(file, field, "the two image axes are parallel");
        g.direction[2] = glm::normalize(n);
        g.spacing[2] = 1.0;
    }
    if (std::abs(glm::determinant(g.direction)) < 1e-3) throw InputError(file, field, "the image axes are degenerate (not invertible)");
    for (int c = 0; c < 3; ++c)
        if (!std::isfinite(origin[c])) throw InputError(file, field, "the origin is not finite");
    g.origin = origin;
    return g;
}

}  // namespace phasecast::io
