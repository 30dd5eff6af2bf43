#include "kernel/symmetric_eigen3.hpp"

#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace stillpoint {
namespace {

// Residual |A v - lambda v|, orthonormality and order, relative to |A|; eigenvalues against
// Eigen's iterative solver (accurate to a few ulp of |A|).
void expect_decomposes(const Eigen::Matrix3d& a, double tolerance = 1e-14) {
  const SymmetricEigen3 e = symmetric_eigen3(a);
  const double scale = std::max(a.norm(), 1e-300);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> reference(a);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LE((a * e.vectors.col(k) - e.values[k] * e.vectors.col(k)).norm(), tolerance * scale)
        << "column " << k << " of\n"
        << a;
    EXPECT_NEAR(e.values[k], reference.eigenvalues()[k], tolerance * scale) << a;
  }
  EXPECT_LE((e.vectors.transpose() * e.vectors - Eigen::Matrix3d::Identity()).norm(), 1e-14) << a;
  EXPECT_LE(e.values[0], e.values[1]);
  EXPECT_LE(e.values[1], e.values[2]);
}

Eigen::Matrix3d with_eigenvalues(const Eigen::Vector3d& values, const Eigen::Matrix3d& rotation) {
  return rotation * values.asDiagonal() * rotation.transpose();
}

TEST(SymmetricEigen3, RandomMatrices) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  for (int i = 0; i < 20000; ++i) {
    Eigen::Matrix3d m;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c <= r; ++c) {
        m(r, c) = m(c, r) = g(rng) * std::pow(10.0, (i % 7) - 3);
      }
    }
    expect_decomposes(m);
  }
}

TEST(SymmetricEigen3, CloseRepeatedAndZeroEigenvalues) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  const std::vector<Eigen::Vector3d> spectra = {
      {0, 0, 0},
      {1, 1, 1},
      {0, 0, 1},
      {0, 1, 1},
      {1, 1, 1 + 1e-9},
      {1 - 1e-12, 1, 1 + 1e-12},
      {0, 1e-10, 5},
      {-2, 3, 3},
      {1e-300, 2e-300, 3e-300},
      {1e200, 1e200, 1},
      {2.0, 2.0, 2.0 + 4e-16},
      {0, 0, 1e-20},
  };
  for (const Eigen::Vector3d& values : spectra) {
    for (int i = 0; i < 200; ++i) {
      const Eigen::Vector3d axis(g(rng), g(rng), g(rng));
      const Eigen::Matrix3d rotation =
          Eigen::AngleAxisd(g(rng), axis.normalized()).toRotationMatrix();
      expect_decomposes(with_eigenvalues(values, rotation));
    }
    expect_decomposes(values.asDiagonal());  // already diagonal
  }
}

// The fits' matrices: n I - S^T S / n for S the sum of n rotations, a hinge (rotations about
// one axis: one eigenvalue near zero) and noise.
TEST(SymmetricEigen3, FitMatricesOfAHinge) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> g;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d axis = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
    const int n = 2 + i % 200;
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector3d wobble(g(rng), g(rng), g(rng));
      sum += Eigen::AngleAxisd(0.01 * j, axis).toRotationMatrix() *
             Eigen::AngleAxisd(1e-6 * wobble.norm(), wobble.normalized()).toRotationMatrix();
    }
    expect_decomposes(n * Eigen::Matrix3d::Identity() - sum.transpose() * sum / n, 1e-13);
  }
}

TEST(SymmetricEigen3, ReadsTheLowerTriangle) {
  Eigen::Matrix3d m;
  m << 2, 99, 99, 1, 3, 99, 0, 1, 4;
  const Eigen::Matrix3d symmetric = m.selfadjointView<Eigen::Lower>();
  const SymmetricEigen3 a = symmetric_eigen3(m), b = symmetric_eigen3(symmetric);
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(a.vectors, b.vectors);
}

}  // namespace
}  // namespace stillpoint
