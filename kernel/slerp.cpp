#include "kernel/slerp.hpp"

#include <cassert>
#include <cmath>

#include "kernel/sincos_degrees.hpp"

namespace stillpoint {
namespace {

// atan(w) in degrees for |w| <= 0.2: (180 / pi) sum (-1)^k w^(2k+1) / (2k+1), k = 0..11,
// coefficients correctly rounded; the first term left out is below 1e-17 of the sum.
double small_atan_degrees(double w) {
  constexpr double kC[12] = {
      0x1.ca5dc1a63c1f8p+5, -0x1.3193d66ed2bfap+4, 0x1.6eb167b830193p+3, -0x1.05ec6ea8225b2p+3,
      0x1.976fc893c3aa3p+2, -0x1.4d5b75902bb9dp+2, 0x1.1a124fc8c2898p+2, -0x1.e8ec8a4aeacc4p+1,
      0x1.af674cd8b10e9p+1, -0x1.81fe1c5617aecp+1, 0x1.5d3b3e3583243p+1, -0x1.3edd0c471eb1cp+1,
  };
  const double z = w * w;
  double sum = kC[11];
  for (int k = 10; k >= 0; --k) {
    sum = kC[k] + z * sum;
  }
  return w * sum;
}

}  // namespace

double first_quadrant_atan_degrees(double y, double x) {
  assert(y >= 0.0 && x >= 0.0 && (y > 0.0 || x > 0.0));
  // atan(y / x) = 90 - atan(x / y); for a ratio v in [0, 1]: above tan(22.5 degrees),
  // atan v = 45 + atan((v - 1) / (v + 1)); then atan u = 2 atan(u / (1 + sqrt(1 + u^2)))
  // leaves |u| <= 0.199 for the series.
  const bool swap = y > x;
  const double v = swap ? x / y : y / x;
  double base = 0.0;
  double u = v;
  if (v > 0.41421356237309503) {
    base = 45.0;
    u = (v - 1.0) / (v + 1.0);
  }
  const double angle = base + 2.0 * small_atan_degrees(u / (1.0 + std::sqrt(1.0 + u * u)));
  return swap ? 90.0 - angle : angle;
}

Eigen::Quaterniond slerp(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1_in, double t) {
  // The shorter arc: q1 and -q1 are one rotation.
  const double d = q0.dot(q1_in);
  const Eigen::Vector4d a = q0.coeffs();
  const Eigen::Vector4d b = d < 0.0 ? Eigen::Vector4d(-q1_in.coeffs()) : q1_in.coeffs();
  const double cos_half = std::abs(d);
  // sin of the half-angle between them, from the part of b orthogonal to a (no cancellation
  // for close rotations, unlike sqrt(1 - d^2)).
  const double sin_half = (b - cos_half * a).norm();
  Eigen::Vector4d out;
  if (sin_half < 1e-9) {
    out = (1.0 - t) * a + t * b;  // the arc is a straight line to well within rounding
  } else {
    const double omega = first_quadrant_atan_degrees(sin_half, cos_half);
    const double w0 = sincos_degrees((1.0 - t) * omega).sin / sin_half;
    const double w1 = sincos_degrees(t * omega).sin / sin_half;
    out = w0 * a + w1 * b;
  }
  Eigen::Quaterniond q;
  q.coeffs() = out.normalized();
  return q;
}

}  // namespace stillpoint
