#include "fusion/Registration.h"

#include "fusion/PhaseMapping.h"

#include <cmath>
#include <stdexcept>

namespace phasecast::fusion {

namespace {
// Polar decomposition m = r * s by iterated averaging with the inverse transpose.
void polar(const dmat3& m, dmat3& r, dmat3& s) {
    r = m;
    for (int i = 0; i < 30; ++i) {
        const dmat3 next = 0.5 * (r + glm::transpose(glm::inverse(r)));
        if (glm::length(next[0] - r[0]) + glm::length(next[1] - r[1]) + glm::length(next[2] - r[2]) < 1e-14) {
            r = next;
            break;
        }
        r = next;
    }
    s = glm::transpose(r) * m;
    // A reflection (det < 0) has no quaternion: slerp the proper rotation -r and carry the
    // flip in the stretch, -s, so that (-r)(-s) is still m.
    if (glm::determinant(r) < 0.0) {
        r = -r;
        s = -s;
    }
}
}  // namespace

dmat4 interpolateAffine(const dmat4& a, const dmat4& b, double w) {
    dmat3 ra, sa, rb, sb;
    polar(dmat3(a), ra, sa);
    polar(dmat3(b), rb, sb);
    const glm::dquat qa = glm::quat_cast(ra), qb = glm::quat_cast(rb);
    const dmat3 r = glm::mat3_cast(glm::slerp(qa, qb, w));
    const dmat3 s = sa * (1.0 - w) + sb * w;
    dmat4 out(r * s);
    out[3] = glm::mix(a[3], b[3], w);
    out[3][3] = 1.0;
    return out;
}

dmat4 Registration::at(double phi) const {
    if (referenceFromModality.empty()) return dmat4(1.0);
    if (referenceFromModality.size() == 1) return referenceFromModality.front();
    const FrameBlend blend = blendFrames(phases, phi);
    return interpolateAffine(referenceFromModality[blend.a], referenceFromModality[blend.b], blend.weight);
}

void Registration::validate() const {
    if (referenceFromModality.size() > 1 && phases.size() != referenceFromModality.size())
        throw std::invalid_argument("registration: one phase per transform expected");
    for (std::size_t i = 0; i < phases.size(); ++i) {
        if (!(phases[i] >= 0.0 && phases[i] < 1.0)) throw std::invalid_argument("registration: phases must lie in [0,1)");
        if (i > 0 && !(phases[i] > phases[i - 1])) throw std::invalid_argument("registration: phases must ascend");
    }
    for (const dmat4& m : referenceFromModality) {
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!std::isfinite(m[c][r])) throw std::invalid_argument("registration: matrix entries must be finite");
        if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
            throw std::invalid_argument("registration: the last row must be 0 0 0 1 (affine)");
        if (std::abs(glm::determinant(dmat3(m))) < 1e-9)
            throw std::invalid_argument("registration: the matrix is not invertible");
    }
}

}  // namespace phasecast::fusion
