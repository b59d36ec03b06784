// Eigen-decomposition of small real symmetric matrices (3x3 covariances, Horn's 4x4 quaternion
// matrix) by the cyclic Jacobi method. GLM has no SVD or eigen-solver; Jacobi is short, always
// converges for symmetric input and gives orthonormal eigenvectors to machine precision.
#pragma once

#include <array>

namespace phasecast::fusion {

template <int N>
struct SymmetricEigen {
    std::array<double, N> values{};                  // descending
    std::array<std::array<double, N>, N> vectors{};  // vectors[k] belongs to values[k], unit length
};

// `a` is read as symmetric (a[r][c] == a[c][r]); only its upper triangle is used.
template <int N>
SymmetricEigen<N> symmetricEigen(const std::array<std::array<double, N>, N>& a);

extern template SymmetricEigen<3> symmetricEigen<3>(const std::array<std::array<double, 3>, 3>&);
extern template SymmetricEigen<4> symmetricEigen<4>(const std::array<std::array<double, 4>, 4>&);

}  // namespace phasecast::fusion
