#include "cli/detection_options.hpp"

#include <algorithm>
#include <charconv>
#include <optional>
#include <stdexcept>
#include <system_error>

#include "io/report_summary.hpp"

namespace stillpoint {
namespace {

std::vector<std::string> split_list(const std::vector<std::string>& items) {
  std::vector<std::string> out;
  for (const std::string& item : items) {
    std::size_t start = 0;
    while (start <= item.size()) {
      const std::size_t comma = std::min(item.find(',', start), item.size());
      if (comma > start) {
        out.push_back(item.substr(start, comma - start));
      }
      start = comma + 1;
    }
  }
  return out;
}

// A list option: one value each time it is given (comma-separated, or the option repeated),
// so that `--objects Hips a.bvh b.bvh` leaves both files to the take.
void add_list_option(CLI::App& cmd, const std::string& name, std::vector<std::string>& values,
                     const std::string& help) {
  cmd.add_option(name, values, help)
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

}  // namespace

void add_detection_options(CLI::App& cmd, DetectionOptions& o) {
  add_list_option(cmd, "--references", o.references,
                  "comma-separated: world, object names, or all (default: world and every prop)");
  add_list_option(cmd, "--objects", o.objects,
                  "comma-separated object names, or feet: the take's foot segments and markers, "
                  "in any rig (default: all)");
  cmd.add_option("--speed-tolerance", o.settings.speed_tolerance,
                 "per-step tolerance, m/s (default 0.25)");
  cmd.add_flag("--no-noise-adaptation", o.fixed_step,
               "keep the per-step tolerance fixed even when a pair's jitter exceeds it");
  cmd.add_option("--drift-tolerance", o.settings.drift_tolerance,
                 "largest drift of a constraint's geometry over its life, m (default 0.015)");
  cmd.add_option("--creep-speed", o.settings.creep_speed,
                 "largest steady sliding speed of a constraint's geometry, m/s (default 0.1)");
  cmd.add_option("--min-duration", o.settings.min_duration,
                 "shortest constraint reported, s (default 0.15; half at the take's ends)");
  cmd.add_option("--zone-radius", o.settings.zone_radius,
                 "inflation of a segment's zone of interest, m (default 0.1)");
  cmd.add_option("--prop-radius", o.settings.prop_radius,
                 "radius of a prop's zone of interest, m (default 0.1)");
  add_list_option(cmd, "--zone", o.zones,
                  "NAME=RADIUS: the zone radius of one object, m (repeatable)");
  cmd.add_flag("--keep-implied", o.settings.keep_implied,
               "also list the constraints between objects that follow from others (through "
               "the world, or along a skeleton), which are otherwise left out and counted");
  cmd.add_flag("--both-directions", o.settings.both_directions,
               "sweep the frames backward too: the constraints do not depend on the direction "
               "of time (1.2 to 1.7 times the detection time)");
  cmd.add_flag("--split-at-gaps", o.settings.split_at_gaps,
               "end constraints at frames filled in for a C3D or TRC marker that was not seen: "
               "constraints on measured frames only (half the minimum duration beside a gap)");
}

bool finish_detection_options(DetectionOptions& o, std::ostream& err) {
  o.settings.adapt_to_noise = !o.fixed_step;
  o.settings.references = split_list(o.references);
  o.settings.objects = split_list(o.objects);
  o.settings.zone_radii.clear();
  for (const std::string& z : o.zones) {
    const std::size_t eq = z.rfind('=');
    // The whole radius as a decimal number, in any locale (std::stod took "0.1x" as 0.1 and
    // "0x10" as 16).
    double r = 0.0;
    if (eq != std::string::npos) {
      const char* first = z.data() + eq + 1;
      const char* last = z.data() + z.size();
      const auto [end, ec] = std::from_chars(first, last, r);
      if (ec != std::errc() || end != last) {
        r = 0.0;
      }
    }
    if (eq == std::string::npos || eq == 0 || !(r > 0.0)) {
      err << "stillpoint: error: --zone " << z << ": expected NAME=RADIUS in metres\n";
      return false;
    }
    o.settings.zone_radii.emplace_back(z.substr(0, eq), r);
  }
  try {
    o.settings.validate();
  } catch (const std::invalid_argument& e) {
    err << "stillpoint: error: " << e.what() << '\n';
    return false;
  }
  return true;
}

DetectionSettings settings_for_take(const DetectionSettings& settings, const Take& take) {
  if (std::find(settings.objects.begin(), settings.objects.end(), kFeetKeyword) ==
      settings.objects.end()) {
    return settings;
  }
  std::vector<char> foot(take.objects.size(), 0);
  for (const FootSummary& f : feet_of(take)) {
    for (const std::size_t i : f.parts) {
      foot[i] = 1;
    }
  }
  if (std::find(foot.begin(), foot.end(), 1) == foot.end()) {
    throw std::invalid_argument(
        "--objects feet: the take has no foot (no segment named with foot or ankle, no heel "
        "or toe markers such as LHEE and LTOE)");
  }
  DetectionSettings out = settings;
  out.objects.clear();
  for (const std::string& name : settings.objects) {
    if (name != kFeetKeyword) {
      const std::optional<std::size_t> i = find_object(take, name);
      if (!i) {
        out.objects.push_back(name);  // select_pairs names it as unknown
        continue;
      }
      foot[*i] = 1;
    }
  }
  for (std::size_t i = 0; i < take.objects.size(); ++i) {
    if (foot[i]) {
      out.objects.push_back(take.objects[i].name);
    }
  }
  return out;
}

}  // namespace stillpoint
