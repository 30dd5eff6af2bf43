#include "io/labelled_event_match.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "io/report_summary.hpp"
#include "kernel/ascii.hpp"

namespace stillpoint {

std::optional<bool> labelled_strike(const LabelledEvent& e) {
  const std::string label = ascii_lower(e.label);
  if (label.find("strike") != std::string::npos) {
    return true;
  }
  if (label.find("off") != std::string::npos) {
    return false;
  }
  return std::nullopt;
}

char labelled_side(const LabelledEvent& e) {
  const std::string context = ascii_lower(e.context);
  return context == "left" ? 'L' : context == "right" ? 'R' : 0;
}

namespace {

std::size_t frame_distance(std::size_t a, std::size_t b) {
  return a > b ? a - b : b - a;
}

}  // namespace

std::vector<LabelledEventMatch> match_labelled_events(const Take& take,
                                                      const std::vector<GaitEvent>& found) {
  std::vector<LabelledEventMatch> out;
  for (std::size_t k = 0; k < take.labelled_events.size(); ++k) {
    const LabelledEvent& e = take.labelled_events[k];
    const char side = labelled_side(e);
    const std::optional<bool> strike = labelled_strike(e);
    if (side == 0 || !strike || !e.frame) {
      continue;
    }
    LabelledEventMatch m{k, std::nullopt};
    for (const GaitEvent& g : found) {
      if (g.strike != *strike || name_side(g.foot) != side) {
        continue;
      }
      if (!m.found || frame_distance(g.frame, *e.frame) < frame_distance(*m.found, *e.frame)) {
        m.found = g.frame;
      }
    }
    out.push_back(m);
  }
  return out;
}

std::string describe_matches(const Take& take, const std::vector<LabelledEventMatch>& matches) {
  std::size_t none = 0;
  double worst = 0.0, total = 0.0;
  for (const LabelledEventMatch& m : matches) {
    if (!m.found) {
      ++none;
      continue;
    }
    const double ms =
        1000.0 *
        static_cast<double>(frame_distance(*m.found, *take.labelled_events[m.labelled].frame)) /
        take.fps;
    worst = std::max(worst, ms);
    total += ms;
  }
  const std::size_t found = matches.size() - none;
  std::string out = std::to_string(matches.size()) + " foot strikes and offs in the file: ";
  if (found == 0) {
    return out + "none found";
  }
  char line[96];
  std::snprintf(line, sizeof line, " found within %.0f ms (mean %.0f ms)", worst,
                total / static_cast<double>(found));
  out += (none > 0 ? std::to_string(found) : std::string("each")) + line;
  if (none > 0) {
    out += ", " + std::to_string(none) + " not found";
  }
  return out;
}

}  // namespace stillpoint
