#include "merge/reduction.hpp"

#include <algorithm>
#include <cassert>
#include <optional>
#include <tuple>

#include "kernel/exact_predicates.hpp"
#include "kernel/order_statistics.hpp"
#include "merge/interval_fit.hpp"
#include "merge/temporal_graph.hpp"

namespace stillpoint {
namespace {

struct Window {
  std::size_t s;
  std::size_t e;
};

// The position furthest from `from` towards `to` (either side) at which `feasible` holds,
// feasible(from) being known: galloping (1, 3, 7, ... positions away), then bisection between
// the last feasible and the first infeasible position found. When `to_infeasible`,
// feasible(to) is known false and not asked.
template <class Feasible>
std::size_t reach_towards(std::size_t from, std::size_t to, bool to_infeasible,
                          const Feasible& feasible) {
  const auto distance = [](std::size_t a, std::size_t b) { return a > b ? a - b : b - a; };
  std::size_t good = from;
  std::optional<std::size_t> bad;
  if (to_infeasible) {
    bad = to;
  }
  for (std::size_t stride = 1; good != to; stride *= 2) {
    const std::size_t d = std::min(stride, distance(good, to));
    const std::size_t cand = to > from ? good + d : good - d;
    if (to_infeasible && cand == to) {
      break;
    }
    if (!feasible(cand)) {
      bad = cand;
      break;
    }
    good = cand;
  }
  while (bad && distance(good, *bad) > 1) {
    const std::size_t mid = std::min(good, *bad) + distance(good, *bad) / 2;
    (feasible(mid) ? good : *bad) = mid;
  }
  return good;
}

// The fits of `fit` with time reversed, for a sweep backward: frame j is `fit`'s frame
// n - 1 - j (candidates keep `fit`'s frames).
class ReversedFit {
 public:
  ReversedFit(const IntervalFit& fit, std::size_t frames) : fit_(fit), n_(frames) {}
  bool feasible(ConstraintKind kind, std::size_t s, std::size_t e) const {
    return fit_.feasible(kind, n_ - 1 - e, n_ - 1 - s);
  }
  std::optional<Candidate> fit(ConstraintKind kind, std::size_t s, std::size_t e) const {
    return fit_.fit(kind, n_ - 1 - e, n_ - 1 - s);
  }
  bool frame_holds(const Candidate& c, std::size_t j, double limit) const {
    return fit_.frame_holds(c, n_ - 1 - j, limit);
  }
  double drift_tolerance() const { return fit_.drift_tolerance(); }

