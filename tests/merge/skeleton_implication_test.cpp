// The minimal set along a skeleton: a constraint between two segments that follows from
// their constraints against a segment between them is left out; pairs one joint apart,
// props and constraints against the world are always kept.

#include "merge/skeleton_implication.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "merge/detect_constraints.hpp"
#include "synthetic/synthetic_take.hpp"
#include "test_support.hpp"

namespace stillpoint {
namespace {

using test::constraint;
constexpr auto kRigid = ConstraintKind::rigid;
constexpr auto kLine = ConstraintKind::line;

// thigh (0) <- shank (1) <- foot (2) <- toe (3); the hip (4) is another root.
std::vector<SkeletonObject> leg() {
  return {{std::nullopt, false, 0.2},
          {0, false, 0.2},
          {1, false, 0.1},
          {2, false, 0.05},
          {std::nullopt, false, 0.1}};
}

TEST(SkeletonImplication, HierarchyDistanceCountsTheJointsBetween) {
  std::vector<SkeletonObject> objects = leg();
  objects.push_back({1, false, 0.1});  // 5: a branch off the shank
  EXPECT_EQ(hierarchy_distance(objects, 0, 3), 3u);
  EXPECT_EQ(hierarchy_distance(objects, 3, 0), 3u);
  EXPECT_EQ(hierarchy_distance(objects, 3, 5), 3u);  // toe, foot, shank, branch
  EXPECT_EQ(hierarchy_distance(objects, 2, 2), 0u);
  EXPECT_EQ(hierarchy_distance(objects, 1, 2), 1u);
  EXPECT_FALSE(hierarchy_distance(objects, 0, 4));
}

// The foot's ankle hinge against the shank, and the shank rigid on the thigh (a locked
// knee): the foot turns about the same line against the thigh, which says nothing new.
std::vector<Constraint> locked_knee(const Eigen::Vector3d& foot_axis) {
  Constraint knee = constraint(1, 0, 0, 100, kRigid);
  Constraint ankle = constraint(2, 1, 10, 60, kLine);
  ankle.local_point = {0.0, 0.05, 0.0};
  ankle.local_direction = {1.0, 0.0, 0.0};
  ankle.point = {0.0, -0.4, 0.0};
  ankle.direction = {1.0, 0.0, 0.0};
  Constraint foot_thigh = constraint(2, 0, 20, 50, kLine);
  foot_thigh.local_point = {0.05, 0.05, 0.0};  // further along the same line
  foot_thigh.local_direction = foot_axis;
  foot_thigh.point = {0.05, -0.8, 0.0};
  foot_thigh.direction = {1.0, 0.0, 0.0};
  return {knee, ankle, foot_thigh};
}

TEST(SkeletonImplication, AConstraintThroughALockedJointIsLeftOut) {
  const std::vector<Constraint> all = locked_knee({1.0, 0.0, 0.0});
  const std::vector<Constraint> kept = without_implied_along_skeleton(all, leg(), 0.01);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(all.size() - kept.size(), 1u);
  EXPECT_EQ(kept[0].object, 1u);  // the knee and the ankle, in their order
  EXPECT_EQ(kept[1].object, 2u);
  EXPECT_EQ(kept[1].reference, 1u);
  // Another line of the foot (tilted 11 degrees) is news.
  EXPECT_EQ(without_implied_along_skeleton(locked_knee(Eigen::Vector3d(1.0, 0.2, 0.0).normalized()),
                                           leg(), 0.01)
                .size(),
            3u);
  // So is the line when the knee is locked over part of its frames only.
  std::vector<Constraint> part = locked_knee({1.0, 0.0, 0.0});
  part[0].end = 30;
  EXPECT_EQ(without_implied_along_skeleton(part, leg(), 0.01).size(), 3u);
  // A prop keeps its constraints (the hand holding it, not the forearm, is what it needs).
  std::vector<SkeletonObject> prop_foot = leg();
  prop_foot[2].prop = true;
  EXPECT_EQ(without_implied_along_skeleton(locked_knee({1.0, 0.0, 0.0}), prop_foot, 0.01).size(),
            3u);
}

// The other way round: the foot rigid on the shank (a locked ankle) and the shank turning
// about the knee's hinge on the thigh: the foot turns about that hinge too, a line in the
// thigh's coordinates.
TEST(SkeletonImplication, AConstraintThroughALockedJointOnTheOtherSide) {
  Constraint ankle = constraint(2, 1, 0, 100, kRigid);
  Constraint knee = constraint(1, 0, 0, 100, kLine);
  knee.point = {0.0, -0.4, 0.0};  // thigh coordinates
  knee.direction = {1.0, 0.0, 0.0};
  Constraint foot_thigh = constraint(2, 0, 20, 50, kLine);
  foot_thigh.point = {0.1, -0.4, 0.005};
  foot_thigh.direction = {-1.0, 0.0, 0.0};
  foot_thigh.local_point = {3.0, 3.0, 3.0};  // the foot's coordinates: not compared
  foot_thigh.local_direction = {0.0, 0.0, 1.0};
  EXPECT_EQ(without_implied_along_skeleton({ankle, knee, foot_thigh}, leg(), 0.01).size(), 2u);
  foot_thigh.point.z() = 0.02;  // 2 cm off the knee's line
  EXPECT_EQ(without_implied_along_skeleton({ankle, knee, foot_thigh}, leg(), 0.01).size(), 3u);
}

// Only through a segment nearer to both: pairs one joint apart are never left out (the
// shank against the thigh, although the foot rigid on both would imply it), nor are
// constraints against the world.
TEST(SkeletonImplication, PairsOneJointApartAndTheWorldAreKept) {
  const std::vector<Constraint> all = {
      constraint(1, 0, 0, 100, kRigid), constraint(2, 1, 0, 100, kRigid),
      constraint(2, 0, 0, 100, kRigid), constraint(0, std::nullopt, 0, 100, kRigid),
      constraint(1, std::nullopt, 0, 100, kRigid)};
  const std::vector<Constraint> kept = without_implied_along_skeleton(all, leg(), 0.01);
  EXPECT_EQ(all.size() - kept.size(), 1u);  // the foot against the thigh, through the shank
  ASSERT_EQ(kept.size(), 4u);
  EXPECT_TRUE(std::none_of(kept.begin(), kept.end(), [](const Constraint& c) {
    return c.object == 2 && c.reference == std::optional<std::size_t>(0);
  }));
  // The toe against the thigh, three joints apart, follows through the foot (rigid on the
  // thigh only through the shank: that constraint is left out too, and follows in turn).
  std::vector<Constraint> longer = all;
  longer.push_back(constraint(3, 2, 0, 100, kRigid));
  longer.push_back(constraint(3, 0, 0, 100, kRigid));
  EXPECT_EQ(without_implied_along_skeleton(longer, leg(), 0.01).size(), 5u);
}

// End to end on motion with known constraints: a thigh swinging through space, the knee
// locked, the ankle a hinge. With every pair examined, the thigh-foot hinge follows from the
// locked knee and the ankle hinge and is left out; the ankle hinge and the knee are kept.
TEST(SkeletonImplication, ALegWithALockedKneeKeepsTheAnkleHinge) {
  using namespace synthetic;
  const double fps = 60.0;
  SyntheticTake s(fps, 121);
  const auto thigh = [](double t) {
    return pose(rotation({0, 0, 1}, 0.4 * std::sin(2.0 * t)) * rotation({1, 0, 0}, 0.3 * t),
                Eigen::Vector3d(0.4 * t, 0.9 + 0.05 * std::sin(3.0 * t), 0.1 * t));
  };
  const auto offset = [](const RigidTransform& parent, const Eigen::Matrix3d& r) {
    return pose(parent.rotation * r, parent.apply({0.0, -0.4, 0.0}));
  };
  const auto shank = [&](double t) { return offset(thigh(t), rotation({1, 0, 0}, 0.2)); };
  const auto foot = [&](double t) {
    return offset(shank(t), rotation({1, 0, 0}, 0.6 * std::sin(2.5 * t)));
  };
  const std::size_t a = s.add("Thigh", thigh, {{0, 0, 0}, {0, -0.4, 0}});
  const std::size_t b = s.add("Shank", shank, {{0, 0, 0}, {0, -0.4, 0}}, false, a);
  const std::size_t c = s.add("Foot", foot, {{0, 0, 0}, {0, -0.05, 0.15}}, false, b);
  DetectionSettings settings;
  settings.references = {"all"};
  const Detection d = detect_constraints(s.take(), settings);
  const auto between = [&](std::size_t object, std::size_t reference) {
    std::vector<Constraint> out;
    for (const Constraint& k : d.constraints) {
      if (k.object == object && k.reference == std::optional<std::size_t>(reference)) {
        out.push_back(k);
      }
    }
    return out;
  };
  const std::vector<Constraint> knee = between(b, a);
  ASSERT_EQ(knee.size(), 1u);
  EXPECT_EQ(knee[0].kind, ConstraintKind::rigid);
  EXPECT_EQ(knee[0].end - knee[0].start, 120u);
  const std::vector<Constraint> ankle = between(c, b);
  ASSERT_FALSE(ankle.empty());
  EXPECT_TRUE(std::all_of(ankle.begin(), ankle.end(),
                          [](const Constraint& k) { return k.kind == ConstraintKind::line; }));
  EXPECT_TRUE(between(c, a).empty());
  EXPECT_EQ(d.implied_along_skeleton, ankle.size());
  // Kept on request: the thigh-foot hinge is listed, and nothing is counted as left out.
  settings.keep_implied = true;
  const Detection all = detect_constraints(s.take(), settings);
  EXPECT_EQ(all.implied_along_skeleton, 0u);
  EXPECT_EQ(all.constraints.size(), d.constraints.size() + ankle.size());
  EXPECT_TRUE(std::any_of(all.constraints.begin(), all.constraints.end(), [&](const Constraint& k) {
    return k.object == c && k.reference == std::optional<std::size_t>(a) &&
           k.kind == ConstraintKind::line;
  }));
}

}  // namespace
}  // namespace stillpoint
