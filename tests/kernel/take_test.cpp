#include "kernel/take.hpp"

#include <gtest/gtest.h>

#include <functional>

#include <Eigen/Geometry>

namespace stillpoint {
namespace {

TEST(Take, FpsSnapsToWholeRates) {
  EXPECT_EQ(fps_from_frame_time(0.0333333), 30.0);
  EXPECT_EQ(fps_from_frame_time(0.016667), 60.0);
  EXPECT_EQ(fps_from_frame_time(0.0083333), 120.0);
  EXPECT_EQ(fps_from_frame_time(0.008333334), 120.0);
  EXPECT_EQ(fps_from_frame_time(0.01), 100.0);
  EXPECT_EQ(fps_from_frame_time(1.0 / 24.0), 24.0);
  // NTSC 29.97 is a real rate, not a rounding error.
  EXPECT_NEAR(fps_from_frame_time(1.0 / 29.97), 29.97, 1e-9);
}

TEST(Take, DurationAndLookups) {
  Take take;
  take.frames = 121;
  take.fps = 120.0;
  EXPECT_DOUBLE_EQ(take.duration(), 1.0);
  take.objects.resize(3);
  take.objects[0].name = "Hips";
  take.objects[1].name = "LeftUpLeg";
  take.objects[1].parent = 0;
  take.objects[2].name = "RightUpLeg";
  take.objects[2].parent = 0;
  EXPECT_EQ(find_object(take, "RightUpLeg"), 2u);
  EXPECT_FALSE(find_object(take, "Head"));
  EXPECT_EQ(children_of(take, 0), (std::vector<std::size_t>{1, 2}));
  EXPECT_TRUE(children_of(take, 1).empty());
}

// Objects of one file from their parents (-1: a root).
std::vector<Object> hierarchy(const std::vector<int>& parents) {
  std::vector<Object> objects(parents.size());
  for (std::size_t i = 0; i < parents.size(); ++i) {
    if (parents[i] >= 0) {
      objects[i].parent = static_cast<std::size_t>(parents[i]);
    }
  }
  mark_props(objects);
  return objects;
}

std::vector<bool> props(const std::vector<Object>& objects) {
  std::vector<bool> out;
  for (const Object& o : objects) {
    out.push_back(o.prop);
  }
  return out;
}

TEST(Take, PropsAreLoneRootsAndSmallHierarchiesBesideASkeleton) {
  // A five-joint skeleton, a lone ball, a box with its lid.
  EXPECT_EQ(props(hierarchy({-1, 0, 1, 1, 0, -1, -1, 6})),
            (std::vector<bool>{false, false, false, false, false, true, true, true}));
  // A lone root is a prop; a small skeleton on its own, or two of the same size, are not.
  EXPECT_EQ(props(hierarchy({-1})), (std::vector<bool>{true}));
  EXPECT_EQ(props(hierarchy({-1, 0})), (std::vector<bool>{false, false}));
  EXPECT_EQ(props(hierarchy({-1, 0, 1, -1, 3, 4})), std::vector<bool>(6, false));
  // A hierarchy of more than kMaxPropParts objects is a skeleton, whatever is beside it.
  std::vector<int> parents{-1};
  for (int k = 1; k < 10; ++k) {
    parents.push_back(k - 1);
  }
  parents.push_back(-1);
  for (std::size_t k = 1; k <= kMaxPropParts; ++k) {
    parents.push_back(10);
  }
  std::vector<bool> expected(parents.size(), false);
  EXPECT_EQ(props(hierarchy(parents)), expected);
}

TEST(Take, PropsDecidedByTheFileStay) {
  // A lone marker that the file says is no prop, and a six-part object it says is one.
  std::vector<Object> objects = hierarchy({-1, 0, 1, 1, 0, -1, -1, 6, 6, 6, 6, 6});
  objects[5].prop = false;
  objects[5].prop_from_file = true;
  for (std::size_t k = 6; k < objects.size(); ++k) {
    objects[k].prop = true;
    objects[k].prop_from_file = true;
  }
  mark_props(objects);
  std::vector<bool> expected(objects.size(), false);
  for (std::size_t k = 6; k < objects.size(); ++k) {
    expected[k] = true;
  }
  EXPECT_EQ(props(objects), expected);
}

// Objects of one hierarchy posed on `frames` frames: object k at world translation
// position(k, f), no rotation.
std::vector<Object> posed(
    const std::vector<int>& parents, std::size_t frames,
    const std::function<Eigen::Vector3d(std::size_t, std::size_t)>& position) {
  std::vector<Object> objects = hierarchy(parents);
  for (std::size_t k = 0; k < objects.size(); ++k) {
    objects[k].world.resize(frames);
    for (std::size_t f = 0; f < frames; ++f) {
      objects[k].world[f].translation = position(k, f);
    }
  }
  return objects;
}

TEST(Take, DetachedJointsWithSmallSubtreesAreProps) {
  // Hips (0) with a spine (1) and a head (2) at fixed offsets, and a ball (3) with a seam (4)
  // thrown up from the hips: the ball's offset grows from 10 to 60 units.
  std::vector<Object> ball =
      posed({-1, 0, 1, 0, 3}, 20, [](std::size_t k, std::size_t f) -> Eigen::Vector3d {
        const double t = static_cast<double>(f);
        const Eigen::Vector3d hips(t, 100.0, 0.0);
        const double up[] = {0.0, 20.0, 40.0, 10.0 + 2.5 * t, 12.0 + 2.5 * t};
        return hips + Eigen::Vector3d(0.0, up[k], 0.0);
      });
  mark_detached_props(ball);
  EXPECT_EQ(props(ball), (std::vector<bool>{false, false, false, true, true}));
  // The hips carried by a root that stays put: the hips' offset grows by metres, but five
  // objects ride on it, a skeleton, not a prop.
  std::vector<Object> travel =
      posed({-1, 0, 1, 2, 1, 4}, 20, [](std::size_t k, std::size_t f) -> Eigen::Vector3d {
        const double t = static_cast<double>(f);
        return k == 0 ? Eigen::Vector3d::Zero()
                      : Eigen::Vector3d(40.0 * t, 90.0 + static_cast<double>(k), 0.0);
      });
  mark_detached_props(travel);
  EXPECT_EQ(props(travel), std::vector<bool>(6, false));
  // Bones that keep their length, whatever their motion, are no props.
  std::vector<Object> bones =
      posed({-1, 0}, 20, [](std::size_t k, std::size_t f) -> Eigen::Vector3d {
        const double t = static_cast<double>(f);
        return k == 0 ? Eigen::Vector3d(t, 0.0, 0.0) : Eigen::Vector3d(t, 30.0, 0.0);
      });
  mark_detached_props(bones);
  EXPECT_EQ(props(bones), (std::vector<bool>{false, false}));
  // An object whose offset is fixed by construction is not measured.
  ball[3].fixed_offset = true;
  for (Object& o : ball) {
    o.prop = false;
  }
  mark_detached_props(ball);
  EXPECT_EQ(props(ball), std::vector<bool>(5, false));
}

TEST(Take, AZeroLengthBoneWithRoundingIsNoProp) {
  // Hips (0), a 40-unit thigh (1), and an end joint (2) on the thigh's own position, keyed by
  // its exporter with float rounding: its offset "changes" by 1e-6 units, far more than 20 %
  // of its length (0 to 1e-6), far less than 1 % of the thigh. The same joint thrown 5 units
  // away over the take is a prop.
  for (const double away : {1e-6, 5.0}) {
    std::vector<Object> leg =
        posed({-1, 0, 1}, 20, [&](std::size_t k, std::size_t f) -> Eigen::Vector3d {
          const double t = static_cast<double>(f);
          const double up[] = {100.0, 60.0, 60.0 + (f % 2 == 1 ? away * t / 19.0 : 0.0)};
          return Eigen::Vector3d(t, up[k], 0.0);
        });
    mark_detached_props(leg);
    EXPECT_EQ(props(leg), (std::vector<bool>{false, false, away > 1.0})) << away;
  }
}

TEST(Take, APropChildsPointLeavesItsParentsZone) {
  // A hand (0) whose zone holds its origin, a ball's rest position (child 1, a prop) and a
  // finger's (child 2); a box (3, a prop) with a lid (4, a prop).
  std::vector<Object> objects = hierarchy({-1, 0, 0, -1, 3});
  objects[0].zone = {{0, 0, 0}, {0, -8, 0}, {0, 3, 9}};
  objects[1].zone_point_in_parent = 1;
  objects[2].zone_point_in_parent = 2;
  objects[1].prop = true;
  objects[3].zone = {{0, 0, 0}, {0, 5, 0}};
  objects[4].zone_point_in_parent = 1;
  objects[3].prop = objects[4].prop = true;
  drop_prop_zone_points(objects);
  EXPECT_EQ(objects[0].zone, (std::vector<Eigen::Vector3d>{{0, 0, 0}, {0, 3, 9}}));
  EXPECT_FALSE(objects[1].zone_point_in_parent);
  EXPECT_EQ(objects[2].zone_point_in_parent, 1u);  // where the finger's point now is
  EXPECT_EQ(objects[3].zone.size(), 2u);           // the lid stays part of the box
  EXPECT_EQ(objects[4].zone_point_in_parent, 1u);
}

TEST(Take, ForcePlateLoadedFrames) {
  ForcePlate plate;
  plate.load = {0, 25, 30, 5, 21, 20, 40};
  using Spans = std::vector<std::pair<std::size_t, std::size_t>>;
  EXPECT_EQ(plate.loaded(20.0), (Spans{{1, 2}, {4, 4}, {6, 6}}));  // over, not at, 20 N
  EXPECT_EQ(plate.loaded(100.0), Spans{});
  EXPECT_EQ(plate.loaded(-1.0), (Spans{{0, 6}}));
}

TEST(RigidTransform, InverseAndComposition) {
  RigidTransform a;
  a.rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  a.translation = {0.5, -2.0, 3.0};
  const Eigen::Vector3d p(1.0, 2.0, -0.5);
  EXPECT_LT((a.inverse().apply(a.apply(p)) - p).norm(), 1e-12);
  const RigidTransform id = a * a.inverse();
  EXPECT_LT((id.rotation - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_LT(id.translation.norm(), 1e-12);
  EXPECT_LT(((a * a).apply(p) - a.apply(a.apply(p))).norm(), 1e-12);
}

}  // namespace
}  // namespace stillpoint
