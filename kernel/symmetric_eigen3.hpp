#pragma once
// Eigen-decomposition of a symmetric 3x3 matrix with plain arithmetic and square roots.
//
// Hand-written rather than Eigen's SelfAdjointEigenSolver::computeDirect, whose closed form
// calls atan2, sin and cos: the C library picks their code by CPU at run time (glibc: with FMA
// or without), so the fits' last bits, and the reports', could differ between machines. Here
// every operation is correctly rounded IEEE arithmetic, so the result is the same bits on every
// x86-64 CPU. Accuracy (residuals, orthogonality) is that of a backward-stable solver, also
// for close and repeated eigenvalues (tested against Eigen's iterative solver).

#include <Eigen/Core>

namespace stillpoint {

struct SymmetricEigen3 {
  Eigen::Vector3d values = Eigen::Vector3d::Zero();       // ascending
  Eigen::Matrix3d vectors = Eigen::Matrix3d::Identity();  // unit columns, orthogonal
};

// The eigenvalues and eigenvectors of `a`, which must be symmetric and finite (only its lower
// triangle is read). Repeated eigenvalues get some orthonormal basis of their eigenspace; the
// zero matrix gives zeros and the identity.
SymmetricEigen3 symmetric_eigen3(const Eigen::Matrix3d& a);

}  // namespace stillpoint
