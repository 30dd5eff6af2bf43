#pragma once
// The minimal set across pairs (paper §3.2, DESIGN.md §3): a constraint of an object against
// another object is implied when both are still against the world over its frames.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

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

// Whether geometry of `kind` at `p` (a point; for a line with unit direction `u`), in an
// object P's coordinates, is still against another object X over the frames of a
// constraint `w` of P against X that spans them, `wp` and `wu` being w's geometry in P's
// coordinates: always when w is rigid; for a point, on w's point or line, within `drift`;
// for a line, its two points `half_length` either side of p on w's line. A rigid geometry
// needs a rigid w.
bool geometry_still(ConstraintKind kind, const Eigen::Vector3d& p, const Eigen::Vector3d& u,
                    ConstraintKind w_kind, const Eigen::Vector3d& wp, const Eigen::Vector3d& wu,
                    double half_length, double drift);

// `constraints` without those implied_through_world by the constraints against the world
// among them, either way round (B rigid and A's geometry still, or A rigid and B's geometry,
// c's in B's coordinates, still), in the same order. half_length: per object (Take::objects index),
// file units.
std::vector<Constraint> without_implied_through_world(const std::vector<Constraint>& constraints,
                                                      const std::vector<double>& half_length,
                                                      double drift);

}  // namespace stillpoint
