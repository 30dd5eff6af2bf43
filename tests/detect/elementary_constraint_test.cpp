#include "detect/elementary_constraint.hpp"

#include <gtest/gtest.h>

#include "synthetic/synthetic_take.hpp"

namespace stillpoint {
namespace {

using synthetic::about_line;
using synthetic::pose;

Zone segment_zone(double radius) {
  Zone z;
  z.points = {{0, 0, 0}, {0.2, 0, 0}};
  z.radius = radius;
  z.centre = {0.1, 0, 0};
  return z;
}

std::vector<RigidTransform> poses_of(const synthetic::PoseAt& f, std::size_t n, double fps) {
  std::vector<RigidTransform> out;
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(f(static_cast<double>(i) / fps));
  }
  return out;
}

TEST(ElementaryConstraint, StillBodyIsRigidEveryStep) {
  const auto e = elementary_constraints(poses_of(
                                            [](double) {
                                              return pose(Eigen::Matrix3d::Identity(), {1, 2, 3});
                                            },
                                            5, 30),
                                        segment_zone(0.1), 0.01);
  ASSERT_EQ(e.size(), 4u);
  for (const auto& c : e) {
    EXPECT_EQ(c.kind, ElementaryKind::rigid);
  }
}

TEST(ElementaryConstraint, HingeGivesItsAxisAndCylinder) {
  const Eigen::Vector3d c(0.05, 0.02, 0), u = Eigen::Vector3d(0, 0.3, 1).normalized();
  const auto e =
      elementary_constraints(poses_of([&](double t) { return about_line(c, u, 2.0 * t); }, 4, 30),
                             segment_zone(0.1), 0.001);
  ASSERT_EQ(e.size(), 3u);
  for (const auto& k : e) {
    ASSERT_EQ(k.kind, ElementaryKind::line);
    EXPECT_GT(std::abs(k.direction.dot(u)), 1 - 1e-12);
    const Eigen::Vector3d w = k.point - c;
    EXPECT_LT((w - w.dot(u) * u).norm(), 1e-12);
    // r = eps / (2 sin(theta/2)) for zero pitch.
    EXPECT_NEAR(k.radius, 0.001 / (2 * std::sin(1.0 / 30)), 1e-12);
    EXPECT_NEAR(k.angle(), 2.0 / 30, 1e-12);
  }
}

TEST(ElementaryConstraint, AxisOutsideTheZoneGivesNothing) {
  const auto e = elementary_constraints(poses_of(
                                            [](double t) {
                                              return about_line({0, 3, 0}, {0, 0, 1}, 2.0 * t);
                                            },
                                            4, 30),
                                        segment_zone(0.1), 0.001);
  EXPECT_TRUE(e.empty());
}

TEST(ElementaryConstraint, ScrewAndSlideGiveNothing) {
  const auto screw =
      elementary_constraints(poses_of(
                                 [](double t) {
                                   RigidTransform m = about_line({0, 0, 0}, {0, 0, 1}, 2.0 * t);
                                   m.translation.z() += 0.5 * t;
                                   return m;
                                 },
                                 4, 30),
                             segment_zone(0.1), 0.001);
  EXPECT_TRUE(screw.empty());
  const auto slide =
      elementary_constraints(poses_of(
                                 [](double t) {
                                   return pose(Eigen::Matrix3d::Identity(), {0.5 * t, 0, 0});
                                 },
                                 4, 30),
                             segment_zone(0.1), 0.001);
  EXPECT_TRUE(slide.empty());
}

TEST(ElementaryConstraint, NearIdentityStepIsRigidNotALine) {
  const auto e = elementary_constraints(poses_of(
                                            [](double t) {
                                              return about_line({5, 5, 5}, {1, 0, 0}, 1e-14 * t);
                                            },
                                            3, 30),
                                        segment_zone(0.1), 1e-6);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].kind, ElementaryKind::rigid);
}

TEST(ElementaryConstraint, ZeroLengthZoneAndHalfTurn) {
  Zone ball;
  ball.points = {{0, 0, 0}};
  ball.radius = 0.05;
  // Half turns about an axis through the zone: a line each step.
  const auto e =
      elementary_constraints(poses_of(
                                 [](double t) {
                                   return about_line({0.01, 0, 0}, {0, 1, 0}, M_PI * t * 30);
                                 },
                                 3, 30),
                             ball, 1e-3);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].kind, ElementaryKind::line);
  EXPECT_NEAR(e[0].angle(), M_PI, 1e-12);
  EXPECT_GT(std::abs(e[0].direction.y()), 1 - 1e-12);
}

}  // namespace
}  // namespace stillpoint
