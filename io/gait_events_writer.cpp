#include "io/gait_events_writer.hpp"

#include <algorithm>
#include <cstdio>

#include "io/csv_field.hpp"
#include "kernel/ascii.hpp"

namespace stillpoint {

std::vector<GaitEvent> gait_events(const std::vector<FootSummary>& feet, std::size_t frames) {
  struct Keyed {
    GaitEvent event;
    std::size_t foot;  // its index in `feet`
  };
  std::vector<Keyed> all;
  for (std::size_t k = 0; k < feet.size(); ++k) {
    for (const auto& [first, last] : feet[k].prints) {
      if (first > 0) {
        all.push_back({{feet[k].foot, true, first}, k});
      }
      if (last + 1 < frames) {
        all.push_back({{feet[k].foot, false, last}, k});
      }
    }
  }
  std::stable_sort(all.begin(), all.end(), [](const Keyed& a, const Keyed& b) {
    if (a.event.frame != b.event.frame) {
      return a.event.frame < b.event.frame;
    }
    if (a.event.strike != b.event.strike) {
      return a.event.strike;
    }
    return a.foot < b.foot;
  });
  std::vector<GaitEvent> out;
  out.reserve(all.size());
  for (Keyed& k : all) {
    out.push_back(std::move(k.event));
  }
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
