#pragma once
// The minimal set across pairs (paper §3.2, DESIGN.md §3): a constraint of an object against
// another object is implied when both are still against the world over its frames.

#include <cstddef>
#include <vector>

#include "kernel/constraint.hpp"

namespace stillpoint {

// Whether `c` (object A against object B) follows from A's and B's constraints against the
// world, `object_world` and `reference_world`: one rigid constraint of B spans c's frames
// (B's pose is constant over them), and one constraint of A spans them with c's geometry in
// A's coordinates: rigid; the same point, or a line through it, for a point; the same line
// for a line (its two points `half_length` either side of `local_point` within `drift` of
// the other line). Such a c holds within twice the drift tolerance, by composition. A
// constraint against the world is never implied here.
bool implied_through_world(const Constraint& c, const std::vector<Constraint>& object_world,
                           const std::vector<Constraint>& reference_world, double half_length,
                           double drift);

// `constraints` without those implied_through_world by the constraints against the world
// among them, in the same order. half_length: per object (Take::objects index), file units.
std::vector<Constraint> without_implied_through_world(const std::vector<Constraint>& constraints,
                                                      const std::vector<double>& half_length,
                                                      double drift);

}  // namespace stillpoint
