#include "merge/skeleton_implication.hpp"

#include <algorithm>
#include <cassert>
#include <map>
#include <utility>

#include "merge/world_implication.hpp"

namespace stillpoint {
namespace {

bool spans(const Constraint& outer, const Constraint& inner) {
  return outer.start <= inner.start && inner.end <= outer.end;
}

// The geometry of constraint w, one of whose objects is `who`, in who's coordinates: the
// object's local geometry, or the geometry in the reference's coordinates.
std::pair<Eigen::Vector3d, Eigen::Vector3d> geometry_of(const Constraint& w, std::size_t who) {
  if (w.object == who) {
    return {w.local_point, w.local_direction};
  }
  assert(w.reference && *w.reference == who);
  return {w.point, w.direction};
}

std::size_t depth(const std::vector<SkeletonObject>& objects, std::size_t a) {
  std::size_t d = 0;
  for (std::optional<std::size_t> p = objects[a].parent; p; p = objects[*p].parent) {
    ++d;
  }
  return d;
}

}  // namespace

std::optional<std::size_t> hierarchy_distance(const std::vector<SkeletonObject>& objects,
                                              std::size_t a, std::size_t b) {
  std::size_t da = depth(objects, a), db = depth(objects, b);
  std::size_t steps = 0;
  for (; da > db; --da, ++steps) {
    a = *objects[a].parent;
  }
  for (; db > da; --db, ++steps) {
    b = *objects[b].parent;
  }
  while (a != b) {
    if (!objects[a].parent || !objects[b].parent) {
      return std::nullopt;  // two roots
    }
    a = *objects[a].parent;
    b = *objects[b].parent;
    steps += 2;
  }
  return steps;
}

std::vector<Constraint> without_implied_along_skeleton(const std::vector<Constraint>& constraints,
                                                       const std::vector<SkeletonObject>& objects,
                                                       double drift) {
  // The constraints of each unordered pair of objects, by index into `constraints`.
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> by_pair;
  // Per object, the other objects it has constraints with.
  std::vector<std::vector<std::size_t>> partners(objects.size());
  const auto key = [](std::size_t a, std::size_t b) {
    return std::pair<std::size_t, std::size_t>(std::min(a, b), std::max(a, b));
  };
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    const Constraint& c = constraints[i];
    if (!c.reference) {
      continue;
    }
    std::vector<std::size_t>& in_pair = by_pair[key(c.object, *c.reference)];
    if (in_pair.empty()) {
      partners[c.object].push_back(*c.reference);
      partners[*c.reference].push_back(c.object);
    }
    in_pair.push_back(i);
  }
  const auto of_pair = [&](std::size_t a, std::size_t b) -> const std::vector<std::size_t>& {
    static const std::vector<std::size_t> none;
    const auto it = by_pair.find(key(a, b));
    return it == by_pair.end() ? none : it->second;
  };
  // c follows through x when `rigid_one` is rigid against x over c's frames and `other` has a
  // constraint against x spanning them with c's geometry (p, u) in other's coordinates.
  const auto follows = [&](const Constraint& c, std::size_t rigid_one, std::size_t other,
                           std::size_t x, const Eigen::Vector3d& p, const Eigen::Vector3d& u) {
    const std::vector<std::size_t>& rigid = of_pair(rigid_one, x);
    if (std::none_of(rigid.begin(), rigid.end(), [&](std::size_t k) {
          return constraints[k].kind == ConstraintKind::rigid && spans(constraints[k], c);
        })) {
      return false;
    }
    const std::vector<std::size_t>& held = of_pair(other, x);
    return std::any_of(held.begin(), held.end(), [&](std::size_t k) {
      const Constraint& w = constraints[k];
      if (!spans(w, c)) {
        return false;
      }
      const auto [wp, wu] = geometry_of(w, other);
      return geometry_still(c.kind, p, u, w.kind, wp, wu, objects[other].half_length, drift);
    });
  };
  const auto implied = [&](const Constraint& c) {
    if (!c.reference || objects[c.object].prop || objects[*c.reference].prop) {
      return false;
    }
    const std::size_t a = c.object, b = *c.reference;
    const std::optional<std::size_t> d = hierarchy_distance(objects, a, b);
    if (!d || *d < 2) {
      return false;
    }
    for (const std::size_t x : partners[a]) {
      if (x == b || objects[x].prop) {
        continue;
      }
      const std::optional<std::size_t> da = hierarchy_distance(objects, a, x);
      const std::optional<std::size_t> db = hierarchy_distance(objects, b, x);
      if (!da || !db || *da >= *d || *db >= *d) {
        continue;
      }
      if (follows(c, b, a, x, c.local_point, c.local_direction) ||
          follows(c, a, b, x, c.point, c.direction)) {
        return true;
      }
    }
    return false;
  };
  std::vector<Constraint> out;
  out.reserve(constraints.size());
  for (const Constraint& c : constraints) {
    if (!implied(c)) {
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace stillpoint
