#include "io/frame_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace stillpoint {
namespace {

struct KeyTime {
  double t;          // seconds
  std::size_t keys;  // how many keys give it
};

// The grid of `last` + 1 frames from the first of `distinct` (sorted) to its last, on which
// each of them lies to 1 % of the spacing, at its own time; empty when one does not.
std::vector<double> grid_of(const std::vector<double>& distinct, std::size_t last) {
  const double first = distinct.front();
  const double dt = (distinct.back() - first) / static_cast<double>(last);
  std::vector<double> grid(last + 1);
  for (std::size_t k = 0; k <= last; ++k) {
    grid[k] = first + static_cast<double>(k) * dt;
  }
  for (const double t : distinct) {
    const auto k = static_cast<std::size_t>(std::llround((t - first) / dt));
    if (k > last || std::abs(t - grid[k]) > 0.01 * dt) {
      return {};
    }
    grid[k] = t;
  }
  return grid;
}

// The grid through `distinct` (sorted), as frame_grid describes it: its frames counted as
// the span over the smallest spacing or, when float32 rounding of thousands of times
// (1.2e-7 of the time: 4e-6 s at 33 s, 5e-4 of a 120 fps frame) shortens that spacing so
// that the span miscounts them by one, gap by gap.
std::vector<double> grid_through(const std::vector<double>& distinct) {
  if (distinct.size() < 2) {
    return {};
  }
  double dt = INFINITY;
  for (std::size_t k = 1; k < distinct.size(); ++k) {
    dt = std::min(dt, distinct[k] - distinct[k - 1]);
  }
  const double most = std::max(64.0 * static_cast<double>(distinct.size()), 100000.0);
  const double span = (distinct.back() - distinct.front()) / dt;
  if (!(span <= most)) {
    return {};
  }
  std::vector<double> grid = grid_of(distinct, static_cast<std::size_t>(std::llround(span)));
  if (grid.empty()) {
    double frames = 0.0;
    for (std::size_t k = 1; k < distinct.size(); ++k) {
      frames += std::round((distinct[k] - distinct[k - 1]) / dt);
    }
    if (frames >= 1.0 && frames <= most) {
      grid = grid_of(distinct, static_cast<std::size_t>(frames));
    }
  }
  return grid;
}

}  // namespace

std::vector<double> frame_grid(std::vector<double> key_times) {
  std::sort(key_times.begin(), key_times.end());
  std::vector<KeyTime> times;
  for (const double t : key_times) {
    if (times.empty() || t - times.back().t > std::max(1e-9, 2.4e-7 * std::abs(t))) {
      times.push_back({t, 0});
    }
    ++times.back().keys;
  }
  if (times.size() < 2) {
    return {};
  }
  std::vector<double> spacing(times.size() - 1);
  for (std::size_t k = 1; k < times.size(); ++k) {
    spacing[k - 1] = times[k].t - times[k - 1].t;
  }
  std::nth_element(spacing.begin(),
                   spacing.begin() + static_cast<std::ptrdiff_t>(spacing.size() / 2),
                   spacing.end());
  const double close = 0.05 * spacing[spacing.size() / 2];
  // Runs of times closer than `close`: one frame at the time most keys give, when one does;
  // otherwise (ties: one channel's own keys, say) every time of the run stays.
  std::vector<double> distinct;
  std::size_t run = 0;  // first time of the current run
  for (std::size_t k = 1; k <= times.size(); ++k) {
    if (k < times.size() && times[k].t - times[k - 1].t <= close) {
      continue;
    }
    const auto begin = times.begin() + static_cast<std::ptrdiff_t>(run);
    const auto end = times.begin() + static_cast<std::ptrdiff_t>(k);
    const auto most = std::max_element(
        begin, end, [](const KeyTime& a, const KeyTime& b) { return a.keys < b.keys; });
    const bool unique =
        std::count_if(begin, end, [&](const KeyTime& t) { return t.keys == most->keys; }) == 1;
    if (unique) {
      distinct.push_back(most->t);
    } else {
      std::for_each(begin, end, [&](const KeyTime& t) { distinct.push_back(t.t); });
    }
    run = k;
  }
  return grid_through(distinct);
}

}  // namespace stillpoint