 private:
  const IntervalFit& fit_;
  std::size_t n_;
};

// Windows on which `kind` holds, in [first, last], in order. From a start s, the end is
// pushed as far as the refitted geometry holds (galloping, then bisection); the window is then
// extended to the left, so the next geometry's reach is not a compromise between two (the
// heel point of a heel rocker, then the ball point of the foot flat and toe rocker that
// follow). The next window starts where this one ends. long_enough(s, e): whether [s, e] is
// long enough to be a constraint; a window that is not even from `first` is not extended.
// may_start(s): whether a window may start at frame s (it may then span any frame).
// Fit: IntervalFit, or ReversedFit for a sweep backward.
template <class Fit, class LongEnough, class MayStart>
std::vector<Window> sweep(const Fit& fit, ConstraintKind kind, std::size_t first, std::size_t last,
                          const LongEnough& long_enough, const MayStart& may_start) {
  std::vector<Window> out;
  const auto ok = [&](std::size_t s, std::size_t e) { return fit.feasible(kind, s, e); };
  std::size_t s = first;
  while (s < last) {
    if (!may_start(s) || !ok(s, s + 1)) {
      ++s;
      continue;
    }
    const std::size_t lo =
        reach_towards(s + 1, last, false, [&](std::size_t e) { return ok(s, e); });
    // Extend left: with the geometry fixed, as far as its points stay within the drift
    // tolerance; then, unless the window refit from there is feasible, only as far as it is
    // (galloping back from the last feasible start, then bisection); refitting until it stops
    // growing. The longer window's own fit and tolerance decide each step, not the shorter
    // one's (over a few frames that is the noise of those frames, and a toe line that holds
    // back over the foot flat was cut at the toe rocker's first frame), and a window whose
    // refit no longer holds is never taken (it was lost whole, extension and all).
    std::size_t b = s;
    for (int round = 0; round < 8 && long_enough(first, lo); ++round) {
      const std::optional<Candidate> c = fit.fit(kind, b, lo);
      assert(c);  // [b, lo] is feasible
      // At most eight times the window's length per round, so that a short window's
      // extension costs in proportion to its length, not to its component's.
      const std::size_t floor = b - std::min(b - first, 8 * (lo - b));
      std::size_t reach = b;
      while (reach > floor && fit.frame_holds(*c, reach - 1, fit.drift_tolerance())) {
        --reach;
      }
      if (reach == b) {
        break;
      }
      if (!ok(reach, lo)) {
        b = reach_towards(b, reach, true, [&](std::size_t start) { return ok(start, lo); });
        break;
      }
      b = reach;
    }
    out.push_back({b, lo});
    s = lo;
  }
  return out;
}

// Trims the ends of window w whose deviation from the refitted geometry exceeds the
// constraint's own noise: three times the median deviation, at least `floor`.
std::optional<Candidate> refine(const IntervalFit& fit, ConstraintKind kind, Window w,
                                double floor) {
  std::optional<Candidate> c = fit.fit(kind, w.s, w.e);
  for (int iteration = 0; c && iteration < 16; ++iteration) {
    const std::vector<double> dev = fit.deviations(*c, w.s, w.e);
    const double limit = std::max(3.0 * median(dev), floor);
    std::size_t s = w.s;
    std::size_t e = w.e;
    while (s < e && dev[s - w.s] > limit) {
      ++s;
    }
    while (e > s && dev[e - w.s] > limit) {
      --e;
    }
    if (s == w.s && e == w.e) {
      return c;
    }
    if (s >= e) {
      return std::nullopt;
    }
    w = {s, e};
    c = fit.fit(kind, s, e);
  }
  return c;
}

bool contains(const Constraint& outer, const Constraint& inner) {
  return outer.start <= inner.start && inner.end <= outer.end;
}

// Whether a and b share more than half of the shorter one's frames.
bool overlaps(const Constraint& a, const Constraint& b) {
  const std::size_t lo = std::max(a.start, b.start);
  const std::size_t hi = std::min(a.end, b.end);
  const std::size_t shorter = std::min(a.end - a.start, b.end - b.start);
  return lo <= hi && 2 * (hi - lo) > shorter;
}

// Same geometry within the drift tolerance, in object and reference coordinates.
bool same_geometry(const Constraint& a, const Constraint& b, double drift, double half_length) {
  if (a.kind != b.kind) {
    return false;
  }
  if (a.kind == ConstraintKind::rigid) {
    return within_distance(a.point, b.point, drift);  // the origin, where it rests
  }
  if (a.kind == ConstraintKind::point) {
    return within_distance(a.local_point, b.local_point, drift) &&
           within_distance(a.point, b.point, drift);
  }
  const auto close = [&](const Eigen::Vector3d& pa, const Eigen::Vector3d& ua,
                         const Eigen::Vector3d& pb, const Eigen::Vector3d& ub) {
    return point_line_within(pa + half_length * ua, pb, ub, drift) &&
           point_line_within(pa - half_length * ua, pb, ub, drift);
  };
  return close(a.local_point, a.local_direction, b.local_point, b.local_direction) &&
         close(a.point, a.direction, b.point, b.direction);
}

// Whether `c` is implied by `other`. `other_first` breaks exact ties; with `drift_first`
// (sweeps both ways), of two copies as long, the one that drifts less is kept before the
// earlier: a choice that does not depend on the direction of time.
bool implied_by(const Constraint& c, const Constraint& other, bool other_first, double drift,
                double half_length, bool drift_first) {
  if (other.kind == ConstraintKind::rigid && c.kind != ConstraintKind::rigid) {
    return contains(other, c);
  }
  if (c.kind == ConstraintKind::point && other.kind == ConstraintKind::line) {
    return contains(other, c) &&
           point_line_within(c.local_point, other.local_point, other.local_direction, drift);
  }
  if (c.kind == other.kind && overlaps(c, other) && same_geometry(c, other, drift, half_length)) {
    // Overlapping copies of one geometry: keep the longer, then the earlier.
    const std::size_t len_c = c.end - c.start;
    const std::size_t len_o = other.end - other.start;
    if (len_o != len_c) {
      return len_o > len_c;
    }
    if (drift_first && other.max_drift != c.max_drift) {
      return other.max_drift < c.max_drift;
    }
    return other.start != c.start ? other.start < c.start : other_first;
  }
  return false;
}

}  // namespace

std::vector<Constraint> reduce_pair(const std::vector<RigidTransform>& poses, const Zone& zone,
                                    const std::vector<ElementaryConstraint>& elementary,
                                    const PairTolerances& tol,
                                    const std::vector<char>& unmeasured) {
  const IntervalFit fit(poses, zone, tol.drift, tol.trim_floor, tol.creep);
  std::vector<Constraint> found;
  // A constraint cut by the start or the end of the take, or by a gap, may have lasted
  // longer: half the minimum duration is enough for it.
  const auto gap = [&](std::size_t f) { return f < unmeasured.size() && unmeasured[f] != 0; };
  const auto long_enough = [&](std::size_t start, std::size_t end) {
    const bool cut = start == 0 || end + 1 == poses.size() || gap(start - 1) || gap(end + 1);
    return end - start >= tol.min_frames || (cut && 2 * (end - start) >= tol.min_frames);
  };
  const auto keep = [&](ConstraintKind kind, const std::vector<Window>& windows) {
    for (const Window& w : windows) {
      // Refining only trims, so a window too short already stays too short.
      if (!long_enough(w.s, w.e)) {
        continue;
      }
      const std::optional<Candidate> c = refine(fit, kind, w, tol.trim_floor);
      if (c && long_enough(c->start, c->end) &&
          fit.holds(*c, fit.tolerance(kind, c->start, c->end)) && fit.steady(*c)) {
        found.push_back(fit.to_constraint(*c));
      }
    }
  };
  const auto any_step = [](std::size_t) { return true; };
  const std::size_t n = poses.size();
  const ReversedFit reversed(fit, n);
  // The windows of a sweep forward and, with both_directions, those of a sweep backward,
  // mapped back. may_start_backward(f) is may_start for frame f of the reversed take, and
  // long_enough_backward(s, e) long_enough for its frames s to e (a gap beside them is beside
  // the frames they are).
  const auto long_enough_backward = [&](std::size_t s, std::size_t e) {
    return long_enough(n - 1 - e, n - 1 - s);
  };
  const auto windows = [&](ConstraintKind kind, std::size_t first, std::size_t last,
                           const auto& may_start, const auto& may_start_backward) {
    std::vector<Window> w = sweep(fit, kind, first, last, long_enough, may_start);
    if (tol.both_directions) {
      for (const Window& b : sweep(reversed, kind, n - 1 - last, n - 1 - first,
                                   long_enough_backward, may_start_backward)) {
        w.push_back({n - 1 - b.e, n - 1 - b.s});
      }
    }
    return w;
  };
  for (const TemporalComponent& comp : temporal_components(elementary, zone)) {
    // Every window a sweep finds lies within the component's frames, and refining only
    // trims: a component too short for a constraint yields none.
    const std::size_t first_frame = comp.first_frame(elementary);
    const std::size_t last_frame = comp.last_frame(elementary);
    if (!long_enough(first_frame, last_frame)) {
      continue;
    }
    // Rigid: over the whole component, as lines and points, windows starting on rigid steps
    // (a step that noise lifts above the step tolerance does not cut a still body's
    // constraint; every frame must still hold).
    // The component's steps are consecutive: frame f's is elementary[comp.first + f - first].
    const auto rigid_step = [&](std::size_t f) {
      return elementary[comp.first + (f - first_frame)].kind == ElementaryKind::rigid;
    };
    // Backward, a window starts at frame f of the reversed take on the step that ends there,
    // from frame n - 2 - f to n - 1 - f.
    keep(ConstraintKind::rigid, windows(ConstraintKind::rigid, first_frame, last_frame, rigid_step,
                                        [&](std::size_t f) { return rigid_step(n - 2 - f); }));
    // A rigid constraint over the whole component implies every line and point in it.
    if (std::any_of(found.begin(), found.end(), [&](const Constraint& c) {
          return c.kind == ConstraintKind::rigid && c.start == first_frame && c.end == last_frame;
        })) {
      continue;
    }
    // Lines and points: over the whole component. Steps within the speed tolerance are rigid
    // even when the body turns slowly about a hinge or a pivot, so this includes runs of rigid
    // steps; a line or point inside a rigid constraint is dropped below as implied.
    keep(ConstraintKind::line,
         windows(ConstraintKind::line, first_frame, last_frame, any_step, any_step));
    keep(ConstraintKind::point,
         windows(ConstraintKind::point, first_frame, last_frame, any_step, any_step));
  }
  // The minimal set: drop every constraint implied by another kept one.
  const double half_length = zone.extent();
  std::vector<Constraint> out;
  for (std::size_t i = 0; i < found.size(); ++i) {
    bool implied = false;
    for (std::size_t k = 0; k < found.size() && !implied; ++k) {
      implied = k != i &&
                implied_by(found[i], found[k], k < i, tol.drift, half_length, tol.both_directions);
    }
    if (!implied) {
      out.push_back(found[i]);
    }
  }
  std::sort(out.begin(), out.end(), [](const Constraint& a, const Constraint& b) {
    return std::make_tuple(a.start, a.kind, a.end) < std::make_tuple(b.start, b.kind, b.end);
  });
  return out;
}

}  // namespace stillpoint
