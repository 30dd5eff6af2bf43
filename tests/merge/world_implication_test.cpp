// The minimal set across pairs: constraints between two objects that both rest against the
// world follow from their constraints against the world, and are left out; constraints of
// an object carried by another stay.

#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

#include "merge/detect_constraints.hpp"
#include "merge/world_implication.hpp"
#include "synthetic/synthetic_take.hpp"
#include "test_support.hpp"

namespace stillpoint {
namespace {

Constraint make(std::size_t object, std::optional<std::size_t> reference, ConstraintKind kind,
                std::size_t start, std::size_t end) {
  return test::constraint(object, reference, start, end, kind);
}

TEST(WorldImplication, NeedsBothObjectsStillOverAllTheFrames) {
  const Constraint c = make(0, 1, ConstraintKind::rigid, 10, 50);
  const std::vector<Constraint> a_rests{make(0, std::nullopt, ConstraintKind::rigid, 5, 60)};
  const std::vector<Constraint> b_rests{make(1, std::nullopt, ConstraintKind::rigid, 0, 100)};
  EXPECT_TRUE(implied_through_world(c, a_rests, b_rests, 0.1, 0.01));
  // A still from frame 20 only, or B still in two rests with a move between: not implied.
  EXPECT_FALSE(implied_through_world(c, {make(0, std::nullopt, ConstraintKind::rigid, 20, 60)},
                                     b_rests, 0.1, 0.01));
  EXPECT_FALSE(implied_through_world(c, a_rests,
                                     {make(1, std::nullopt, ConstraintKind::rigid, 0, 30),
                                      make(1, std::nullopt, ConstraintKind::rigid, 31, 100)},
                                     0.1, 0.01));
  // B only pivots about a point against the world: its frame turns, so A's rest on it is news.
  EXPECT_FALSE(implied_through_world(
      c, a_rests, {make(1, std::nullopt, ConstraintKind::point, 0, 100)}, 0.1, 0.01));
  // A constraint against the world is never implied here.
  EXPECT_FALSE(implied_through_world(make(0, std::nullopt, ConstraintKind::rigid, 10, 50), a_rests,
                                     b_rests, 0.1, 0.01));
}

TEST(WorldImplication, APivotOrHingeNeedsTheSameGeometryAgainstTheWorld) {
  const std::vector<Constraint> b_rests{make(1, std::nullopt, ConstraintKind::rigid, 0, 100)};
  Constraint pivot = make(0, 1, ConstraintKind::point, 10, 50);
  pivot.local_point = {0.1, 0.2, 0.3};
  Constraint hinge = make(0, std::nullopt, ConstraintKind::line, 0, 60);
  hinge.local_point = {0.1, 0.0, 0.3};
  hinge.local_direction = {0.0, 1.0, 0.0};
  EXPECT_TRUE(implied_through_world(pivot, {hinge}, b_rests, 0.1, 0.01));  // a point on it
  pivot.local_point = {0.15, 0.2, 0.3};                                    // 5 cm off the hinge
  EXPECT_FALSE(implied_through_world(pivot, {hinge}, b_rests, 0.1, 0.01));
  Constraint same = make(0, std::nullopt, ConstraintKind::point, 0, 60);
  same.local_point = {0.155, 0.2, 0.3};
  EXPECT_TRUE(implied_through_world(pivot, {same}, b_rests, 0.1, 0.01));

  Constraint line = make(0, 1, ConstraintKind::line, 10, 50);
  line.local_point = {0.1, 0.5, 0.3};
  line.local_direction = {0.0, -1.0, 0.0};
  EXPECT_TRUE(implied_through_world(line, {hinge}, b_rests, 0.1, 0.01));
  line.local_direction = Eigen::Vector3d(0.2, 1.0, 0.0).normalized();  // tilted 11 degrees
  EXPECT_FALSE(implied_through_world(line, {hinge}, b_rests, 0.1, 0.01));
  // A rigid constraint between the objects needs the object rigid against the world.
  EXPECT_FALSE(implied_through_world(make(0, 1, ConstraintKind::rigid, 10, 50), {hinge}, b_rests,
                                     0.1, 0.01));
}

// Either way round: a ball (object 1) rests on the floor while a hand (object 0, its
// reference) turns about the point where it touches the ball. The hand's pivot against the
// ball, in the hand's coordinates (the reference's), is its pivot against the world.
TEST(WorldImplication, EitherObjectMayBeTheOneAtRest) {
  const std::vector<double> half_length = {0.1, 0.1};
  Constraint ball_rests = make(1, std::nullopt, ConstraintKind::rigid, 0, 100);
  Constraint hand_pivots = make(0, std::nullopt, ConstraintKind::point, 0, 100);
  hand_pivots.local_point = {0.0, -0.05, 0.02};  // hand coordinates
  Constraint c = make(1, 0, ConstraintKind::point, 10, 50);
  c.point = {0.0, -0.05, 0.025};    // in the reference's (the hand's) coordinates
  c.local_point = {0.3, 0.3, 0.3};  // the ball's coordinates: not compared
  EXPECT_EQ(without_implied_through_world({ball_rests, hand_pivots, c}, half_length, 0.01).size(),
            2u);
  c.point.z() = 0.04;  // 2 cm from the hand's pivot
  EXPECT_EQ(without_implied_through_world({ball_rests, hand_pivots, c}, half_length, 0.01).size(),
            3u);
}

// A box rests, is lifted and carried by a hand, and is set down. The hand rests beside it
// for 1.5 s, then reaches for it. Against each other the two are still during the rest
// (frames 0-90) and the carry (frames 120-240), but only the carry is a constraint of its
// own: the rest follows from both resting against the world.
TEST(WorldImplication, AHandCarryingABoxIsKeptItsRestBesideTheBoxIsNot) {
  using namespace synthetic;
  const double fps = 60.0;
  SyntheticTake s(fps, 361);
  const auto lift = [](double t) {
    // Up 0.3 m and across 0.5 m between 2 s and 4 s, smoothly; at rest otherwise.
    const double x = smoothstep((t - 2.0) / 2.0);
    return Eigen::Vector3d(0.5 * x, 0.3 * std::sin(M_PI * x), 0.0);
  };
  const Eigen::Vector3d box_at(0.2, 0.8, 0.1);
  s.add(
      "Box", [&](double t) { return pose(Eigen::Matrix3d::Identity(), box_at + lift(t)); },
      {{0, 0, 0}, {0.3, 0, 0}, {0, 0.2, 0}}, true);
  // The hand rests 0.3 m from its grip until 1.5 s, reaches it at 2 s, holds the box until
  // 4 s, then leaves.
  const auto hand_at = [&](double t) {
    const Eigen::Vector3d grip = box_at + Eigen::Vector3d(0.1, 0.25, 0.0);
    const Eigen::Vector3d reach =
        Eigen::Vector3d(0.0, 0.0, 0.3) * (1.0 - smoothstep((t - 1.5) / 0.5));
    const Eigen::Vector3d away =
        t > 4.0 ? Eigen::Vector3d(0, 0.4 * (t - 4.0), 0.0) : Eigen::Vector3d::Zero();
    return pose(Eigen::Matrix3d::Identity(), grip + reach + lift(t) + away);
  };
  s.add("RightHand", hand_at, {{0, 0, 0}, {0.08, 0, 0}});
  const Detection d = detect_constraints(s.take(), DetectionSettings{});
  std::vector<Constraint> between;
  for (const Constraint& c : d.constraints) {
    if (c.reference) {
      between.push_back(c);
    }
  }
  ASSERT_EQ(between.size(), 1u);
  EXPECT_EQ(between[0].kind, ConstraintKind::rigid);
  EXPECT_LE(between[0].start, 125u);  // the carry, give or take the lift's slow ends
  EXPECT_GE(between[0].end, 235u);
  EXPECT_GT(between[0].start, 90u);  // not the rest before it
  EXPECT_EQ(d.implied_through_world, 1u);
  // Kept on request: the rest is listed too, and nothing is counted as left out.
  DetectionSettings keep;
  keep.keep_implied = true;
  const Detection all = detect_constraints(s.take(), keep);
  EXPECT_EQ(all.constraints.size(), d.constraints.size() + 1);
  EXPECT_EQ(all.implied_through_world, 0u);
}

}  // namespace
}  // namespace stillpoint
