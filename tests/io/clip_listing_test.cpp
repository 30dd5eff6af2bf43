// The reports' listing of a take's clips: per file with several, numbered as --clip takes them.

#include "io/clip_listing.hpp"

#include <gtest/gtest.h>

namespace stillpoint {
namespace {

TEST(ClipListing, ListsFilesOfSeveralClipsNumberedFromOne) {
  Take take;
  take.files = {"clips.fbx"};
  take.clips = {{0, "idle", false}, {0, "walk", true}, {0, "run\nfast", false}};
  EXPECT_EQ(clip_lines(take), std::vector<std::string>{"1 'idle', 2 'walk' (read), 3 'run?fast'"});
  const nlohmann::ordered_json j = clips_json(take);
  ASSERT_EQ(j.size(), 3u);
  EXPECT_EQ(j[2]["number"], 3);
  EXPECT_EQ(j[2]["name"], "run\nfast");  // JSON keeps the name as the file has it
  EXPECT_EQ(j[1]["read"], true);
  EXPECT_EQ(j[0]["file"], "clips.fbx");
}

TEST(ClipListing, NamesTheFileWhenTheTakeHasSeveral) {
  Take take;
  take.files = {"body.bvh", "prop.glb", "clips.fbx"};
  take.clips = {{1, "Scene", true}, {2, "a", true}, {2, "b", false}};
  // A file with one clip has nothing to choose from: no line.
  EXPECT_EQ(clip_lines(take), std::vector<std::string>{"clips.fbx: 1 'a' (read), 2 'b'"});
  const nlohmann::ordered_json j = clips_json(take);
  EXPECT_EQ(j[0]["number"], 1);
  EXPECT_EQ(j[1]["number"], 1);
  EXPECT_EQ(j[2]["number"], 2);
  EXPECT_EQ(j[2]["file"], "clips.fbx");
}

TEST(ClipListing, NothingForTakesWithoutClips) {
  Take take;
  take.files = {"walk.bvh"};
  EXPECT_TRUE(clip_lines(take).empty());
  EXPECT_TRUE(clips_json(take).empty());
}

}  // namespace
}  // namespace stillpoint
