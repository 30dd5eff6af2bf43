#include "io/take_json.hpp"

#include <string>

#include "kernel/unit.hpp"

namespace stillpoint {

void put_take_frames(nlohmann::ordered_json& j, const Take& take) {
  j["files"] = take.files;
  if (!take.skeleton_files.empty()) {
    j["skeleton_files"] = take.skeleton_files;  // ASF files of AMC takes
  }
  j["frames"] = take.frames;
  if (take.files_cut()) {
    j["file_frames"] = take.file_frames;  // files cut to the take's common first frames
  }
  j["file_first_frame"] = take.file_first_frame;
  j["fps"] = take.fps;
  j["frame_time"] = take.frame_time;
  if (take.file_frame_time) {
    j["file_frame_time"] = *take.file_frame_time;  // the rate was given
  }
}

void put_take_unit(nlohmann::ordered_json& j, const Take& take) {
  j["unit"] = std::string(unit_name(take.unit));
  j["metres_per_unit"] = take.metres_per_unit;
  j["unit_guessed"] = take.unit_guessed;
  j["unit_reason"] = take.unit_reason;
}

}  // namespace stillpoint
