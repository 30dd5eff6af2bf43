#include "io/take_json.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace stillpoint {
namespace {

std::vector<std::string> keys(const nlohmann::ordered_json& j) {
  std::vector<std::string> out;
  for (auto it = j.begin(); it != j.end(); ++it) {
    out.push_back(it.key());
  }
  return out;
}

TEST(TakeJson, KeysInTheReportsOrderAndTheOptionalOnesOnlyWhenThere) {
  Take take;
  take.files = {"walk.bvh"};
  take.frames = 3;
  take.file_frames = {3};
  take.fps = 30.0;
  take.frame_time = 1.0 / 30.0;
  nlohmann::ordered_json plain;
  put_take_frames(plain, take);
  put_take_unit(plain, take);
  EXPECT_EQ(keys(plain),
            (std::vector<std::string>{"files", "frames", "file_first_frame", "fps", "frame_time",
                                      "unit", "metres_per_unit", "unit_guessed", "unit_reason"}));

  take.files = {"131_01.amc"};
  take.skeleton_files = {"131.asf"};
  take.file_frames = {4};  // cut to the take's 3 frames
  take.file_frame_time = 0.0;
  nlohmann::ordered_json full;
  put_take_frames(full, take);
  EXPECT_EQ(keys(full),
            (std::vector<std::string>{"files", "skeleton_files", "frames", "file_frames",
                                      "file_first_frame", "fps", "frame_time", "file_frame_time"}));
  EXPECT_EQ(full["skeleton_files"][0], "131.asf");
  EXPECT_EQ(full["file_frame_time"], 0.0);
}

}  // namespace
}  // namespace stillpoint
