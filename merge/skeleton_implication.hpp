#pragma once
// The minimal set along a skeleton (paper §3.2, DESIGN.md §3): when pairs of segments of one
// hierarchy are examined against each other (`--references all`), a constraint between two
// segments that follows from their constraints against a segment between them is left out.
// A thigh against its foot, while the knee is locked and the ankle turns about a hinge,
// follows from the thigh against the shank and the shank against the foot.

#include <cstddef>
#include <optional>
#include <vector>

#include "kernel/constraint.hpp"

namespace stillpoint {

// What the rule needs of each object (Take::objects index).
struct SkeletonObject {
  std::optional<std::size_t> parent;  // Object::parent
  bool prop = false;                  // Object::prop: props keep their constraints
  double half_length = 0.0;           // its zone's extent, file units (Zone::extent)
};

// The joints between a and b along their parents, nullopt when no common ancestor joins them
// (another hierarchy, or another file).
std::optional<std::size_t> hierarchy_distance(const std::vector<SkeletonObject>& objects,
                                              std::size_t a, std::size_t b);

// `constraints` without those between two objects A and B, no props, of one hierarchy and at
// least two joints apart, that follow from two constraints of `constraints` through an
// object X of that hierarchy nearer to both (hierarchy_distance to A and to B below A's to
// B): one of A and B is rigid against X over c's frames, and the other's constraint against
// X spans them with c's geometry in its coordinates (world_implication.hpp, geometry_still;
// c's local geometry for A, its reference-frame geometry for B). A constraint left out so
// holds, by composition, within the drift tolerance for each constraint it is composed of:
// the constraints it follows from may be left out themselves, through pairs nearer still,
// down to pairs one joint apart, which are always kept. Constraints against the world are
// never left out here. In the same order.
std::vector<Constraint> without_implied_along_skeleton(const std::vector<Constraint>& constraints,
                                                       const std::vector<SkeletonObject>& objects,
                                                       double drift);

}  // namespace stillpoint
