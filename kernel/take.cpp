#include "kernel/take.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <optional>

#include "kernel/order_statistics.hpp"

namespace stillpoint {

double fps_from_frame_time(double frame_time) {
  assert(frame_time > 0.0);
  const double raw = 1.0 / frame_time;
  const double snapped = std::round(raw);
  return std::abs(raw - snapped) <= 1e-4 * raw ? snapped : raw;
}

void mark_props(std::vector<Object>& objects) {
  const std::size_t n = objects.size();
  std::vector<std::size_t> root(n);     // the root of each object's hierarchy
  std::vector<std::size_t> size(n, 0);  // objects per hierarchy, by root
  for (std::size_t i = 0; i < n; ++i) {
    assert(!objects[i].parent || *objects[i].parent < i);
    root[i] = objects[i].parent ? root[*objects[i].parent] : i;
    ++size[root[i]];
  }
  const std::size_t largest = n == 0 ? 0 : *std::max_element(size.begin(), size.end());
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t parts = size[root[i]];
    if (!objects[i].prop_from_file) {
      objects[i].prop = parts == 1 || (parts <= kMaxPropParts && parts < largest);
    }
  }
}

std::vector<std::pair<std::size_t, std::size_t>> ForcePlate::loaded(double newtons) const {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t f = 0; f < load.size(); ++f) {
    if (load[f] > newtons) {
      if (out.empty() || out.back().second + 1 != f) {
        out.emplace_back(f, f);
      } else {
        out.back().second = f;
      }
    }
  }
  return out;
}

void mark_detached_props(std::vector<Object>& objects) {
  const std::size_t n = objects.size();
  std::vector<std::size_t> subtree(n, 1);  // objects in each object's subtree
  for (std::size_t i = n; i-- > 0;) {
    if (objects[i].parent) {
      assert(*objects[i].parent < i);
      subtree[*objects[i].parent] += subtree[i];
    }
  }
  // Per measured object, the largest change of its offset from its parent and the range of
  // the offset's lengths, in one pass; the median is taken only when they do not decide (it
  // lies within [shortest, longest]).
  struct Offsets {
    double change = 0.0;
    double shortest = INFINITY;
    double longest = 0.0;
  };
  std::vector<std::optional<Offsets>> measured(n);
  double longest_bone = 0.0;  // the largest shortest offset: the rig's longest bone
  const auto offset = [&](std::size_t i, std::size_t f) -> Eigen::Vector3d {
    const RigidTransform& parent = objects[*objects[i].parent].world[f];
    return parent.rotation.transpose() * (objects[i].world[f].translation - parent.translation);
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Object& o = objects[i];
    if (!o.parent || o.fixed_offset || subtree[i] > kMaxPropParts || o.world.empty() ||
        objects[*o.parent].world.size() != o.world.size()) {
      continue;
    }
    Offsets m;
    const Eigen::Vector3d first = offset(i, 0);
    for (std::size_t f = 0; f < o.world.size(); ++f) {
      const Eigen::Vector3d v = offset(i, f);
      m.change = std::max(m.change, (v - first).norm());
      m.shortest = std::min(m.shortest, v.norm());
      m.longest = std::max(m.longest, v.norm());
    }
    longest_bone = std::max(longest_bone, m.shortest);
    measured[i] = m;
  }
  std::vector<char> detached(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!measured[i]) {
      continue;
    }
    const Offsets& m = *measured[i];
    // A zero-length bone's offset is rounding (a BVH end joint on its parent's, written by
    // a program that keys every bone's translation), however large its change relative to it.
    if (m.change <= kDetachedOffsetChange * m.shortest ||
        m.change <= kDetachedFloor * longest_bone) {
      continue;
    }
    if (m.change > kDetachedOffsetChange * m.longest) {
      detached[i] = 1;
      continue;
    }
    std::vector<double> length(objects[i].world.size());
    for (std::size_t f = 0; f < length.size(); ++f) {
      length[f] = offset(i, f).norm();
    }
    detached[i] = m.change > kDetachedOffsetChange * nth_smallest(length, length.size() / 2);
  }
  // A detached object's subtree (parents come before their children).
  for (std::size_t i = 0; i < n; ++i) {
    detached[i] = detached[i] || (objects[i].parent && detached[*objects[i].parent]);
    objects[i].prop = objects[i].prop || detached[i];
  }
}

void drop_prop_zone_points(std::vector<Object>& objects) {
  std::vector<std::vector<char>> dropped(objects.size());  // per object, per zone point
  for (const Object& o : objects) {
    if (!o.prop || !o.parent || !o.zone_point_in_parent || objects[*o.parent].prop) {
      continue;
    }
    std::vector<char>& d = dropped[*o.parent];
    d.resize(objects[*o.parent].zone.size(), 0);
    assert(*o.zone_point_in_parent > 0 && *o.zone_point_in_parent < d.size());
    d[*o.zone_point_in_parent] = 1;
  }
  // New indices of the points kept, for the children whose points stay.
  std::vector<std::vector<std::size_t>> kept(objects.size());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (dropped[i].empty()) {
      continue;
    }
    std::vector<Eigen::Vector3d> zone;
    kept[i].resize(dropped[i].size());
    for (std::size_t k = 0; k < dropped[i].size(); ++k) {
      kept[i][k] = zone.size();
      if (!dropped[i][k]) {
        zone.push_back(objects[i].zone[k]);
      }
    }
    objects[i].zone = std::move(zone);
  }
  for (Object& o : objects) {
    if (o.parent && o.zone_point_in_parent && !kept[*o.parent].empty()) {
      const std::size_t k = *o.zone_point_in_parent;
      o.zone_point_in_parent =
          dropped[*o.parent][k] ? std::nullopt : std::optional<std::size_t>(kept[*o.parent][k]);
    }
  }
}

std::optional<std::size_t> find_object(const Take& take, std::string_view name) {
  for (std::size_t i = 0; i < take.objects.size(); ++i) {
    if (take.objects[i].name == name) {
      return i;
    }
  }
  return std::nullopt;
}

std::string reference_name(const Take& take, const std::optional<std::size_t>& reference) {
  return reference ? take.objects[*reference].name : "world";
}

std::vector<std::size_t> children_of(const Take& take, std::size_t index) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < take.objects.size(); ++i) {
    if (take.objects[i].parent == index) {
      out.push_back(i);
    }
  }
  return out;
}

bool filled_at(const Take& take, std::size_t object, std::optional<std::size_t> reference,
               std::size_t f) {
  return take.objects[object].filled_at(f) || (reference && take.objects[*reference].filled_at(f));
}

std::size_t interpolated_frames(const Take& take, const Constraint& c) {
  if (take.objects[c.object].filled.empty() &&
      (!c.reference || take.objects[*c.reference].filled.empty())) {
    return 0;
  }
  std::size_t n = 0;
  for (std::size_t f = c.start; f <= c.end; ++f) {
    n += filled_at(take, c.object, c.reference, f);
  }
  return n;
}

}  // namespace stillpoint
