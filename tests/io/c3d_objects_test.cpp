#include "io/c3d_objects.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "io/c3d_test_file.hpp"

namespace stillpoint {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// A box of four markers (mm) turning about z and rising, a hand marker, and a segment's
// coordinate system (origin, anterior, lateral, proximal ends, axes 100 mm) turning about x.
C3dFile scene(std::size_t frames) {
  const std::vector<Eigen::Vector3d> box{{0, 0, 0}, {300, 0, 0}, {300, 200, 0}, {0, 200, 100}};
  C3dFile f;
  f.labels = {"box:a", "box:b", "box:c", "box:d", "Sub:WRIST", "FOOO", "FOOA", "FOOL", "FOOP"};
  f.frames = frames;
  f.rate = 100.0;
  f.units = "mm";
  for (std::size_t i = 0; i < frames; ++i) {
    const double t = static_cast<double>(i);
    const Eigen::Matrix3d r = Eigen::AngleAxisd(0.01 * t, Eigen::Vector3d::UnitZ()).matrix();
    const Eigen::Vector3d move(5.0 * t, 0.0, 2.0 * t);
    for (std::size_t k = 0; k < box.size(); ++k) {
      const Eigen::Vector3d x = r * box[k] + move;
      // Marker d is not seen on frame 3: the pose still comes from the other three.
      const bool seen = !(k == 3 && i == 3);
      for (int c = 0; c < 3; ++c) {
        f.positions.push_back(seen ? x[c] : kNan);
      }
    }
    // The wrist is not seen on frames 1 and 2: filled linearly.
    const Eigen::Vector3d wrist(1000.0 + 10.0 * t, 0.0, 0.0);
    for (int c = 0; c < 3; ++c) {
      f.positions.push_back(i == 1 || i == 2 ? kNan : wrist[c]);
    }
    const Eigen::Matrix3d q = Eigen::AngleAxisd(0.02 * t, Eigen::Vector3d::UnitX()).matrix();
    const Eigen::Vector3d origin(0.0, 500.0, 50.0);
    const Eigen::Vector3d ends[4] = {origin, origin + q * Eigen::Vector3d(100, 0, 0),
                                     origin + q * Eigen::Vector3d(0, 100, 0),
                                     origin + q * Eigen::Vector3d(0, 0, 100)};
    for (const Eigen::Vector3d& e : ends) {
      for (int c = 0; c < 3; ++c) {
        f.positions.push_back(e[c]);
      }
    }
  }
  return f;
}

TEST(C3dObjects, RigidClustersSegmentsAndMarkers) {
  const C3dFile file = scene(6);
  const std::vector<Object> objects = c3d_objects(file, 0, 0.001);
  ASSERT_EQ(objects.size(), 3u);
  const Object& box = objects[0];
  EXPECT_EQ(box.name, "box");
  EXPECT_TRUE(box.prop);
  EXPECT_EQ(box.zone.size(), 5u);  // the centroid and the four markers
  // The cluster's pose carries its markers' reference positions onto every frame, frame 3
  // (marker d unseen) included: the motion is recovered exactly, up to rounding.
  for (std::size_t i = 0; i < file.frames; ++i) {
    for (std::size_t k = 0; k < 3; ++k) {
      const Eigen::Vector3d x(file.at(i, k));
      EXPECT_LT((box.world[i].apply(box.zone[k + 1]) - x).norm(), 1e-9) << i << " " << k;
    }
    const Eigen::Matrix3d relative = box.world[0].rotation.transpose() * box.world[i].rotation;
    EXPECT_NEAR(Eigen::AngleAxisd(relative).angle(), 0.01 * static_cast<double>(i), 1e-12);
  }
  const Object& wrist = objects[1];
  EXPECT_EQ(wrist.name, "Sub:WRIST");
  EXPECT_FALSE(wrist.prop);
  EXPECT_TRUE(wrist.world[1].rotation.isIdentity());
  EXPECT_DOUBLE_EQ(wrist.world[1].translation.x(), 1010.0);
  EXPECT_DOUBLE_EQ(wrist.world[2].translation.x(), 1020.0);
  EXPECT_EQ(wrist.filled_frames(), 2u);
  EXPECT_EQ(wrist.filled, (std::vector<char>{0, 1, 1, 0, 0, 0}));
  EXPECT_TRUE(box.filled.empty());  // three of four markers still pose it
  const Object& foot = objects[2];
  EXPECT_EQ(foot.filled_frames(), 0u);
  EXPECT_EQ(foot.name, "FOO");
  EXPECT_FALSE(foot.prop);
  ASSERT_EQ(foot.zone.size(), 2u);
  EXPECT_NEAR(foot.zone[1].z(), 100.0, 1e-9);  // the proximal end on the third axis
  for (std::size_t i = 0; i < file.frames; ++i) {
    EXPECT_LT((foot.world[i].apply(foot.zone[1]) - Eigen::Vector3d(file.at(i, 8))).norm(), 1e-9);
  }
}

// A subject of one or two markers beside a person (markers on skin) is a prop: a ball, a
// bat; beside nothing but a cluster, or two that do not keep their distance, it is not.
TEST(C3dObjects, SmallSubjectsBesideAPersonAreProps) {
  C3dFile f;
  f.labels = {"P:HEAD",  "P:WRIST",  "P:ELBOW", "Ball:Ball",
              "Bat:Top", "Bat:Knob", "Rope:A",  "Rope:B"};
  f.frames = 20;
  f.rate = 100.0;
  f.units = "mm";
  for (std::size_t i = 0; i < f.frames; ++i) {
    const double t = static_cast<double>(i);
    const double elbow = 300.0 + 5.0 * t;  // the arm folds: no fixed distance
    const std::vector<Eigen::Vector3d> p{
        {0, 0, 1700}, {10 * t, 0, 1000}, {10 * t, elbow, 1000}, {10 * t, 50, 1000}, {t, 0, 0},
        {t, 0, 800},  {0, 0, 0},         {0, 10 * t, 0}};
    for (const Eigen::Vector3d& x : p) {
      for (int c = 0; c < 3; ++c) {
        f.positions.push_back(x[c]);
      }
    }
  }
  const std::vector<Object> objects = c3d_objects(f, 0, 0.001);
  ASSERT_EQ(objects.size(), 8u);
  for (const Object& o : objects) {
    const bool prop = o.name == "Ball:Ball" || o.name.rfind("Bat:", 0) == 0;
    EXPECT_EQ(o.prop, prop) << o.name;
  }
  // Beside a cluster alone, a one-marker subject is no prop (RigidClustersSegmentsAndMarkers:
  // Sub:WRIST beside the box).
}

TEST(C3dObjects, MarkersOnSkinAreNoCluster) {
  C3dFile file = scene(6);
  // Markers b and d slide 20 mm from the others, each its own way: half the group moves, so
  // it is no rigid body.
  for (std::size_t i = 0; i < file.frames; ++i) {
    file.positions[3 * (i * file.points() + 1) + 1] += 4.0 * static_cast<double>(i);
    file.positions[3 * (i * file.points() + 3) + 0] += 4.0 * static_cast<double>(i);
  }
  const std::vector<Object> objects = c3d_objects(file, 0, 0.001);
  ASSERT_EQ(objects.size(), 6u);
  EXPECT_EQ(objects[0].name, "box:a");
  EXPECT_FALSE(objects[0].prop);
  // The limit is physical: in a file in micrometres the same slide is 20 um, a rigid body.
  EXPECT_EQ(c3d_objects(file, 0, 1e-6).size(), 3u);
}

TEST(C3dObjects, AMarkerComeLooseLeavesTheRestOfTheBox) {
  C3dFile file = scene(6);
  // Marker b slides 20 mm from the others: the box is a, c and d, b a marker of its own.
  for (std::size_t i = 0; i < file.frames; ++i) {
    file.positions[3 * (i * file.points() + 1) + 1] += 4.0 * static_cast<double>(i);
  }
  const std::vector<Object> objects = c3d_objects(file, 0, 0.001);
  ASSERT_EQ(objects.size(), 4u);
  EXPECT_EQ(objects[0].name, "box");
  EXPECT_TRUE(objects[0].prop);
  EXPECT_EQ(objects[0].zone.size(), 4u);  // the centroid and three markers
  // On frame 3 only a and c are seen (d is not): the pose there is interpolated.
  EXPECT_EQ(objects[0].filled, (std::vector<char>{0, 0, 0, 1, 0, 0}));
  for (std::size_t i = 0; i < file.frames; ++i) {
    if (i == 3) {
      continue;
    }
    EXPECT_LT(
        (objects[0].world[i].apply(objects[0].zone[1]) - Eigen::Vector3d(file.at(i, 0))).norm(),
        1e-9);
  }
  EXPECT_EQ(objects[1].name, "box:b");
  EXPECT_FALSE(objects[1].prop);
  EXPECT_EQ(objects[2].name, "Sub:WRIST");
}

TEST(C3dObjects, ClustersWithoutASubjectPrefixAreFoundByTheirLabelsStem) {
  C3dFile file = scene(6);
  const std::vector<std::vector<std::string>> namings{
      {"Box_1", "Box_2", "Box_3", "Box_4"},
      {"box1", "box2", "box3", "box10"},
      {"Box_front", "Box_back", "Box_left", "Box_top"}};
  for (const std::vector<std::string>& names : namings) {
    std::copy(names.begin(), names.end(), file.labels.begin());
    const std::vector<Object> objects = c3d_objects(file, 0, 0.001);
    ASSERT_EQ(objects.size(), 3u) << names[0];
    EXPECT_EQ(objects[0].name, names[0].substr(0, 3));
    EXPECT_TRUE(objects[0].prop);
  }
  // Labels that share no stem stay markers of their own, however rigid.
  const std::vector<std::string> plain{"LHEE", "LTOE", "LANK", "LKNE"};
  std::copy(plain.begin(), plain.end(), file.labels.begin());
  const std::vector<Object> objects = c3d_objects(file, 0, 0.001);
  ASSERT_EQ(objects.size(), 6u);
  EXPECT_EQ(objects[0].name, "LHEE");
  EXPECT_FALSE(objects[0].prop);
}

TEST(C3dObjects, ModelOutputsAndUnseenMarkersAreLeftOut) {
  C3dFile file = scene(4);
  file.derived = {"Sub:WRIST"};
  EXPECT_EQ(c3d_objects(file, 0, 0.001).size(), 2u);
  file.derived.clear();
  for (std::size_t i = 0; i < file.frames; ++i) {
    file.positions[3 * (i * file.points() + 4)] = kNan;  // the wrist, never seen
  }
  EXPECT_EQ(c3d_objects(file, 0, 0.001).size(), 2u);
}

}  // namespace
}  // namespace stillpoint
