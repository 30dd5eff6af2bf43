#pragma once
// Per-frame contact labels: read from another detector's CSV, derived from a stillpoint
// report, or computed by the common public heuristics.

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "kernel/constraint.hpp"
#include "kernel/take.hpp"

namespace stillpoint {

struct ContactLabels {
  std::size_t frames = 0;
  double fps = 0.0;                        // 0 when the source does not say
  std::vector<std::string> names;          // segment or joint names
  std::vector<std::vector<bool>> contact;  // [name][frame]
};

// A CSV with header `frame,NAME1,NAME2,...` and one row per frame (0/1 values, frames
// 0..N-1 in order), the layout of LAFAN1- and HumanML3D-style contact arrays; a field may be
// quoted ("a,b", with "" for a quote). Throws
// InputError naming the file and line for anything else.
ContactLabels read_contact_csv(const std::string& path);

// Per frame, whether a constraint of each of `objects` (indices into take.objects, columns in
// that order) against the world covers it: the labels read_report_contacts reads from the
// report of `constraints`, with a column also for an object examined and never still.
ContactLabels world_contacts(const Take& take, const std::vector<Constraint>& constraints,
                             const std::vector<std::size_t>& objects);

// The CSV read_contact_csv reads: `frame,NAME1,NAME2,...`, then per frame its number and a 0
// or 1 per name. A name with a comma or a double quote is quoted as CSV does (read_contact_csv
// reads it back); control characters in names are written as '?', so a row is one line.
void write_contact_csv(std::ostream& out, const ContactLabels& labels);

// A stillpoint JSON report (schema stillpoint/1): a segment is in contact on a frame when a
// constraint against the world covers it. Every object that has one is listed. Throws
// InputError for malformed reports.
ContactLabels read_report_contacts(const std::string& path);

// The take files a report was made from (its take.files), and its unit.
struct ReportTake {
  std::vector<std::string> files;
  std::string unit;
  std::string clip;  // the --clip it was read with; empty for the default
};
ReportTake read_report_take(const std::string& path);

// Public velocity and height threshold heuristics on foot joints (joints whose names contain foot,
// ankle or toe), with their published thresholds converted to physical units:
// - "lafan1": squared per-frame displacement below 0.02 cm^2 at 30 fps, i.e. speed below
//   0.0424 m/s;
// - "humanml3d": squared per-frame displacement below 0.002 m^2 at 20 fps, i.e. speed below
//   0.894 m/s;
// - "humor": speed below 0.005 m per frame at 30 fps (0.15 m/s) and height above the floor
//   below 0.04 m (toes) or 0.08 m (ankles, feet); the floor is the lowest median height of the
//   toes while they are slow, the up axis the one along which roots stand above feet.
// UnderPressure's tuned baseline is not included: its thresholds could not be verified.
// Speeds are measured per frame of the take, so the thresholds keep their physical meaning
// at any frame rate. Throws std::invalid_argument for another name.
ContactLabels heuristic_contacts(const Take& take, const std::string& heuristic);

// The names heuristic_contacts accepts.
std::vector<std::string> heuristic_names();

}  // namespace stillpoint
