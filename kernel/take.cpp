#include "kernel/take.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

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
  std::vector<char> detached(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Object& o = objects[i];
    if (!o.parent || o.fixed_offset || subtree[i] > kMaxPropParts || o.world.empty()) {
      continue;
    }
    const std::vector<RigidTransform>& parent = objects[*o.parent].world;
    if (parent.size() != o.world.size()) {
      continue;
    }
    // One pass for the largest change and the range of lengths; the median is taken only
    // when they do not decide (it lies within [shortest, longest]).
    const auto offset = [&](std::size_t f) -> Eigen::Vector3d {
      return parent[f].rotation.transpose() * (o.world[f].translation - parent[f].translation);
    };
    const Eigen::Vector3d first = offset(0);
    double change = 0.0;
    double shortest = INFINITY;
    double longest = 0.0;
    for (std::size_t f = 0; f < o.world.size(); ++f) {
      const Eigen::Vector3d v = offset(f);
      change = std::max(change, (v - first).norm());
      shortest = std::min(shortest, v.norm());
      longest = std::max(longest, v.norm());
    }
    if (change <= kDetachedOffsetChange * shortest) {
      continue;
    }
    if (change > kDetachedOffsetChange * longest) {
      detached[i] = 1;
      continue;
    }
    std::vector<double> length(o.world.size());
    for (std::size_t f = 0; f < o.world.size(); ++f) {
      length[f] = offset(f).norm();
    }
    detached[i] = change > kDetachedOffsetChange * nth_smallest(length, length.size() / 2);
  }
  // A detached object's subtree (parents come before their children).
  for (std::size_t i = 0; i < n; ++i) {
    detached[i] = detached[i] || (objects[i].parent && detached[*objects[i].parent]);
    objects[i].prop = objects[i].prop || detached[i];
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

std::vector<std::size_t> children_of(const Take& take, std::size_t index) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < take.objects.size(); ++i) {
    if (take.objects[i].parent == index) {
      out.push_back(i);
    }
  }
  return out;
}

std::size_t interpolated_frames(const Take& take, const Constraint& c) {
  const Object& object = take.objects[c.object];
  const Object* reference = c.reference ? &take.objects[*c.reference] : nullptr;
  if (object.filled.empty() && (reference == nullptr || reference->filled.empty())) {
    return 0;
  }
  std::size_t n = 0;
  for (std::size_t f = c.start; f <= c.end; ++f) {
    n += object.filled_at(f) || (reference != nullptr && reference->filled_at(f));
  }
  return n;
}

}  // namespace stillpoint
