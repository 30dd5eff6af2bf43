#pragma once
// Writers for `stillpoint detect`: the JSON contract (DESIGN.md §4) and a text listing.

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "kernel/constraint.hpp"
#include "kernel/detection_settings.hpp"
#include "kernel/take.hpp"

namespace stillpoint {

// A pair examined with a speed tolerance its jitter raised (Detection::raised_steps).
struct RaisedSpeedTolerance {
  std::size_t object = 0;
  std::optional<std::size_t> reference;  // nullopt: the world
  double speed = 0.0;                    // the tolerance used, m/s
};

struct DetectionCounts {
  std::size_t pairs = 0;       // (object, reference) pairs examined
  std::size_t elementary = 0;  // elementary constraints over all steps and pairs
  // Per object, 1 for a prop examined against an object that is no prop (Detection's
  // prop_examined_with_holder); empty: every prop was.
  std::vector<char> prop_examined_with_holder;
  // Constraints between objects left out as implied by both being still against the world
  // (Detection::implied_through_world).
  std::size_t implied_through_world = 0;
  // Constraints between segments of one hierarchy left out as following from constraints
  // against a segment between them (Detection::implied_along_skeleton).
  std::size_t implied_along_skeleton = 0;
  // The pairs whose speed tolerance was raised to their jitter, in pair order.
  std::vector<RaisedSpeedTolerance> raised_speed_tolerances = {};
};

// What the reports say of the speed tolerances raised by the pairs' jitter (after "jitter"),
// empty when none was: "raised the speed tolerance of 21 of 22 pairs, up to 2.74 m/s
// (LowerLeg_L against world)", without the pair in parentheses when the text would be longer
// than `columns`.
std::string raised_tolerances_text(const Take& take, const DetectionCounts& counts,
                                   std::size_t columns);

// What the reports say of the constraints left out as implied, one entry per nonzero count:
// the count and the phrase after it ("more between objects, both still against the world").
std::vector<std::pair<std::size_t, const char*>> implied_counts(const DetectionCounts& counts);

// {"schema": "stillpoint/1", "take": {...}, "parameters": {...}, "constraints": [...],
//  "summary": {...}} on one line, then a newline. Geometry is in file units, tolerances in SI.
// A constraint over frames whose pose was interpolated for its object or reference
// (Object::filled) says how many: "interpolated_frames". The summary lists the pairs whose speed
// tolerance was raised, with the tolerance used: "raised_speed_tolerances", only when any was.
void write_detection_json(std::ostream& out, const Take& take, const DetectionSettings& settings,
                          const std::vector<Constraint>& constraints,
                          const DetectionCounts& counts);

// A plain listing: the take and settings, then one line per constraint.
void write_detection_text(std::ostream& out, const Take& take, const DetectionSettings& settings,
                          const std::vector<Constraint>& constraints,
                          const DetectionCounts& counts);

}  // namespace stillpoint
