// Takes as Blender writes them (tests/data/blender/make_blender_exports.py): the bundled CMU
// take's frames 0-239, imported into Blender in metres, with a ball that rests until frame 80,
// is carried in the right hand ("rhand") to frame 180, and rests again; exported as binary FBX
// (centimetres, Y up, every frame baked; also with Blender's default of a stack per action,
// one of them the ball's action applied to the armature object) and as GLB (metres, every
// frame sampled). The skeleton must read back as the BVH does, and the ball's constraints must
// be found where they were made.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "io/take_loader.hpp"
#include "merge/detect_constraints.hpp"
#include "test_support.hpp"

namespace stillpoint {
namespace {

constexpr std::size_t kFrames = 240;
constexpr std::size_t kGrab = 80;
constexpr std::size_t kRelease = 180;

class BlenderExport : public ::testing::TestWithParam<const char*> {
 protected:
  // The take of the file with extension GetParam(), read once per file.
  const Take& take() const {
    static std::map<std::string, Take> takes;
    const std::string path = std::string(STILLPOINT_TEST_DATA) + "/blender/" + GetParam();
    auto it = takes.find(path);
    if (it == takes.end()) {
      it = takes.emplace(path, load_take({path})).first;
    }
    return it->second;
  }
};

bool is_fbx(const std::string& file) {
  return file.substr(file.size() - 4) == ".fbx";
}

INSTANTIATE_TEST_SUITE_P(FbxAndGlb, BlenderExport,
                         ::testing::Values("cmu_131_01_ball_blender.fbx",
                                           "cmu_131_01_ball_all_actions_blender.fbx",
                                           "cmu_131_01_ball_blender.glb",
                                           "cmu_131_01_ball_in_hand_blender.glb"));

TEST_P(BlenderExport, ReadsFramesUnitAndTheBallAsTheOnlyProp) {
  // Blender's FBX export keys one bone 0.0098 frame before frame 192 as well: one grid still.
  const Take& take = this->take();
  EXPECT_EQ(take.frames, kFrames);
  EXPECT_DOUBLE_EQ(take.fps, 120.0);
  EXPECT_EQ(take.unit, is_fbx(GetParam()) ? Unit::cm : Unit::m);
  EXPECT_FALSE(take.unit_guessed);
  // The CMU skeleton's zero-length bones (lhand on LeftWrist, LThumb...), keyed by Blender
  // with float rounding, are bones, not props detached from their parents.
  for (const Object& o : take.objects) {
    EXPECT_EQ(o.prop, o.name == "Ball") << o.name;
  }
  // The 31 joints and the ball; not the armature object, which the FBX keys without moving
  // (a container of objects, no object itself).
  EXPECT_EQ(take.objects.size(), 32u);
  EXPECT_FALSE(find_object(take, "cmu_131_01_start_walk_stop"));
}

TEST_P(BlenderExport, JointsAreWhereTheBvhPutsThem) {
  const Take& fbx = take();
  const Take bvh = load_take({test::bundled_take()});
  std::size_t joints = 0;
  for (const Object& b : bvh.objects) {
    const std::optional<std::size_t> k = find_object(fbx, b.name);
    ASSERT_TRUE(k) << b.name;
    const Object& f = fbx.objects[*k];
    double worst = 0.0;  // metres
    for (std::size_t j = 0; j < kFrames; ++j) {
      worst = std::max(worst, (b.world[j].translation * bvh.metres_per_unit -
                               f.world[j].translation * fbx.metres_per_unit)
                                  .norm());
    }
    // FBX and glTF keep keys in float32: about 1e-7 of 2 m.
    EXPECT_LE(worst, 1e-5) << b.name;
    ++joints;
  }
  EXPECT_EQ(joints, 31u);
}

TEST_P(BlenderExport, TheBallRestsThenRidesInTheHandThenRests) {
  const Take& take = this->take();
  const std::optional<std::size_t> ball = find_object(take, "Ball");
  const std::optional<std::size_t> hand = find_object(take, "rhand");
  ASSERT_TRUE(ball && hand);
  const Detection d = detect_constraints(take, DetectionSettings{});
  // Each interval, when some rigid constraint of the pair covers it to within two frames.
  const auto covered = [&](std::optional<std::size_t> a, std::optional<std::size_t> b,
                           std::size_t start, std::size_t end) {
    return std::any_of(d.constraints.begin(), d.constraints.end(), [&](const Constraint& c) {
      const bool pair =
          (c.object == *a && c.reference == b) || (b && c.object == *b && c.reference == a);
      return pair && c.kind == ConstraintKind::rigid && c.start <= start + 2 && c.end + 2 >= end;
    });
  };
  EXPECT_TRUE(covered(ball, std::nullopt, 0, kGrab));
  EXPECT_TRUE(covered(ball, hand, kGrab, kRelease));
  EXPECT_TRUE(covered(ball, std::nullopt, kRelease, kFrames - 1));
  // And not beyond: the ball is not still in the world while carried.
  for (const Constraint& c : d.constraints) {
    if (c.object == *ball && !c.reference) {
      EXPECT_TRUE(c.end <= kGrab + 2 || c.start + 2 >= kRelease) << c.start << "-" << c.end;
    }
  }
}

// The ball parented to the hand bone (a child of rhand's node in the glTF) moves as the ball
// beside the skeleton does; it is no part of rhand's zone, so the constraints are the same in
// both files.
TEST(BlenderExportInHand, APropInTheHierarchyChangesNoConstraint) {
  const std::string dir = std::string(STILLPOINT_TEST_DATA) + "/blender/";
  const Take beside = load_take({dir + "cmu_131_01_ball_blender.glb"});
  const Take held = load_take({dir + "cmu_131_01_ball_in_hand_blender.glb"});
  const std::optional<std::size_t> ball = find_object(held, "Ball");
  const std::optional<std::size_t> hand = find_object(held, "rhand");
  ASSERT_TRUE(ball && hand);
  EXPECT_EQ(held.objects[*ball].parent, hand);
  const std::optional<std::size_t> hand_beside = find_object(beside, "rhand");
  ASSERT_TRUE(hand_beside);
  EXPECT_EQ(held.objects[*hand].zone, beside.objects[*hand_beside].zone);
  const Detection a = detect_constraints(beside, DetectionSettings{});
  const Detection b = detect_constraints(held, DetectionSettings{});
  // Every pair's, the ball's too (its own noise, 1e-6 m from its keys in the bone's frame,
  // changes none).
  const auto listed = [](const Take& take, const Detection& d) {
    std::vector<std::tuple<std::string, std::string, ConstraintKind, std::size_t, std::size_t>> out;
    for (const Constraint& c : d.constraints) {
      out.emplace_back(take.objects[c.object].name,
                       c.reference ? take.objects[*c.reference].name : "world", c.kind, c.start,
                       c.end);
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  EXPECT_EQ(listed(beside, a), listed(held, b));
  EXPECT_GT(listed(held, b).size(), 100u);
}

}  // namespace
}  // namespace stillpoint
