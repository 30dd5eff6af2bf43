#pragma once
// The gait events found (gait_events) beside those a file labels (Take::labelled_events):
// a gait lab's foot strikes and foot offs against stillpoint's.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "io/gait_events_writer.hpp"
#include "kernel/take.hpp"

namespace stillpoint {

struct LabelledEventMatch {
  std::size_t labelled = 0;  // its index in Take::labelled_events
  // The frame of the found event of the same kind, on a foot of the same side, nearest to
  // the labelled one (on a tie, the earlier); none when there is no such event.
  std::optional<std::size_t> found;
};

// Every labelled event that names a side (context "Left" or "Right", any case), a foot strike
// or a foot off (a label with "strike" or "off", any case) and lies on a frame of the take,
// in file order. A found event's side is its foot's (name_side).
std::vector<LabelledEventMatch> match_labelled_events(const Take& take,
                                                      const std::vector<GaitEvent>& found);

// "17 foot strikes and offs in the file: each found within 70 ms (mean 22 ms)", or "...: 15
// found within ..., 2 not found", or "...: none found" (of the same side and kind): what the
// reports say of `matches` (not empty).
std::string describe_matches(const Take& take, const std::vector<LabelledEventMatch>& matches);

// Whether a label names a foot strike (true) or a foot off (false); none for another event.
std::optional<bool> labelled_strike(const LabelledEvent& e);

// The side an event's context names: 'L' for "Left", 'R' for "Right" (any case), else 0.
char labelled_side(const LabelledEvent& e);

}  // namespace stillpoint
