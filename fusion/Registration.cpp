#include "fusion/Registration.h"

#include "fusion/PhaseMapping.h"

#include <Eigen/SVD>

#include <cmath>
#include <stdexcept>

namespace phasecast::fusion {

namespace {
// Polar decomposition m = r * s (r orthogonal, s symmetric) from the SVD m = U diag(sigma) V^T:
// r = U V^T, s = V diag(sigma) V^T. Exact for any matrix, a near-singular one included (a
// Newton iteration on r + r^-T needs ~log2(1/sigma) steps for a small singular value sigma).
void polar(const dmat3& m, dmat3& r, dmat3& s) {
    Eigen::Matrix3d e;
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) e(row, col) = m[col][row];  // glm is column-major
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(e, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Matrix3d er = svd.matrixU() * svd.matrixV().transpose();
    const Eigen::Matrix3d es = svd.matrixV() * svd.singularValues().asDiagonal() * svd.matrixV().transpose();
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) {
            r[col][row] = er(row, col);
            s[col][row] = es(row, col);
        }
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
