// Scene objects (props) in the real takes of ../shared/data/mocap (skipped when absent): the
// frames in which the object moves (no constraint of it against the world) are covered by
// constraints between a hand and the object.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "io/c3d_test_file.hpp"
#include "io/take_loader.hpp"
#include "merge/detect_constraints.hpp"
#include "test_support.hpp"

namespace stillpoint {
namespace {

bool is_hand_part(const std::string& n) {
  for (const char* w : {"Hand", "WRIST", "THUMB", "INDEX", "MIDDLE", "RING", "PINKY"}) {
    if (n.find(w) != std::string::npos) {
      return true;
    }
  }
  return false;
}

// Frames on which the prop moves by its own speed: its origin faster than 5 cm/s or its
// rotation faster than 30 degrees/s (central differences; the ends copy their neighbours).
std::vector<bool> moving_by_speed(const Take& take, std::size_t p) {
  const std::vector<RigidTransform>& w = take.objects[p].world;
  std::vector<bool> out(take.frames, false);
  for (std::size_t f = 1; f + 1 < take.frames; ++f) {
    const double dt = 2.0 / take.fps;
    const double speed =
        (w[f + 1].translation - w[f - 1].translation).norm() * take.metres_per_unit / dt;
    const Eigen::Matrix3d turn = w[f + 1].rotation * w[f - 1].rotation.transpose();
    const double angle = std::acos(std::clamp((turn.trace() - 1.0) / 2.0, -1.0, 1.0));
    out[f] = speed > 0.05 || angle / dt > 30.0 * 3.14159265358979323846 / 180.0;
  }
  if (take.frames > 2) {
    out.front() = out[1];
    out.back() = out[take.frames - 2];
  }
  return out;
}

// Fraction of the prop's moving frames covered by hand-prop constraints; "moving" is both
// "no constraint of the prop against the world" and moving_by_speed: the smaller fraction.
double hand_coverage(const Take& take, const std::string& prop,
                     const DetectionSettings& settings = {}) {
  const std::size_t p = *find_object(take, prop);
  const Detection d = detect_constraints(take, settings);
  std::vector<bool> still(take.frames, false), held(take.frames, false);
  for (const Constraint& c : d.constraints) {
    std::vector<bool>* mark = nullptr;
    if (c.object == p && !c.reference) {
      mark = &still;
    } else if (c.reference == p && is_hand_part(take.objects[c.object].name)) {
      mark = &held;
    }
    for (std::size_t f = c.start; mark && f <= c.end; ++f) {
      (*mark)[f] = true;
    }
  }
  const std::vector<bool> fast = moving_by_speed(take, p);
  std::size_t moving = 0, covered = 0, moving_fast = 0, covered_fast = 0;
  for (std::size_t f = 0; f < take.frames; ++f) {
    moving += !still[f];
    covered += !still[f] && held[f];
    moving_fast += fast[f];
    covered_fast += fast[f] && held[f];
  }
  EXPECT_GT(moving, take.frames / 20) << "the prop should move in this take";
  EXPECT_GT(moving_fast, take.frames / 20) << "the prop should move in this take";
  if (moving == 0 || moving_fast == 0) {
    return 0.0;
  }
  return std::min(static_cast<double>(covered) / static_cast<double>(moving),
                  static_cast<double>(covered_fast) / static_cast<double>(moving_fast));
}

// One BVH file: an arm (Hips, Arm, Hand) swinging about Z, and a second ROOT, a box with a
// hinged lid, carried rigidly in the hand while the lid opens. The box and its lid are an
// articulated prop (mark_props): both are references by default.
std::string arm_with_box_bvh(std::size_t frames) {
  std::string t =
      "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n"
      " CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
      " JOINT Arm\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation Yrotation Xrotation\n"
      "  JOINT Hand\n  {\n   OFFSET 0 30 0\n   CHANNELS 3 Zrotation Yrotation Xrotation\n"
      "   End Site\n   {\n    OFFSET 0 8 0\n   }\n  }\n }\n}\n"
      "ROOT Box\n{\n OFFSET 0 0 0\n"
      " CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
      " JOINT Lid\n {\n  OFFSET 0 5 0\n  CHANNELS 3 Zrotation Yrotation Xrotation\n"
      "  End Site\n  {\n   OFFSET 10 0 0\n  }\n }\n}\n"
      "MOTION\nFrames: " +
      std::to_string(frames) + "\nFrame Time: 0.0083333\n";
  constexpr double kPi = 3.14159265358979323846;
  for (std::size_t f = 0; f < frames; ++f) {
    const double a = 60.0 * static_cast<double>(f) / 120.0;    // degrees: the arm swings
    const double lid = 45.0 * static_cast<double>(f) / 120.0;  // degrees: the lid opens
    const double r = a * kPi / 180.0;
    // Box origin: the hand's End Site, 38 cm up the rotated arm from the shoulder.
    char line[256];
    std::snprintf(line, sizeof line, "0 0 0 0 0 0 %.6f 0 0 0 0 0 %.6f %.6f 0 %.6f 0 0 0 0 %.6f\n",
                  a, -38.0 * std::sin(r), 10.0 + 38.0 * std::cos(r), a, lid);
    t += line;
  }
  return t;
}

TEST(Props, AHandCarriesAnArticulatedBoxFromAnExtraRoot) {
  const test::TempFile file(arm_with_box_bvh(240), "arm_box.bvh");
  const Take take = load_take({file.path()}, {Unit::cm});
  for (const char* name : {"Hips", "Arm", "Hand"}) {
    EXPECT_FALSE(take.objects[*find_object(take, name)].prop) << name;
  }
  for (const char* name : {"Box", "Lid"}) {
    EXPECT_TRUE(take.objects[*find_object(take, name)].prop) << name;
  }
  const std::size_t hand = *find_object(take, "Hand"), box = *find_object(take, "Box"),
                    lid = *find_object(take, "Lid");
  const Detection d = detect_constraints(take, DetectionSettings{});
  bool held = false, lid_still = false;
  for (const Constraint& c : d.constraints) {
    held |= c.object == hand && c.reference == box && c.kind == ConstraintKind::rigid &&
            c.start == 0 && c.end + 1 == take.frames;
    lid_still |= c.object == hand && c.reference == lid && c.kind == ConstraintKind::rigid;
  }
  EXPECT_TRUE(held) << "the hand holds the box on every frame";
  EXPECT_FALSE(lid_still) << "the lid opens in the hand";
}

// A ball written as a child joint of the hand, with channels of its own: held still in the
// hand for the first second, then thrown (its offset from the hand grows). It is a prop
// (mark_detached_props), so the hand is examined against it by default.
TEST(Props, ABallInsideTheSkeletonsHierarchyIsAProp) {
  std::string t =
      "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n"
      " CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
      " JOINT Arm\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation Yrotation Xrotation\n"
      "  JOINT Hand\n  {\n   OFFSET 0 30 0\n   CHANNELS 3 Zrotation Yrotation Xrotation\n"
      "   JOINT Ball\n   {\n    OFFSET 0 8 0\n"
      "    CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
      "    End Site\n    {\n     OFFSET 0 5 0\n    }\n   }\n  }\n }\n}\n"
      "MOTION\nFrames: 240\nFrame Time: 0.0083333\n";
  for (int f = 0; f < 240; ++f) {
    const double a = 60.0 * f / 120.0;                    // degrees: the arm swings
    const double rise = f < 120 ? 0.0 : 3.0 * (f - 120);  // cm: thrown up after 1 s
    char line[256];
    std::snprintf(line, sizeof line, "0 0 0 0 0 0 %.6f 0 0 0 0 0 0 %.6f 0 0 0 0\n", a, 8.0 + rise);
    t += line;
  }
  const test::TempFile file(t, "arm_ball.bvh");
  const Take take = load_take({file.path()}, {Unit::cm});
  const std::size_t hand = *find_object(take, "Hand"), ball = *find_object(take, "Ball");
  EXPECT_TRUE(take.objects[ball].prop);
  EXPECT_FALSE(take.objects[hand].prop);
  const Detection d = detect_constraints(take, DetectionSettings{});
  bool held = false;
  for (const Constraint& c : d.constraints) {
    held |= c.object == hand && c.reference == ball && c.kind == ConstraintKind::rigid &&
            c.start == 0 && c.end + 1 >= 120 && c.end < 125;
  }
  EXPECT_TRUE(held) << "the hand holds the ball for its first second";
}

// A C3D file of a hand segment (Plug-in Gait's origin and axis points), three skin markers
// of the person, and a ball of one marker ("Ball:Ball"), held 5 cm from the hand's origin
// in its frame for frames 0-59 while the hand moves and turns, then thrown. The one-marker
// subject is a prop (c3d_objects.hpp), and the hand holds it: a point constraint, the ball's
// centre still in the hand's frame, over the frames it is held.
TEST(Props, AOneMarkerBallIsHeldInAHandSegment) {
  test::C3dSpec spec;
  spec.labels = {"P:HEAD", "P:SHO", "P:HIP", "RHNO", "RHNA", "RHNL", "RHNP", "Ball:Ball"};
  const std::size_t frames = 100, release = 60;
  Eigen::Vector3d ball, velocity;
  for (std::size_t i = 0; i < frames; ++i) {
    const double t = static_cast<double>(i);
    const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.03 * t, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(0.02 * t, Eigen::Vector3d::UnitX()))
                                  .matrix();
    const Eigen::Vector3d o(1000.0 + 10.0 * t, 500.0, 1000.0 + 2.0 * t);
    if (i < release) {
      const Eigen::Vector3d held = o + r * Eigen::Vector3d(50, 20, 0);
      velocity = (held - ball) * 100.0;  // mm/s, at 100 Hz
      ball = held;
    } else {
      velocity += Eigen::Vector3d(0, 0, -9810.0) / 100.0;
      ball += velocity / 100.0;
    }
    const std::vector<Eigen::Vector3d> points{{20.0 * std::sin(0.1 * t), 0, 1700},
                                              {200, 10.0 * t, 1400},
                                              {0, -5.0 * t, 1000},
                                              o,
                                              o + r * Eigen::Vector3d(100, 0, 0),
                                              o + r * Eigen::Vector3d(0, 100, 0),
                                              o + r * Eigen::Vector3d(0, 0, 100),
                                              ball};
    std::vector<double> row;
    for (const Eigen::Vector3d& x : points) {
      row.insert(row.end(), {x.x(), x.y(), x.z()});
    }
    spec.frames.push_back(row);
  }
  const test::TempFile file(test::c3d_file(spec), "ball.c3d");
  const Take take = load_take({file.path()});
  const std::size_t b = *find_object(take, "Ball:Ball");
  const std::size_t hand = *find_object(take, "RHN");
  EXPECT_TRUE(take.objects[b].prop);
  const Detection d = detect_constraints(take, DetectionSettings{});
  std::size_t held = 0;
  std::vector<bool> covered(frames, false);
  for (const Constraint& c : d.constraints) {
    const bool pair =
        (c.object == hand && c.reference == b) || (c.object == b && c.reference == hand);
    for (std::size_t f = c.start; pair && f <= c.end; ++f) {
      covered[f] = true;
    }
  }
  for (std::size_t f = 0; f < frames; ++f) {
    held += covered[f] && f < release;
    EXPECT_FALSE(covered[f] && f > release + 1) << f;  // not in flight
  }
  EXPECT_GE(held, release - 2);
}

TEST(Props, ManipNetMugIsHeldWheneverItMoves) {
  STILLPOINT_SHARED_MOCAP_DIR_OR_SKIP(dir);
  const Take take = load_take(test::manipnet_mug_files(dir));
  EXPECT_GE(hand_coverage(take, "mug1"), 0.5);
}

TEST(Props, HumotoTableFromGlbIsHeldWheneverItMoves) {
  STILLPOINT_SHARED_MOCAP_DIR_OR_SKIP(dir);
  const Take take =
      load_take({dir + "/humoto_carry_side_table_with_both_hands_walk_around-536.glb"});
  EXPECT_EQ(take.frames, 251u);
  EXPECT_EQ(take.fps, 24.0);
  EXPECT_EQ(take.unit, Unit::m);
  ASSERT_TRUE(find_object(take, "side_table"));
  EXPECT_TRUE(take.objects[*find_object(take, "side_table")].prop);
  ASSERT_TRUE(find_object(take, "mixamorig:LeftFoot"));
  // Bones are scaled by 0.01 under the Armature: positions come out in metres.
  const auto& hips = take.objects[*find_object(take, "mixamorig:Hips")].world[0].translation;
  EXPECT_GT(hips.norm(), 0.5);
  EXPECT_LT(hips.norm(), 3.0);
  EXPECT_GE(hand_coverage(take, "side_table"), 0.5);
}

TEST(Props, ViconBoxFromC3dMarkersIsHeldWheneverItMoves) {
  STILLPOINT_SHARED_MOCAP_DIR_OR_SKIP(dir);
  // The box's eight markers ("boite:*") are one rigid prop; the subject's are markers.
  const Take take = load_take({dir + "/ezc3d_vicon_box_and_right_arm.c3d"});
  EXPECT_EQ(take.frames, 580u);
  EXPECT_EQ(take.fps, 100.0);
  EXPECT_EQ(take.unit, Unit::mm);
  EXPECT_EQ(take.up, Eigen::Vector3d::UnitZ());  // POINT:Y_SCREEN
  ASSERT_TRUE(find_object(take, "boite"));
  EXPECT_TRUE(take.objects[*find_object(take, "boite")].prop);
  ASSERT_TRUE(find_object(take, "Daphnee:WRIST"));
  EXPECT_FALSE(take.objects[*find_object(take, "Daphnee:WRIST")].prop);
  const double coverage = hand_coverage(take, "boite");
  std::printf("Vicon box: %.2f of its moving frames held\n", coverage);
  EXPECT_GE(coverage, 0.5);

  // Some of the subject's markers were not seen on some frames: split there, no constraint
  // holds on a filled frame, and the box is still held.
  const auto interpolated = [&](const Detection& d) {
    std::size_t n = 0;
    for (const Constraint& c : d.constraints) {
      n += interpolated_frames(take, c) > 0;
    }
    return n;
  };
  EXPECT_GT(interpolated(detect_constraints(take, DetectionSettings{})), 0u);
  DetectionSettings split;
  split.split_at_gaps = true;
  EXPECT_EQ(interpolated(detect_constraints(take, split)), 0u);
  const double split_coverage = hand_coverage(take, "boite", split);
  std::printf("Vicon box, split at gaps: %.2f of its moving frames held\n", split_coverage);
  EXPECT_GE(split_coverage, 0.5);
}

}  // namespace
}  // namespace stillpoint
