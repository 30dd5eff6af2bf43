#pragma once
// The counts a report prints (io/detection_writer.hpp) of a detection (merge).

#include "io/detection_writer.hpp"
#include "merge/detect_constraints.hpp"

namespace stillpoint {

// The raised per-step tolerances as speeds: file units per step times the frame rate and the
// metres per unit of `take`, the take detected.
inline DetectionCounts detection_counts(const Detection& d, const Take& take) {
  DetectionCounts c{d.pairs, d.elementary, d.prop_examined_with_holder, d.implied_through_world,
                    d.implied_along_skeleton};
  for (const RaisedStep& r : d.raised_steps) {
    c.raised_speed_tolerances.push_back(
        {r.object, r.reference, r.step * take.fps * take.metres_per_unit});
  }
  return c;
}

}  // namespace stillpoint
