#pragma once
// Gait events from the footprints: when each foot strikes the ground and leaves it, the
// events a gait lab labels (Vicon's "Foot Strike" and "Foot Off").

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "io/report_summary.hpp"
#include "kernel/take.hpp"

namespace stillpoint {

struct GaitEvent {
  std::string foot;       // the foot's top segment (FootSummary::foot)
  bool strike = false;    // true: a foot strike, the footprint's first frame; false: a foot off
  std::size_t frame = 0;  // 0-based; a foot off is the footprint's last frame in contact
};

// Per foot of `feet` (summarize), a strike at each footprint's first frame and an off at its
// last, left out at the take's first and last frames (`frames`): the take does not show the
// foot arrive or leave there. In frame order; on one frame, in the order of `feet`, strikes
// first.
std::vector<GaitEvent> gait_events(const std::vector<FootSummary>& feet, std::size_t frames);

// The CSV `foot,event,frame,file_frame,time`: `event` "strike" or "off", `frame` 0-based,
// `file_frame` in the file's own numbering (frame + Take::file_first_frame: a C3D file's),
// `time` in seconds from frame 0. A foot's name is quoted as csv_field does.
void write_gait_events_csv(std::ostream& out, const Take& take,
                           const std::vector<GaitEvent>& events);

}  // namespace stillpoint
