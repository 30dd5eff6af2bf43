#pragma once
// The keys that both JSON reports give a take (detect's "take" object, info's whole report),
// written once so that the two stay the same.

#include <nlohmann/json.hpp>

#include "kernel/take.hpp"

namespace stillpoint {

// Into `j`, in this order: files, skeleton_files (AMC takes only), frames, file_frames (when
// files were cut), file_first_frame, fps, frame_time, file_frame_time (when the rate was given).
void put_take_frames(nlohmann::ordered_json& j, const Take& take);

// Into `j`, in this order: unit, metres_per_unit, unit_guessed, unit_reason.
void put_take_unit(nlohmann::ordered_json& j, const Take& take);

}  // namespace stillpoint
