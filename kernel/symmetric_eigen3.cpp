#include "kernel/symmetric_eigen3.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>

#include <Eigen/Geometry>

namespace stillpoint {
namespace {

constexpr double kHalfSqrt3 = 0x1.bb67ae8584caap-1;  // sqrt(3) / 2, correctly rounded

// cos(phi) for phi in [0, pi / 6] from cos(3 phi) = r in [0, 1]: the root of 4 t^3 - 3 t = r
// in [sqrt(3) / 2, 1], by two steps of Newton's method (the cubic's slope is at least 6
// there) from a quartic within 1e-5 of it (a least-squares fit): 1e-5, then 2e-10, then
// below 1e-19.
double cos_third(double r) {
  double t =
      0.8660344741078485 +
      r * (0.1663758751205709 +
           r * (-0.04585602007789913 + r * (0.017503198993118026 - 0.0040643572343638384 * r)));
  for (int i = 0; i < 2; ++i) {
    t -= (4.0 * t * t * t - 3.0 * t - r) / (12.0 * t * t - 3.0);
  }
  return t;
}

// A unit vector of the kernel of m - lambda I, for lambda an eigenvalue of m apart from the
// others: the largest cross product of two of its rows.
Eigen::Vector3d kernel_vector(const Eigen::Matrix3d& m, double lambda) {
  const Eigen::Matrix3d b = m - lambda * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d r0 = b.row(0), r1 = b.row(1), r2 = b.row(2);
  const Eigen::Vector3d c[3] = {r0.cross(r1), r0.cross(r2), r1.cross(r2)};
  int best = 0;
  for (int k = 1; k < 3; ++k) {
    if (c[k].squaredNorm() > c[best].squaredNorm()) {
      best = k;
    }
  }
  const double n = c[best].norm();
  return n > 0.0 ? Eigen::Vector3d(c[best] / n) : Eigen::Vector3d::UnitX();
}

// x 2^e, exactly (but for underflow): from the bits of 2^e for |e| <= 1000, the common case,
// as std::ldexp is a library call on the hot path.
double times_power_of_two(double x, int e) {
  if (e < -1000 || e > 1000) {
    return std::ldexp(x, e);
  }
  const std::uint64_t bits = static_cast<std::uint64_t>(e + 1023) << 52;
  double p;
  std::memcpy(&p, &bits, sizeof p);
  return x * p;
}

}  // namespace

SymmetricEigen3 symmetric_eigen3(const Eigen::Matrix3d& a_in) {
  SymmetricEigen3 out;
  Eigen::Matrix3d a = a_in.selfadjointView<Eigen::Lower>();
  // Scaled by a power of two (exactly) so that the largest entry is in [1, 2).
  const double largest = a.cwiseAbs().maxCoeff();
  if (!(largest > 0.0)) {
    return out;
  }
  const int exponent = std::ilogb(largest);
  const Eigen::Matrix3d m =
      std::abs(exponent) <= 1000
          ? Eigen::Matrix3d(a * times_power_of_two(1.0, -exponent))
          : Eigen::Matrix3d(a.unaryExpr([&](double x) { return std::ldexp(x, -exponent); }));
  // m = q I + p c with trace(c) = 0 and |c|_F^2 = 6; the eigenvalues are q + 2 p cos(phi +
  // 2 pi k / 3), where cos(3 phi) = det(c) / 2 and phi is in [0, pi / 3].
  const double q = m.trace() / 3.0;
  const Eigen::Matrix3d b = m - q * Eigen::Matrix3d::Identity();
  const double p2 = (b(0, 0) * b(0, 0) + b(1, 1) * b(1, 1) + b(2, 2) * b(2, 2) +
                     2.0 * (b(1, 0) * b(1, 0) + b(2, 0) * b(2, 0) + b(2, 1) * b(2, 1))) /
                    6.0;
  if (!(p2 > 0.0)) {  // a multiple of the identity
    out.values.setConstant(times_power_of_two(q, exponent));
    return out;
  }
  const double p = std::sqrt(p2);
  const double r = std::clamp(b.determinant() / (2.0 * p * p2), -1.0, 1.0);
  double cos_phi, sin_phi;
  if (r >= 0.0) {
    cos_phi = cos_third(r);
    sin_phi = std::sqrt((1.0 - cos_phi) * (1.0 + cos_phi));
  } else {
    // phi = pi / 3 - psi with cos(3 psi) = -r: the same well-conditioned root.
    const double c = cos_third(-r);
    const double s = std::sqrt((1.0 - c) * (1.0 + c));
    cos_phi = 0.5 * c + kHalfSqrt3 * s;
    sin_phi = kHalfSqrt3 * c - 0.5 * s;
  }
  const double lambda0 = q - p * (cos_phi + 2.0 * kHalfSqrt3 * sin_phi);
  const double lambda1 = q - p * (cos_phi - 2.0 * kHalfSqrt3 * sin_phi);
  const double lambda2 = q + 2.0 * p * cos_phi;
  // The eigenvalue furthest from the others first (its eigenvector is well determined), then
  // the other two from the 2x2 matrix of m on the plane orthogonal to it, in closed form
  // without cancellation: accurate however close those two are.
  const bool first_apart = lambda1 - lambda0 > lambda2 - lambda1;
  const double apart = first_apart ? lambda0 : lambda2;
  const Eigen::Vector3d v = kernel_vector(m, apart);
  int least = 0;
  v.cwiseAbs().minCoeff(&least);
  Eigen::Vector3d u = Eigen::Vector3d::Unit(least) - v * v[least];
  u.normalize();
  const Eigen::Vector3d w = v.cross(u);
  const Eigen::Vector3d mu = m * u, mw = m * w;
  const double a2 = u.dot(mu), c2 = w.dot(mw), b2 = 0.5 * (u.dot(mw) + w.dot(mu));
  const double half = 0.5 * (a2 - c2);
  const double h = std::sqrt(half * half + b2 * b2);
  const double mean = 0.5 * (a2 + c2);
  Eigen::Vector2d x = half >= 0.0 ? Eigen::Vector2d(half + h, b2) : Eigen::Vector2d(b2, h - half);
  const double xn = x.norm();
  x = xn > 0.0 ? Eigen::Vector2d(x / xn) : Eigen::Vector2d(1.0, 0.0);
  const Eigen::Vector3d v_large = x[0] * u + x[1] * w;
  const Eigen::Vector3d v_small = v.cross(v_large);
  std::pair<double, Eigen::Vector3d> pairs[3] = {
      {mean - h, v_small}, {mean + h, v_large}, {apart, v}};
  if (first_apart) {
    std::rotate(pairs, pairs + 2, pairs + 3);  // apart, small, large
  }
  // Rounding may leave the pair's values out of order with the one apart: sort (3 items).
  for (int i = 1; i < 3; ++i) {
    for (int k = i; k > 0 && pairs[k].first < pairs[k - 1].first; --k) {
      std::swap(pairs[k], pairs[k - 1]);
    }
  }
  for (int k = 0; k < 3; ++k) {
    out.values[k] = times_power_of_two(pairs[k].first, exponent);
    out.vectors.col(k) = pairs[k].second;
  }
  return out;
}

}  // namespace stillpoint
