#include "io/gait_events_writer.hpp"

#include <algorithm>
#include <cstdio>

#include "io/csv_field.hpp"
#include "kernel/ascii.hpp"

namespace stillpoint {

std::vector<GaitEvent> gait_events(const std::vector<FootSummary>& feet, std::size_t frames) {
  std::vector<GaitEvent> out;  // in the order of `feet`, which the stable sort keeps on ties
  for (const FootSummary& foot : feet) {
    for (const auto& [first, last] : foot.prints) {
      if (first > 0) {
        out.push_back({foot.foot, true, first});
      }
      if (last + 1 < frames) {
        out.push_back({foot.foot, false, last});
      }
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const GaitEvent& a, const GaitEvent& b) {
    return a.frame != b.frame ? a.frame < b.frame : a.strike && !b.strike;
  });
  return out;
}

void write_gait_events_csv(std::ostream& out, const Take& take,
                           const std::vector<GaitEvent>& events) {
  out << "foot,event,frame,file_frame,time\n";
  char time[32];
  for (const GaitEvent& e : events) {
    std::snprintf(time, sizeof time, "%.17g", static_cast<double>(e.frame) / take.fps);
    out << csv_field(replace_control_characters(e.foot)) << ',' << (e.strike ? "strike" : "off")
        << ',' << e.frame << ',' << e.frame + take.file_first_frame << ',' << time << '\n';
  }
}

}  // namespace stillpoint
