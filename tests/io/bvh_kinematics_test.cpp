#include "io/bvh_kinematics.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "io/bvh_file.hpp"
#include "io/bvh_test_text.hpp"
#include "io/reference_fk.hpp"
#include "test_support.hpp"

namespace stillpoint {
namespace {

Eigen::Matrix3d rot(int axis, double deg) {
  return Eigen::AngleAxisd(deg * M_PI / 180.0, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
}

TEST(BvhKinematics, RotationsComposeInFileOrder) {
  // Every permutation of three rotation channels: the local rotation is the product in the
  // order the channels are listed.
  const char* names[3] = {"Xrotation", "Yrotation", "Zrotation"};
  int order[3] = {0, 1, 2};
  do {
    BvhJoint j;
    for (int k = 0; k < 3; ++k) {
      j.channels.push_back(static_cast<BvhChannel>(3 + order[k]));
    }
    const double v[3] = {30.0, -50.0, 110.0};
    const Eigen::Matrix3d expected =
        rot(order[0], v[0]) * rot(order[1], v[1]) * rot(order[2], v[2]);
    EXPECT_LT((bvh_local_transform(j, v).rotation - expected).norm(), 1e-14)
        << names[order[0]] << names[order[1]] << names[order[2]];
  } while (std::next_permutation(order, order + 3));
}

TEST(BvhKinematics, PositionChannelsReplaceOffset) {
  BvhJoint j;
  j.offset = {5, 6, 7};
  j.channels = {BvhChannel::Zrotation, BvhChannel::Xposition, BvhChannel::Zposition};
  const double v[3] = {90.0, 1.0, 2.0};
  const RigidTransform t = bvh_local_transform(j, v);
  EXPECT_EQ(t.translation, Eigen::Vector3d(1.0, 6.0, 2.0));
  EXPECT_LT((t.rotation - rot(2, 90)).norm(), 1e-15);
}

TEST(BvhKinematics, WorldPosesZonesAndProps) {
  const BvhFile f = parse_bvh(test::small_bvh(), "small.bvh");
  const std::vector<Object> objects = bvh_objects(f, 3);
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[0].file, 3u);
  EXPECT_FALSE(objects[0].prop);
  // The root has position channels; the knee's offset is its OFFSET on every frame.
  EXPECT_FALSE(objects[0].fixed_offset);
  EXPECT_TRUE(objects[1].fixed_offset);
  // Frame 1: root at (1, 20, 0), no root rotation; knee rotated 20 degrees about Z.
  EXPECT_LT((objects[1].world[1].translation - Eigen::Vector3d(1, 10, 0)).norm(), 1e-12);
  const Eigen::Vector3d foot = objects[1].world[1].apply(objects[1].zone.back());
  const Eigen::Vector3d expected =
      Eigen::Vector3d(1, 10, 0) + rot(2, 20) * Eigen::Vector3d(0, -10, 0);
  EXPECT_LT((foot - expected).norm(), 1e-12);
  // Zones: the root spans to the knee, the knee to its End Site.
  ASSERT_EQ(objects[0].zone.size(), 2u);
  EXPECT_EQ(objects[0].zone[1], Eigen::Vector3d(0, -10, 0));
  ASSERT_EQ(objects[1].zone.size(), 2u);
}

TEST(BvhKinematics, MatchesIndependentForwardKinematicsOnTheBundledTake) {
  const BvhFile f = read_bvh(test::bundled_take());
  const test::RefBvh ref = test::read_reference_bvh(test::bundled_take());
  const std::vector<Object> objects = bvh_objects(f, 0);
  ASSERT_EQ(objects.size(), ref.joints.size());
  ASSERT_EQ(f.frames, ref.frames.size());
  for (std::size_t fr = 0; fr < f.frames; fr += 37) {
    const auto pos = ref.positions(fr);
    for (std::size_t j = 0; j < objects.size(); ++j) {
      EXPECT_LT((objects[j].world[fr].translation - pos[j]).norm(), 1e-9)
          << objects[j].name << " frame " << fr;
    }
  }
}

TEST(BvhKinematics, PosesDoNotDependOnTheThreadCount) {
  const BvhFile f = read_bvh(test::bundled_take());
  const std::vector<Object> one = bvh_objects(f, 0, 1);
  const std::vector<Object> two = bvh_objects(f, 0, 2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t j = 0; j < one.size(); ++j) {
    for (std::size_t i = 0; i < f.frames; ++i) {
      ASSERT_EQ(one[j].world[i].rotation, two[j].world[i].rotation);
      ASSERT_EQ(one[j].world[i].translation, two[j].world[i].translation);
    }
  }
}

}  // namespace
}  // namespace stillpoint
