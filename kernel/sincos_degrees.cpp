#include "kernel/sincos_degrees.hpp"

#include <cmath>

namespace stillpoint {
namespace {

// pi / 180 = kDegreeHi + kDegreeLo to 1e-27 relative; kDegreeHi has 25 significant bits, so
// its product with a 26-bit number is exact.
constexpr double kDegreeHi = 0x1.1df46ap-6;
constexpr double kDegreeLo = 0x1.294e9c8ae0ec6p-33;
// Taylor coefficients in degrees, (-1)^k (pi / 180)^n / n!, correctly rounded: sine n = 3..17,
// cosine n = 2..18. On |r| <= 45 degrees the first terms left out are below 1e-19.
constexpr double kS3 = -0x1.dbb820d942f78p-21;
constexpr double kS5 = 0x1.dad94eae10d70p-37;
constexpr double kS7 = -0x1.c368d9fa95091p-54;
constexpr double kS9 = 0x1.f4a604cb81c85p-72;
constexpr double kS11 = -0x1.6b711b387526fp-90;
constexpr double kS13 = 0x1.74142ddf40437p-109;
constexpr double kS15 = -0x1.1af84e6dc70d1p-128;
constexpr double kS17 = 0x1.4c4bf5fd7c39ep-148;
constexpr double kC2 = -0x1.3f6a1db141fbap-13;
constexpr double kC2Hi = -0x1.3f6a1d8p-13;  // kC2 = kC2Hi + kC2Lo, kC2Hi of 26 bits
constexpr double kC2Lo = -0x1.8a0fddp-40;
constexpr double kC4 = 0x1.09b116a83dc8ep-28;
constexpr double kC6 = -0x1.619b85bbcad0cp-45;
constexpr double kC8 = 0x1.f83ab5c6aceb4p-63;
constexpr double kC10 = -0x1.bf6240ed3dc8dp-81;
constexpr double kC12 = 0x1.0ea54688ed7d3p-99;
constexpr double kC14 = -0x1.dafd60a8b92ddp-119;
constexpr double kC16 = 0x1.3c14994edbd3bp-138;
constexpr double kC18 = -0x1.49efd80850066p-158;

constexpr double kRound = 0x1.8p52;  // adding and subtracting it rounds to an integer
constexpr double kDirect = 1e9;      // below this, the reduction needs no fmod

// Exact for |x| <= kDirect; other inputs give some value. Written without branches, so that the
// batch loop runs two lanes at a time.
inline void kernel(double x, double& sine, double& cosine) {
  // x = 90 k + r, |r| <= 45: k rounded from x / 90 (any nearby integer would do), then r
  // exactly (both terms are multiples of ulp(x) and |r| <= |x|).
  const double k = (x * (1.0 / 90.0) + kRound) - kRound;
  const double r = x - 90.0 * k;
  // Veltkamp's split of r into halves of 26 bits, whose products are exact; z = r^2 exactly
  // as z + z_lo (Dekker).
  constexpr double kSplit = 134217729.0;  // 2^27 + 1
  const double rs = r * kSplit;
  const double r_hi = rs - (rs - r);
  const double r_lo = r - r_hi;
  const double z = r * r;
  const double z_lo = ((r_hi * r_hi - z) + 2.0 * r_hi * r_lo) + r_lo * r_lo;
  // sin r = (pi / 180) r + r^3 P(r^2): the first term as an exact product plus corrections.
  const double p =
      kS3 + z * (kS5 + z * (kS7 + z * (kS9 + z * (kS11 + z * (kS13 + z * (kS15 + z * kS17))))));
  const double s = kDegreeHi * r_hi + ((kDegreeHi * r_lo + kDegreeLo * r) + r * z * p);
  // cos r = 1 + kC2 r^2 + r^4 Q(r^2): kC2 r^2 (up to -0.31) as the exact product h + h_lo,
  // 1 + h as w + t (Fast2Sum), so that only the last addition rounds a term of that size.
  const double q =
      kC4 + z * (kC6 + z * (kC8 + z * (kC10 + z * (kC12 + z * (kC14 + z * (kC16 + z * kC18))))));
  const double zs = z * kSplit;
  const double z_hi = zs - (zs - z);
  const double z_lo2 = z - z_hi;
  const double h = kC2 * z;
  const double h_lo = (((kC2Hi * z_hi - h) + kC2Hi * z_lo2) + kC2Lo * z_hi) + kC2Lo * z_lo2;
  const double w = 1.0 + h;
  const double t = (1.0 - w) + h;
  const double c = w + (t + (h_lo + (kC2 * z_lo + z * z * q)));
  // The quarter turns: k = 4 m + rem, rem in {-2, -1, 0, 1, 2}; quadrant 1 (rem 1) maps
  // (s, c) to (c, -s), 2 (rem +-2) to (-s, -c), 3 (rem -1) to (-c, s).
  const double m = (k * 0.25 + kRound) - kRound;
  const double rem = k - 4.0 * m;
  // (Bitwise | on the comparisons: no short circuit, so no branch.)
  const bool swap = (rem == 1.0) | (rem == -1.0);
  const double a = swap ? c : s;
  const double b = swap ? s : c;
  sine = ((rem < -0.5) | (rem > 1.5)) ? -a : a;
  cosine = ((rem > 0.5) | (rem < -1.5)) ? -b : b;
}

SinCos reduced_then_kernel(double x) {
  // Far out, 360 degrees at a time first: fmod is exact, and a full turn changes nothing.
  SinCos out;
  kernel(std::isfinite(x) ? std::fmod(x, 360.0) : NAN, out.sin, out.cos);
  return out;
}

}  // namespace

SinCos sincos_degrees(double degrees) {
  if (!(std::abs(degrees) <= kDirect)) {
    return reduced_then_kernel(degrees);
  }
  SinCos out;
  kernel(degrees, out.sin, out.cos);
  return out;
}

void sincos_degrees(const double* degrees, std::size_t n, double* sines, double* cosines) {
  // Every angle through the kernel, two at a time (a test or a select in this loop would
  // stop the compiler from vectorising it), then the rare far or non-finite ones again.
  for (std::size_t i = 0; i < n; ++i) {
    kernel(degrees[i], sines[i], cosines[i]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!(std::abs(degrees[i]) <= kDirect)) {
      const SinCos sc = reduced_then_kernel(degrees[i]);
      sines[i] = sc.sin;
      cosines[i] = sc.cos;
    }
  }
}

}  // namespace stillpoint
