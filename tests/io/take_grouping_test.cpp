// group_take_files: the files of one take found in a folder.

#include "io/take_grouping.hpp"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace stillpoint {
namespace {

// A chain of `joints` joints (a ROOT with 6 channels, the others with 3), `frames` frames.
std::string chain_bvh(const std::string& root, int joints, int frames,
                      double frame_time = 1.0 / 120) {
  std::string s = "HIERARCHY\nROOT " + root +
                  "\n{\n  OFFSET 0 0 0\n"
                  "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  for (int j = 1; j < joints; ++j) {
    s += "JOINT J" + std::to_string(j) +
         "\n{\n  OFFSET 0 5 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n";
  }
  s += "End Site\n{\n  OFFSET 0 5 0\n}\n";
  for (int j = 0; j < joints; ++j) {
    s += "}\n";
  }
  s += "MOTION\nFrames: " + std::to_string(frames) + "\nFrame Time: " + std::to_string(frame_time) +
       "\n";
  for (int f = 0; f < frames; ++f) {
    s += std::to_string(f);
    for (int k = 1; k < 6 + 3 * (joints - 1); ++k) {
      s += " 0";
    }
    s += "\n";
  }
  return s;
}

class TakeGrouping : public ::testing::Test {
 protected:
  std::string add(const std::string& name, const std::string& text) {
    const std::filesystem::path p = std::filesystem::path(dir_) / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  test::TempFile anchor_{"", "unused"};
  std::string dir_ = std::filesystem::path(anchor_.path()).parent_path().string();
};

TEST_F(TakeGrouping, APropFolderIsOneTakeWithTheHandsOfItsLength) {
  const std::string left = add("mug1/leftHand.bvh", chain_bvh("WRIST", 6, 40));
  const std::string mug = add("mug1/mug1.bvh", chain_bvh("mug1", 1, 40));
  const std::string right = add("mug1/rightHand.bvh", chain_bvh("WRIST", 6, 40));
  const std::string walk = add("mug1/walk.bvh", chain_bvh("Hips", 6, 30));
  const std::string other = add("other/hand.bvh", chain_bvh("WRIST", 6, 40));
  const auto groups = group_take_files({left, mug, right, walk, other});
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0], (std::vector<std::string>{left, mug, right}));
  EXPECT_EQ(groups[1], std::vector<std::string>{walk});   // another length
  EXPECT_EQ(groups[2], std::vector<std::string>{other});  // another folder
}

TEST_F(TakeGrouping, NamesDecideBetweenTakesOfOneLength) {
  const std::string l1 = add("mug1_leftHand.bvh", chain_bvh("WRIST", 6, 40));
  const std::string o1 = add("mug1_object.bvh", chain_bvh("mug1", 1, 40));
  const std::string l2 = add("mug2_leftHand.bvh", chain_bvh("WRIST", 6, 40));
  const std::string o2 = add("mug2_object.bvh", chain_bvh("mug2", 1, 40));
  const std::string r2 = add("mug2_rightHand.bvh", chain_bvh("WRIST", 6, 40));
  const auto groups = group_take_files({l1, o1, l2, o2, r2});
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0], (std::vector<std::string>{l1, o1}));
  EXPECT_EQ(groups[1], (std::vector<std::string>{l2, o2, r2}));
}

TEST_F(TakeGrouping, PropsOfOneBodyAreOneTake) {
  const std::string ball = add("scene_ball.bvh", chain_bvh("ball", 1, 40));
  const std::string body = add("scene_body.bvh", chain_bvh("Hips", 8, 40));
  const std::string box = add("scene_box.bvh", chain_bvh("box", 2, 40));  // a box and its lid
  const auto groups = group_take_files({ball, body, box});
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0], (std::vector<std::string>{ball, body, box}));
}

TEST_F(TakeGrouping, OtherFilesStayAlone) {
  const std::string hand = add("a_hand.bvh", chain_bvh("WRIST", 6, 40));
  const std::string broken = add("b_broken.bvh", "HIERARCHY\nROOT A\n{\n");
  const std::string fast = add("c_prop_60fps.bvh", chain_bvh("cup", 1, 40, 1.0 / 60));
  const std::string lone = add("d_lone_prop.bvh", chain_bvh("ball", 1, 41));
  const std::string markers = add("e_markers.c3d", "not read: not a BVH file");
  const std::string two_props = add("f_props.bvh", chain_bvh("cup", 1, 25));
  const std::string two_bodies = add("f_walk.bvh", chain_bvh("Hips", 6, 25));
  const auto groups = group_take_files({hand, broken, fast, lone, markers, two_props, two_bodies});
  ASSERT_EQ(groups.size(), 6u);
  for (std::size_t k = 0; k + 1 < groups.size(); ++k) {
    EXPECT_EQ(groups[k].size(), 1u) << groups[k][0];
  }
  EXPECT_EQ(groups[5], (std::vector<std::string>{two_props, two_bodies}));
}

}  // namespace
}  // namespace stillpoint
