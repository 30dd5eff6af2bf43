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

// At 60 fps for 1 s: "box" exactly still, its pose filled in (as a C3D gap is) on frames
// 20-22 and 29-31; "hand" at rest on frames 0-49, then moving, holding nothing.
Take gappy_take() {
  SyntheticTake t(60.0, 60);
  const std::vector<Eigen::Vector3d> bone = {Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0.2, 0)};
  t.add(
      "box",
      [](double) {
        return pose(Eigen::Matrix3d::Identity(), {0.0, 1.0, 0.0});
      },
      bone);
  Take take = t.take();
  take.objects[0].filled.assign(60, 0);
  for (const std::size_t f : {20, 21, 22, 29, 30, 31}) {
    take.objects[0].filled[f] = 1;
  }
  return take;
}

// With split_at_gaps no constraint spans a filled frame, and a piece between two gaps needs
// half the minimum duration, as one the take's end cuts; without, one constraint spans them.
TEST(DetectConstraints, SplitAtGapsKeepsConstraintsToMeasuredFrames) {
  const Take take = gappy_take();
  DetectionSettings settings;
  const Detection whole = detect_constraints(take, settings, 1);
  ASSERT_EQ(whole.constraints.size(), 1u);
  EXPECT_EQ(whole.constraints[0].start, 0u);
  EXPECT_EQ(whole.constraints[0].end, 59u);
  EXPECT_EQ(interpolated_frames(take, whole.constraints[0]), 6u);

  settings.split_at_gaps = true;
  const Detection split = detect_constraints(take, settings, 1);
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  for (const Constraint& c : split.constraints) {
    EXPECT_EQ(c.kind, ConstraintKind::rigid);
    EXPECT_EQ(interpolated_frames(take, c), 0u);
    spans.emplace_back(c.start, c.end);
  }
  // 0.15 s is 9 frames; 23-28 lasts 5, more than half of them.
  const std::vector<std::pair<std::size_t, std::size_t>> expected = {{0, 19}, {23, 28}, {32, 59}};
  EXPECT_EQ(spans, expected);
  EXPECT_LT(split.elementary, whole.elementary);

  // Without the gaps' allowance the middle piece would be too short: at 0.2 s (12 frames,
  // half of them 6) it is dropped.
  settings.min_duration = 0.2;
  const Detection longer = detect_constraints(take, settings, 1);
  ASSERT_EQ(longer.constraints.size(), 2u);
  EXPECT_EQ(longer.constraints[0].end, 19u);
  EXPECT_EQ(longer.constraints[1].start, 32u);
}

// A gap of the reference splits the constraints against it too.
TEST(DetectConstraints, SplitAtGapsCountsTheReferencesGaps) {
  SyntheticTake t(60.0, 60);
  const std::vector<Eigen::Vector3d> bone = {Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0.2, 0)};
  for (const char* name : {"a", "b"}) {
    t.add(
        name,
        [](double s) {
          return pose(Eigen::Matrix3d::Identity(), {0.5 * s, 1.0, 0.0});
        },
        bone);
  }
  Take take = t.take();
  take.objects[1].filled.assign(60, 0);
  take.objects[1].filled[30] = 1;
  DetectionSettings settings;
  settings.references = {"b"};
  settings.objects = {"a"};
  settings.split_at_gaps = true;
  const Detection d = detect_constraints(take, settings, 1);
  ASSERT_EQ(d.constraints.size(), 2u);
  EXPECT_EQ(d.constraints[0].end, 29u);
  EXPECT_EQ(d.constraints[1].start, 31u);
  EXPECT_EQ(d.constraints[0].reference, std::optional<std::size_t>(1));
}

}  // namespace
}  // namespace stillpoint
