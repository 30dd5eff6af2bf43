#include "kernel/sincos_degrees.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace stillpoint {
namespace {

// Distance in units in the last place of `value` from `truth` (long double, 64-bit mantissa
// on x86-64: far more precise than a double).
double ulps(double value, long double truth) {
  const double nearest = static_cast<double>(truth);
  const double ulp = std::nextafter(std::abs(nearest), INFINITY) - std::abs(nearest);
  return static_cast<double>(std::abs(static_cast<long double>(value) - truth) / ulp);
}

// sin and cos of x degrees in long double: x = 90 k + r exactly (remainder is exact), then
// the quarter turns, so that the reference is accurate near every multiple of 90 degrees.
struct Reference {
  long double sin;
  long double cos;
};

Reference reference(double x) {
  const long double pi = 3.141592653589793238462643383279502884L;
  const long double r = std::remainder(static_cast<long double>(x), 90.0L);
  const long double turns = std::fmod((static_cast<long double>(x) - r) / 90.0L, 4.0L);
  const int q = (static_cast<int>(turns) + 4) % 4;
  const long double s = std::sin(r * (pi / 180.0L)), c = std::cos(r * (pi / 180.0L));
  switch (q) {
    case 0:
      return {s, c};
    case 1:
      return {c, -s};
    case 2:
      return {-s, -c};
    default:
      return {-c, s};
  }
}

TEST(SincosDegrees, WithinOneUlpOfTheTrueValue) {
  static_assert(std::numeric_limits<long double>::digits >= 64, "needs x87 long double");
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> small(-720.0, 720.0), large(-1e7, 1e7);
  double worst_sin = 0.0, worst_cos = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double x = i % 4 == 3 ? large(rng) : small(rng);
    const SinCos sc = sincos_degrees(x);
    const Reference truth = reference(x);
    worst_sin = std::max(worst_sin, ulps(sc.sin, truth.sin));
    worst_cos = std::max(worst_cos, ulps(sc.cos, truth.cos));
  }
  EXPECT_LE(worst_sin, 1.0);
  EXPECT_LE(worst_cos, 1.0);
}

TEST(SincosDegrees, QuarterTurnsAreExact) {
  for (int k = -12; k <= 12; ++k) {
    const SinCos sc = sincos_degrees(90.0 * k);
    const int q = ((k % 4) + 4) % 4;
    EXPECT_EQ(sc.sin, (q == 1) - (q == 3)) << k;
    EXPECT_EQ(sc.cos, (q == 0) - (q == 2)) << k;
  }
  EXPECT_EQ(sincos_degrees(3.6e12 + 90.0).cos, 0.0);   // far out, through fmod
  EXPECT_EQ(sincos_degrees(360.0 * 0x1p52).sin, 0.0);  // a multiple of 360
  // Sines of opposite angles are opposite; 30 degrees is a half to the last bit.
  EXPECT_EQ(sincos_degrees(-37.25).sin, -sincos_degrees(37.25).sin);
  EXPECT_EQ(sincos_degrees(30.0).sin, 0.5);
  EXPECT_TRUE(std::isnan(sincos_degrees(NAN).sin));
  EXPECT_TRUE(std::isnan(sincos_degrees(INFINITY).cos));
}

TEST(SincosDegrees, TheBatchGivesTheSameBits) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-400.0, 400.0);
  std::vector<double> x(1001);
  for (double& v : x) {
    v = angle(rng);
  }
  x[3] = 0.0;
  x[4] = -0.0;
  x[5] = 90.0;
  x[6] = 3e15;  // far
  x[7] = NAN;
  std::vector<double> s(x.size()), c(x.size());
  sincos_degrees(x.data(), x.size(), s.data(), c.data());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const SinCos one = sincos_degrees(x[i]);
    EXPECT_EQ(std::memcmp(&s[i], &one.sin, sizeof(double)), 0) << i;
    EXPECT_EQ(std::memcmp(&c[i], &one.cos, sizeof(double)), 0) << i;
  }
}

}  // namespace
}  // namespace stillpoint
