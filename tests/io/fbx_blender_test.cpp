// A binary FBX as Blender writes it (tests/data/blender/make_blender_fbx.py): the bundled CMU
// take's frames 0-239, imported into Blender in metres and exported in centimetres with Y up, with
// a ball that rests until frame 80, is carried in the right hand ("rhand") to frame 180, and rests
// again. The skeleton must read back as the BVH does, and the ball's constraints must be found
// where they were made.

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <string>

#include "io/take_loader.hpp"
#include "merge/detect_constraints.hpp"
#include "test_support.hpp"

namespace stillpoint {
namespace {

constexpr std::size_t kFrames = 240;
constexpr std::size_t kGrab = 80;
constexpr std::size_t kRelease = 180;

std::string blender_fbx() {
  return std::string(STILLPOINT_TEST_DATA) + "/blender/cmu_131_01_ball_blender.fbx";
}

const Take& fbx_take() {
  static const Take take = load_take({blender_fbx()});
  return take;
}

TEST(FbxBlender, ReadsFramesUnitAndTheBallAsTheOnlyProp) {
  // Blender writes some keys of a bone 0.01 frame before their frame: one grid still.
  const Take& take = fbx_take();
  EXPECT_EQ(take.frames, kFrames);
  EXPECT_DOUBLE_EQ(take.fps, 120.0);
  EXPECT_EQ(take.unit, Unit::cm);
  EXPECT_FALSE(take.unit_guessed);
  // The CMU skeleton's zero-length bones (lhand on LeftWrist, LThumb...), keyed by Blender
  // with float rounding, are bones, not props detached from their parents.
  for (const Object& o : take.objects) {
    EXPECT_EQ(o.prop, o.name == "Ball") << o.name;
  }
}

TEST(FbxBlender, JointsAreWhereTheBvhPutsThem) {
  const Take& fbx = fbx_take();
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
    // Blender keeps its curves in float32: about 1e-7 of 2 m.
    EXPECT_LE(worst, 1e-5) << b.name;
    ++joints;
  }
  EXPECT_EQ(joints, 31u);
}

TEST(FbxBlender, TheBallRestsThenRidesInTheHandThenRests) {
  const Take& take = fbx_take();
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

}  // namespace
}  // namespace stillpoint
