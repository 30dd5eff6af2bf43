#include "merge/world_implication.hpp"

#include <algorithm>
#include <cassert>
#include <utility>

#include "kernel/exact_predicates.hpp"

namespace stillpoint {
namespace {

bool spans(const Constraint& outer, const Constraint& inner) {
  return outer.start <= inner.start && inner.end <= outer.end;
}

// The same constraint seen from its reference: B against A, the geometry in B's coordinates
// as its local geometry and in A's as its reference-frame geometry.
Constraint reversed(const Constraint& c) {
  assert(c.reference);
  Constraint r = c;
  r.object = *c.reference;
  r.reference = c.object;
  std::swap(r.point, r.local_point);
  std::swap(r.direction, r.local_direction);
  return r;
}

}  // namespace

bool geometry_still(ConstraintKind kind, const Eigen::Vector3d& p, const Eigen::Vector3d& u,
                    ConstraintKind w_kind, const Eigen::Vector3d& wp, const Eigen::Vector3d& wu,
                    double half_length, double drift) {
  if (w_kind == ConstraintKind::rigid) {
    return true;
  }
  if (kind == ConstraintKind::point) {
    return w_kind == ConstraintKind::point ? within_distance(p, wp, drift)
                                           : point_line_within(p, wp, wu, drift);
  }
  if (kind == ConstraintKind::line && w_kind == ConstraintKind::line) {
    const Eigen::Vector3d along = half_length * u;
    return point_line_within(p + along, wp, wu, drift) &&
           point_line_within(p - along, wp, wu, drift);
  }
  return false;  // a rigid geometry needs a rigid w
}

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
    return spans(w, c) && geometry_still(c.kind, c.local_point, c.local_direction, w.kind,
                                         w.local_point, w.local_direction, half_length, drift);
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
  // Either way round: B rigid and A's geometry still, or A rigid and B's geometry still.
  const auto implied = [&](const Constraint& c) {
    if (!c.reference) {
      return false;
    }
    const std::size_t a = c.object, b = *c.reference;
    return implied_through_world(c, world[a], world[b], half_length[a], drift) ||
           implied_through_world(reversed(c), world[b], world[a], half_length[b], drift);
  };
  for (const Constraint& c : constraints) {
    if (!implied(c)) {
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace stillpoint
