// Scene objects (props) in the real takes of ../shared/data/mocap (skipped when absent): the
// frames in which the object moves (no constraint of it against the world) are covered by
// constraints between a hand and the object.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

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
double hand_coverage(const Take& take, const std::string& prop) {
  const std::size_t p = *find_object(take, prop);
  const Detection d = detect_constraints(take, DetectionSettings{});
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
}

}  // namespace
}  // namespace stillpoint
