#include "fusion/SymmetricEigen.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace phasecast::fusion {

template <int N>
SymmetricEigen<N> symmetricEigen(const std::array<std::array<double, N>, N>& input) {
    using Matrix = std::array<std::array<double, N>, N>;
    Matrix a{};
    for (int r = 0; r < N; ++r)
        for (int c = 0; c < N; ++c) a[r][c] = r <= c ? input[r][c] : input[c][r];
    Matrix v{};  // columns become the eigenvectors
    for (int i = 0; i < N; ++i) v[i][i] = 1.0;

    double scale = 0.0;
    for (int r = 0; r < N; ++r)
        for (int c = 0; c < N; ++c) scale = std::max(scale, std::abs(a[r][c]));

    // Cyclic sweeps; each rotation zeroes a[p][q]. Quadratic convergence: a handful of sweeps
    // reach the floor set by the matrix's own scale.
    for (int sweep = 0; sweep < 64; ++sweep) {
        double off = 0.0;
        for (int p = 0; p < N; ++p)
            for (int q = p + 1; q < N; ++q) off += a[p][q] * a[p][q];
        if (off <= 1e-30 * scale * scale || off == 0.0) break;
        for (int p = 0; p < N; ++p) {
            for (int q = p + 1; q < N; ++q) {
                if (a[p][q] == 0.0) continue;
                // Rotation angle from Numerical Recipes' stable form: t = tan(theta).
                const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                const double t = (theta >= 0.0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
                const double c = 1.0 / std::sqrt(t * t + 1.0);
                const double s = t * c;
                for (int k = 0; k < N; ++k) {  // a = a * J
                    const double akp = a[k][p], akq = a[k][q];
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for (int k = 0; k < N; ++k) {  // a = J^T * a
                    const double apk = a[p][k], aqk = a[q][k];
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                a[p][q] = a[q][p] = 0.0;
                for (int k = 0; k < N; ++k) {  // v = v * J
                    const double vkp = v[k][p], vkq = v[k][q];
                    v[k][p] = c * vkp - s * vkq;
                    v[k][q] = s * vkp + c * vkq;
                }
            }
        }
    }

    std::array<int, N> order;
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int i, int j) { return a[i][i] > a[j][j]; });
    SymmetricEigen<N> out;
    for (int k = 0; k < N; ++k) {
        out.values[k] = a[order[k]][order[k]];
        for (int r = 0; r < N; ++r) out.vectors[k][r] = v[r][order[k]];
    }
    return out;
}

template SymmetricEigen<3> symmetricEigen<3>(const std::array<std::array<double, 3>, 3>&);
template SymmetricEigen<4> symmetricEigen<4>(const std::array<std::array<double, 4>, 4>&);

}  // namespace phasecast::fusion
