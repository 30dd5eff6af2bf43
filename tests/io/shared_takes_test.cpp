// Every BVH take in ../shared/data/mocap read correctly: frame counts, rates, joint counts and
// units as MANIFEST.md gives them, and forward kinematics against the independent reader.
// Skipped when ../shared is absent.

#include <algorithm>
#include <cctype>

#include <gtest/gtest.h>

#include "io/reference_fk.hpp"
#include "io/take_loader.hpp"
#include "test_support.hpp"

namespace stillpoint {
namespace {

struct SharedTake {
  const char* file;
  std::size_t frames;
  double fps;
  std::size_t joints;
  Unit unit;  // per MANIFEST.md; the guess must find it
};

class SharedTakes : public ::testing::TestWithParam<SharedTake> {};

TEST_P(SharedTakes, ReadCorrectly) {
  STILLPOINT_SHARED_MOCAP_DIR_OR_SKIP(dir);
  const SharedTake& s = GetParam();
  const std::string path = dir + "/" + s.file;
  const Take take = load_take({path});
  EXPECT_EQ(take.frames, s.frames);
  EXPECT_EQ(take.fps, s.fps);
  EXPECT_EQ(take.objects.size(), s.joints);
  EXPECT_EQ(take.unit, s.unit) << take.unit_reason;

  const test::RefBvh ref = test::read_reference_bvh(path);
  ASSERT_EQ(ref.joints.size(), take.objects.size());
  for (std::size_t f = 0; f < take.frames; f += std::max<std::size_t>(1, take.frames / 7)) {
    const auto pos = ref.positions(f);
    for (std::size_t j = 0; j < take.objects.size(); ++j) {
      ASSERT_LT((take.objects[j].world[f].translation - pos[j]).norm(), 1e-9 * (1 + pos[j].norm()))
          << take.objects[j].name << " frame " << f;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Mocap, SharedTakes,
    ::testing::Values(SharedTake{"bandai1_walk_normal_001.bvh", 195, 30, 22, Unit::cm},
                      SharedTake{"bandai2_walk-turn-left_normal_001.bvh", 102, 30, 22, Unit::cm},
                      SharedTake{"bandai2_run_normal_001.bvh", 68, 30, 22, Unit::cm},
                      SharedTake{"bandai1_kick_normal_001.bvh", 358, 30, 22, Unit::cm},
                      SharedTake{"cmu3dsmax_131_01_start_walk_stop.bvh", 994, 120, 31, Unit::cmu},
                      SharedTake{"cmuiclone_002_03_run_jog.bvh", 86, 60, 101, Unit::cm},
                      SharedTake{"cmuiclone_005_02_dance_pirouette.bvh", 562, 60, 100, Unit::cm},
                      SharedTake{"cmuiclone_006_10_basketball_dribble_left_turns.bvh", 557, 60, 100,
                                 Unit::cm},
                      SharedTake{"games105_walk_and_turn_left.bvh", 420, 100, 20, Unit::m},
                      SharedTake{"games105_idle.bvh", 200, 60, 20, Unit::m},
                      SharedTake{"manipnet_mug1_leftHand.bvh", 4000, 120, 17, Unit::dm},
                      SharedTake{"manipnet_mug1_rightHand.bvh", 4000, 120, 17, Unit::dm}),
    [](const auto& info) {
      std::string n = info.param.file;
      n = n.substr(0, n.find('.'));
      for (char& c : n) {
        if (!std::isalnum(static_cast<unsigned char>(c))) {
          c = '_';
        }
      }
      return n;
    });

TEST(SharedTakes, ManipNetObjectAndHandsFormOneTake) {
  STILLPOINT_SHARED_MOCAP_DIR_OR_SKIP(dir);
  const Take take = load_take(test::manipnet_mug_files(dir));
  EXPECT_EQ(take.frames, 4000u);
  ASSERT_EQ(take.objects.size(), 35u);
  EXPECT_EQ(take.objects[0].name, "mug1");
  EXPECT_TRUE(take.objects[0].prop);
  EXPECT_EQ(take.objects[1].name, "manipnet_mug1_leftHand:WRIST");
  EXPECT_EQ(take.objects[18].name, "manipnet_mug1_rightHand:WRIST");
  EXPECT_EQ(take.unit, Unit::dm) << take.unit_reason;
}

}  // namespace
}  // namespace stillpoint
