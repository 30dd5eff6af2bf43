#include "detect/noise_floor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

namespace stillpoint {
namespace {

Zone bone_zone() {
  Zone z;
  z.points = {{0, 0, 0}, {0.3, 0, 0}};
  z.centre = {0.15, 0, 0};
  z.radius = 0.05;
  return z;
}

// A bone gliding at constant speed and turning slowly, with white noise of `sigma` metres per
// axis on its translation: 240 frames at 120 fps.
std::vector<RigidTransform> gliding(double sigma, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<RigidTransform> out(240);
  for (std::size_t j = 0; j < out.size(); ++j) {
    const double t = static_cast<double>(j) / 120.0;
    out[j].rotation = Eigen::AngleAxisd(0.3 * t, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    out[j].translation =
        Eigen::Vector3d(0.5 * t, 0.1, 1.0) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  }
  return out;
}

TEST(NoiseFloor, SmoothMotionHasAlmostNoJitter) {
  // Constant speed and a slow turn: second differences of a few micrometres.
  EXPECT_LT(jitter_floor(gliding(0.0, 1), bone_zone()), 1e-5);
}

TEST(NoiseFloor, WhiteNoiseGivesAFloorOfItsOwnSize) {
  // The second difference of white noise has 6 sigma^2 per axis; the floor is 2.5 times its
  // 25th percentile, a few sigma.
  for (const double sigma : {0.001, 0.004}) {
    const double floor = jitter_floor(gliding(sigma, 7), bone_zone());
    EXPECT_GT(floor, 2.0 * sigma) << sigma;
    EXPECT_LT(floor, 12.0 * sigma) << sigma;
  }
}

TEST(NoiseFloor, AdaptedStepIsExactlyTheLargerOfStepAndFloor) {
  const Zone zone = bone_zone();
  for (const double sigma : {0.0, 0.0005, 0.002, 0.01}) {
    const std::vector<RigidTransform> poses = gliding(sigma, 3);
    const double floor = jitter_floor(poses, zone);
    // Steps well below, just below, at, just above and well above the floor, and zero.
    for (const double step : {0.0, 0.5 * floor, std::nextafter(floor, 0.0), floor,
                              std::nextafter(floor, 1.0), 1.0000001 * floor, 2.0 * floor, 0.1}) {
      EXPECT_EQ(noise_adapted_step(poses, zone, step), std::max(step, floor))
          << "sigma " << sigma << ", step " << step;
    }
  }
}

TEST(NoiseFloor, ShortTakesHaveNoFloor) {
  const std::vector<RigidTransform> two(2);
  EXPECT_EQ(jitter_floor(two, bone_zone()), 0.0);
  EXPECT_EQ(noise_adapted_step(two, bone_zone(), 0.002), 0.002);
}

}  // namespace
}  // namespace stillpoint
