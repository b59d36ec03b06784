// The Jacobi eigen-solver behind landmark registration: A v = lambda v, orthonormal vectors,
// descending values, on known and on random symmetric matrices.
#include "fusion/SymmetricEigen.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace phasecast::fusion;

namespace {

template <int N>
void expectDecomposes(const std::array<std::array<double, N>, N>& a, double tol) {
    const SymmetricEigen<N> e = symmetricEigen<N>(a);
    for (int k = 0; k < N; ++k) {
        for (int r = 0; r < N; ++r) {
            double av = 0.0;
            for (int c = 0; c < N; ++c) av += a[r][c] * e.vectors[k][c];
            EXPECT_NEAR(av, e.values[k] * e.vectors[k][r], tol) << "eigenpair " << k << " row " << r;
        }
        for (int j = 0; j < N; ++j) {
            double dot = 0.0;
            for (int r = 0; r < N; ++r) dot += e.vectors[k][r] * e.vectors[j][r];
            EXPECT_NEAR(dot, k == j ? 1.0 : 0.0, 1e-12);
        }
        if (k > 0) {
            EXPECT_GE(e.values[k - 1], e.values[k]);
        }
    }
}

}  // namespace

TEST(SymmetricEigen, KnownThreeByThree) {
    // Eigenvalues of [[2,1,0],[1,2,0],[0,0,5]] are 5, 3, 1.
    const SymmetricEigen<3> e = symmetricEigen<3>({{{2, 1, 0}, {1, 2, 0}, {0, 0, 5}}});
    EXPECT_NEAR(e.values[0], 5.0, 1e-14);
    EXPECT_NEAR(e.values[1], 3.0, 1e-14);
    EXPECT_NEAR(e.values[2], 1.0, 1e-14);
    EXPECT_NEAR(std::abs(e.vectors[1][0]), std::sqrt(0.5), 1e-14);
    EXPECT_NEAR(std::abs(e.vectors[1][1]), std::sqrt(0.5), 1e-14);
}

TEST(SymmetricEigen, RandomMatricesDecompose) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-10.0, 10.0);
    for (int trial = 0; trial < 50; ++trial) {
        std::array<std::array<double, 4>, 4> a{};
        for (int r = 0; r < 4; ++r)
            for (int c = r; c < 4; ++c) a[r][c] = a[c][r] = u(rng);
        expectDecomposes<4>(a, 1e-10);
        std::array<std::array<double, 3>, 3> b{};
        for (int r = 0; r < 3; ++r)
            for (int c = r; c < 3; ++c) b[r][c] = b[c][r] = u(rng);
        expectDecomposes<3>(b, 1e-10);
    }
}

TEST(SymmetricEigen, RepeatedEigenvaluesAndDiagonal) {
    expectDecomposes<4>({{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}}, 1e-14);
    expectDecomposes<3>({{{1, 1, 1}, {1, 1, 1}, {1, 1, 1}}}, 1e-12);  // 3, 0, 0
    const SymmetricEigen<3> e = symmetricEigen<3>({{{1, 1, 1}, {1, 1, 1}, {1, 1, 1}}});
    EXPECT_NEAR(e.values[0], 3.0, 1e-12);
    EXPECT_NEAR(e.values[2], 0.0, 1e-12);
}
