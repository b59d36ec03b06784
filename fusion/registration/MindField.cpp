#include "fusion/registration/MindField.h"

#include <cmath>
#include <stdexcept>

namespace phasecast::fusion {

MindField::MindField(const FixedVolume& fixed, const MovingGrid& grid, const dmat4& start, double marginMm) {
    const int margin = int(std::ceil(marginMm / grid.spacingMm));
    dims_ = grid.dims + 2 * margin;
    const std::size_t n = std::size_t(dims_.x) * dims_.y * dims_.z;
    if (n > (std::size_t(1) << 26)) throw std::invalid_argument("registration: the MIND lattice would be too large");
    const dmat4 worldFromLattice = start * grid.modalityFromGrid * glm::translate(dmat4(1.0), dvec3(-margin));
    latticeFromWorld_ = glm::inverse(worldFromLattice);
    MovingGrid lattice;
    lattice.dims = dims_;
    lattice.points.resize(n);
    lattice.values.assign(n, 0.0);
    lattice.mask.assign(n, 1);
    lattice.spacingMm = grid.spacingMm;
    lattice.smoothingMm = grid.smoothingMm;
    for (int z = 0; z < dims_.z; ++z)
        for (int y = 0; y < dims_.y; ++y)
            for (int x = 0; x < dims_.x; ++x)
                lattice.points[(std::size_t(z) * dims_.y + y) * dims_.x + x] = transformPoint(worldFromLattice, dvec3(x, y, z));
    MetricSamples s;
    fixed.resample(lattice, dmat4(1.0), s);
    valid_.resize(n);
    for (std::size_t i = 0; i < n; ++i) valid_[i] = s.mr[i] == s.mr[i];
    descriptors_ = mindSscDescriptors(s.mr, valid_, dims_, {}, &channels_);
    valid_ = mindCountedSamples(valid_, dims_);
}

double MindField::similarity(const MovingGrid& grid, const std::vector<float>& us, int channels, const std::vector<std::uint8_t>& flagged,
                             const dmat4& referenceFromModality, double* overlap) const {
    if (channels != channels_ || us.size() != grid.points.size() * std::size_t(channels))
        throw std::invalid_argument("mind: the ultrasound's descriptors do not match the lattice");
    const dmat4 latticeFromModality = latticeFromWorld_ * referenceFromModality;
    const int c = channels_;
    std::vector<double> mr(static_cast<std::size_t>(c), 0.0);
    double sum = 0.0;
    std::size_t masked = 0, counted = 0;
    for (std::size_t i = 0; i < grid.points.size(); ++i) {
        if (!flagged[i]) continue;
        ++masked;
        const dvec3 q = transformPoint(latticeFromModality, grid.points[i]);
        if (!(q.x >= 0.0 && q.y >= 0.0 && q.z >= 0.0 && q.x <= dims_.x - 1 && q.y <= dims_.y - 1 && q.z <= dims_.z - 1)) continue;
        const ivec3 i0 = glm::min(ivec3(glm::floor(q)), glm::max(dims_ - 2, ivec3(0)));
        const dvec3 t = q - dvec3(i0);
        std::fill(mr.begin(), mr.end(), 0.0);
        bool ok = true;
        for (int corner = 0; corner < 8 && ok; ++corner) {
            const int dx = corner & 1, dy = (corner >> 1) & 1, dz = (corner >> 2) & 1;
            const ivec3 p = glm::min(i0 + ivec3(dx, dy, dz), dims_ - 1);
            const std::size_t v = (std::size_t(p.z) * dims_.y + p.y) * dims_.x + p.x;
            ok = valid_[v] != 0;
            const double w = (dx ? t.x : 1.0 - t.x) * (dy ? t.y : 1.0 - t.y) * (dz ? t.z : 1.0 - t.z);
            for (int k = 0; k < c; ++k) mr[k] += w * descriptors_[v * c + k];
        }
        if (!ok) continue;
        double d = 0.0;
        for (int k = 0; k < c; ++k) d += std::abs(double(us[i * c + k]) - mr[k]);
        sum += d / c;
        ++counted;
    }
    *overlap = masked ? double(counted) / double(masked) : 0.0;
    return counted ? 1.0 - sum / double(counted) : 0.0;
}

}  // namespace phasecast::fusion
