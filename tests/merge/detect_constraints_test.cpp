// Detection over a take: which pairs had their per-step tolerance raised by their jitter, and
// what the reports make of it.

#include "merge/detect_constraints.hpp"

#include <gtest/gtest.h>

#include "cli/detection_counts.hpp"
#include "detect/noise_floor.hpp"
#include "detect/zone.hpp"
#include "synthetic/synthetic_take.hpp"

namespace stillpoint {
namespace {

using synthetic::pose;
using synthetic::SyntheticTake;

// At 120 fps for 2 s, in `unit`: "noisy", still but for white noise of 2 mm per axis (an
// apparent speed of about 0.6 m/s per step); "still", exactly still; "walker", moving at a
// steady 0.1 m/s, within the speed tolerance.
Take jittery_take(Unit unit) {
  SyntheticTake t(120.0, 240, unit);
  const std::vector<Eigen::Vector3d> bone = {Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0.2, 0)};
  t.add(
      "noisy",
      [](double) {
        return pose(Eigen::Matrix3d::Identity(), {0.0, 1.0, 0.0});
      },
      bone);
  t.add_noise(0.002, 0.0, 7);
  t.add(
      "still",
      [](double) {
        return pose(Eigen::Matrix3d::Identity(), {1.0, 1.0, 0.0});
      },
      bone);
  t.add(
      "walker",
      [](double s) {
        return pose(Eigen::Matrix3d::Identity(), {2.0 + 0.1 * s, 1.0, 0.0});
      },
      bone);
  return t.take();
}

TEST(DetectConstraints, ListsThePairsWhoseJitterRaisedTheirStepTolerance) {
  const Take take = jittery_take(Unit::m);
  const DetectionSettings settings;
  const Detection d = detect_constraints(take, settings, 1);
  ASSERT_EQ(d.raised_steps.size(), 1u);
  const RaisedStep& r = d.raised_steps[0];
  EXPECT_EQ(r.object, 0u);
  EXPECT_FALSE(r.reference);
  // The tolerance the pair was examined with, exactly.
  EXPECT_EQ(r.step, noise_adapted_step(take.objects[0].world, zone_of(take, 0, settings),
                                       d.tolerances.step));
  EXPECT_GT(r.step, 2.0 * d.tolerances.step);

  DetectionSettings fixed;
  fixed.adapt_to_noise = false;
  EXPECT_TRUE(detect_constraints(take, fixed, 1).raised_steps.empty());
}

// The reports give the raised tolerance in m/s: the same in any length unit of the file.
TEST(DetectConstraints, RaisedSpeedTolerancesDoNotDependOnTheUnit) {
  const Take metres = jittery_take(Unit::m);
  const Take millimetres = jittery_take(Unit::mm);
  const DetectionSettings settings;
  const DetectionCounts m = detection_counts(detect_constraints(metres, settings, 1), metres);
  const DetectionCounts mm =
      detection_counts(detect_constraints(millimetres, settings, 1), millimetres);
  ASSERT_EQ(m.raised_speed_tolerances.size(), 1u);
  ASSERT_EQ(mm.raised_speed_tolerances.size(), 1u);
  const double speed = m.raised_speed_tolerances[0].speed;
  EXPECT_GT(speed, 2.0 * settings.speed_tolerance);
  EXPECT_NEAR(mm.raised_speed_tolerances[0].speed, speed, 1e-9 * speed);
  EXPECT_EQ(mm.raised_speed_tolerances[0].object, 0u);
}

}  // namespace
}  // namespace stillpoint
