#pragma once
// Command-line options shared by `detect` and `batch`.

#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "kernel/detection_settings.hpp"
#include "kernel/take.hpp"

namespace stillpoint {

struct DetectionOptions {
  DetectionSettings settings;
  std::vector<std::string> references;
  std::vector<std::string> objects;
  std::vector<std::string> zones;
  bool fixed_step = false;
};

// Registers --references, --objects, the tolerances, the zone radii and
// --no-noise-adaptation on `cmd`.
void add_detection_options(CLI::App& cmd, DetectionOptions& o);

// Completes o.settings from the parsed lists and validates it. On a bad value writes a
// one-line error to `err` and returns false.
bool finish_detection_options(DetectionOptions& o, std::ostream& err);

// The keyword of --objects that stands for a take's feet.
inline constexpr const char* kFeetKeyword = "feet";

// `settings` for `take`: the keyword `feet` among its objects replaced by the take's foot
// segments and markers, the parts of every foot the reports find (feet_of, foot_parts: a
// BVH foot or ankle and the toes under it, a C3D file's heel, toe and ankle markers), in take
// order and once each; so that `--objects feet` selects the feet of any rig, and of every
// take of a batch. As with `--references all`, the keyword is no object's name. Throws
// std::invalid_argument when the take has no foot.
DetectionSettings settings_for_take(const DetectionSettings& settings, const Take& take);

}  // namespace stillpoint
