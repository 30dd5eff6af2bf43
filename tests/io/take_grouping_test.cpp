// group_take_files: the files of one take found in a folder.

#include "io/take_grouping.hpp"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/bvh_test_text.hpp"
#include "test_support.hpp"

namespace stillpoint {
namespace {

using test::chain_bvh;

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

TEST_F(TakeGrouping, FilesAFrameApartAreOneTake) {
  // An object exported a frame short of the hands, as exporters do: still one take (the
  // loader cuts it to the common frames); 2 % apart is another take.
  const std::string left = add("bottle/leftHand.bvh", chain_bvh("WRIST", 6, 400));
  const std::string bottle = add("bottle/bottle.bvh", chain_bvh("bottle", 1, 399));
  const std::string right = add("bottle/rightHand.bvh", chain_bvh("WRIST", 6, 401));
  const std::string walk = add("bottle/walk.bvh", chain_bvh("Hips", 6, 391));
  const auto groups = group_take_files({left, bottle, right, walk});
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0], (std::vector<std::string>{left, bottle, right}));
  EXPECT_EQ(groups[1], std::vector<std::string>{walk});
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

TEST_F(TakeGrouping, AGivenRateGroupsFilesWhateverTheirOwnRates) {
  // A converter that wrote another frame time for the prop than for the hands (or none, 0):
  // with --fps timing every file, they are one take all the same.
  const std::string left = add("cup/leftHand.bvh", chain_bvh("WRIST", 6, 40, 1.0 / 120.0));
  const std::string cup = add("cup/cup.bvh", chain_bvh("cup", 1, 40, 1.0 / 60.0));
  const std::string right = add("cup/rightHand.bvh", chain_bvh("WRIST", 6, 40, 0.0));
  EXPECT_EQ(group_take_files({left, cup, right}).size(), 3u);
  const auto groups = group_take_files({left, cup, right}, true);
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0], (std::vector<std::string>{left, cup, right}));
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
