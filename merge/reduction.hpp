#pragma once
// Reduction of one pair's temporal graph into its final constraints (paper §3.2,
// DESIGN.md §3): the minimal exhaustive set.

#include <cmath>
#include <cstddef>
#include <vector>

#include "detect/elementary_constraint.hpp"
#include "detect/zone.hpp"
#include "kernel/constraint.hpp"
#include "kernel/rigid_transform.hpp"

namespace stillpoint {

// The tolerances of one take, converted to its unit and frame rate.
struct PairTolerances {
  double step = 0.0;        // per-step displacement, file units
  double drift = 0.0;       // positional drift over a constraint, file units
  double creep = INFINITY;  // steady sliding speed of a constraint's geometry, file units/frame
  // Shortest constraint, end - start in frames: ceil(min_duration * fps - 1e-9), so that
  // 0.1 s at 120 fps is 12 frames although the double 0.1 is slightly more than 1/10.
  std::size_t min_frames = 0;
  // Deviations at or below this are never trimmed from a constraint's ends, file units.
  double trim_floor = 0.0;
  // Sweep backward too (DetectionSettings::both_directions).
  bool both_directions = false;
};

// Final constraints of one pair from its relative poses, zone and elementary constraints.
// For each connected component of the temporal graph:
// - rigid: over the whole component, from rigid steps (a step above the step tolerance does
//   not cut it: every frame is checked);
// - line and point: over the whole component, unless a rigid constraint spans all of it;
// the maximal intervals on which the fitted geometry holds (every witness within the drift
// tolerance of its mean on every frame) are found by a sweep (forward in time; with
// both_directions also backward, the windows of both kept), their ends trimmed of frames
// that deviate more than the constraint's own noise (3 times its median deviation, at least
// trim_floor), and kept when they last at least min_frames (half of it when they touch the first or
// last frame, or a frame next to one of `unmeasured`: the take or a gap may have cut them short).
// Then no constraint implied by another is kept: a line or point within a rigid interval, a point
// on a line within its interval, or a constraint inside another of the same kind and geometry. The
// result is sorted by (start, kind, end); object and reference are left unset. `unmeasured`: per
// frame, 1 where the pose of either object was filled in, not measured, and no elementary
// constraint touches it (DetectionSettings:: split_at_gaps); empty when every frame counts as
// measured.
std::vector<Constraint> reduce_pair(const std::vector<RigidTransform>& poses, const Zone& zone,
                                    const std::vector<ElementaryConstraint>& elementary,
                                    const PairTolerances& tolerances,
                                    const std::vector<char>& unmeasured = {});

}  // namespace stillpoint
