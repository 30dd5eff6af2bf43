#include "merge/world_implication.hpp"

#include <algorithm>
#include <cassert>

#include "kernel/exact_predicates.hpp"

namespace stillpoint {
namespace {

bool spans(const Constraint& outer, const Constraint& inner) {
  return outer.start <= inner.start && inner.end <= outer.end;
}

// Whether the world constraint `w` of c's object makes c's geometry, in the object's
// coordinates, still against the world over c's frames.
bool geometry_still(const Constraint& c, const Constraint& w, double half_length, double drift) {
  if (w.kind == ConstraintKind::rigid) {
    return true;
  }
  if (c.kind == ConstraintKind::point) {
    return w.kind == ConstraintKind::point
               ? within_distance(c.local_point, w.local_point, drift)
               : point_line_within(c.local_point, w.local_point, w.local_direction, drift);
  }
  if (c.kind == ConstraintKind::line && w.kind == ConstraintKind::line) {
    const Eigen::Vector3d along = half_length * c.local_direction;
    return point_line_within(c.local_point + along, w.local_point, w.local_direction, drift) &&
           point_line_within(c.local_point - along, w.local_point, w.local_direction, drift);
  }
  return false;  // a rigid c needs a rigid w
}

}  // namespace

bool implied_through_world(const Constraint& c, const std::vector<Constraint>& object_world,
                           const std::vector<Constraint>& reference_world, double half_length,
                           double drift) {
  if (!c.reference) {
    return false;
  }
  const auto reference_still = [&](const Constraint& w) {
    assert(!w.reference && w.object == *c.reference);
    return w.kind == ConstraintKind::rigid && spans(w, c);
  };
  const auto object_still = [&](const Constraint& w) {
    assert(!w.reference && w.object == c.object);
    return spans(w, c) && geometry_still(c, w, half_length, drift);
  };
  return std::any_of(reference_world.begin(), reference_world.end(), reference_still) &&
         std::any_of(object_world.begin(), object_world.end(), object_still);
}

std::vector<Constraint> without_implied_through_world(const std::vector<Constraint>& constraints,
                                                      const std::vector<double>& half_length,
                                                      double drift) {
  std::vector<std::vector<Constraint>> world(half_length.size());
  for (const Constraint& c : constraints) {
    if (!c.reference) {
      assert(c.object < world.size());
      world[c.object].push_back(c);
    }
  }
  std::vector<Constraint> out;
  out.reserve(constraints.size());
  for (const Constraint& c : constraints) {
    if (!c.reference || !implied_through_world(c, world[c.object], world[*c.reference],
                                               half_length[c.object], drift)) {
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace stillpoint
