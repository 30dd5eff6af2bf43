#pragma once
// The counts a report prints (io/detection_writer.hpp) of a detection (merge).

#include "io/detection_writer.hpp"
#include "merge/detect_constraints.hpp"

namespace stillpoint {

inline DetectionCounts detection_counts(const Detection& d) {
  return {d.pairs, d.elementary, d.prop_examined_with_holder, d.implied_through_world,
          d.implied_along_skeleton};
}

}  // namespace stillpoint
