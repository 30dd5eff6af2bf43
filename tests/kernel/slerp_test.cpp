#include "kernel/slerp.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace stillpoint {
namespace {

Eigen::Quaterniond random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
  return q.normalized();
}

// The angle between two rotations, radians.
double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}

TEST(Slerp, FirstQuadrantArctangentInDegrees) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const long double to_degrees = 180.0L / 3.141592653589793238462643383279502884L;
  double worst = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double y = u(rng) * (i % 3 == 0 ? 1e-6 : 1.0), x = u(rng);
    const long double truth =
        std::atan2(static_cast<long double>(y), static_cast<long double>(x)) * to_degrees;
    worst =
        std::max(worst, static_cast<double>(std::abs(first_quadrant_atan_degrees(y, x) - truth) /
                                            std::max(truth, 1e-300L)));
  }
  EXPECT_LE(worst, 1e-15);  // a few ulp: enough for interpolation
  EXPECT_EQ(first_quadrant_atan_degrees(1.0, 1.0), 45.0);
  EXPECT_EQ(first_quadrant_atan_degrees(0.0, 2.0), 0.0);
  EXPECT_EQ(first_quadrant_atan_degrees(3.0, 0.0), 90.0);
}

TEST(Slerp, AgreesWithEigensAndKeepsConstantSpeed) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Quaterniond a = random_rotation(rng);
    // Some pairs far apart, some within a few microradians.
    Eigen::Quaterniond b = random_rotation(rng);
    if (i % 4 == 0) {
      b = (a * Eigen::Quaterniond(Eigen::AngleAxisd(1e-5 * u(rng), Eigen::Vector3d::UnitY())))
              .normalized();
    }
    const double t = u(rng);
    const Eigen::Quaterniond ours = slerp(a, b, t);
    EXPECT_LE(angle_between(ours, a.slerp(t, b)), 1e-14);
    EXPECT_NEAR(ours.norm(), 1.0, 1e-15);
    // Constant speed: the fraction t of the arc from a.
    const double arc = angle_between(a, b);
    EXPECT_NEAR(angle_between(a, ours), t * arc, 1e-14);
  }
}

TEST(Slerp, EndsShorterArcAndSign) {
  const Eigen::Quaterniond a(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Quaterniond b(Eigen::AngleAxisd(2.9, Eigen::Vector3d(-1, 0, 2).normalized()));
  EXPECT_LE(angle_between(slerp(a, b, 0.0), a), 1e-15);
  EXPECT_LE(angle_between(slerp(a, b, 1.0), b), 1e-15);
  const Eigen::Quaterniond minus_b(-b.w(), -b.x(), -b.y(), -b.z());
  EXPECT_LE(angle_between(slerp(a, minus_b, 0.4), slerp(a, b, 0.4)), 1e-15);
  EXPECT_LE(angle_between(slerp(a, a, 0.7), a), 1e-15);
}

}  // namespace
}  // namespace stillpoint
