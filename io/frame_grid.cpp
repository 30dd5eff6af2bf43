#include "io/frame_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>

namespace stillpoint {
namespace {

struct KeyTime {
  double t;          // seconds
  std::size_t keys;  // how many keys give it
};

// The grid through `distinct` (sorted), as frame_grid describes it, of frames_after_first + 1
// frames when given, else of the span over the smallest spacing, rounded.
std::vector<double> grid_through(const std::vector<double>& distinct,
                                 std::optional<std::size_t> frames_after_first = std::nullopt) {
  if (distinct.size() < 2) {
    return {};
  }
  double dt = INFINITY;
  for (std::size_t k = 1; k < distinct.size(); ++k) {
    dt = std::min(dt, distinct[k] - distinct[k - 1]);
  }
  const double first = distinct.front();
  const double span = (distinct.back() - first) / dt;
  if (!(span <= std::max(64.0 * static_cast<double>(distinct.size()), 100000.0))) {
    return {};
  }
  const auto last =
      frames_after_first ? *frames_after_first : static_cast<std::size_t>(std::llround(span));
  dt = (distinct.back() - first) / static_cast<double>(last);  // the grid, fitted end to end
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
  std::vector<double> grid = grid_through(distinct);
  if (grid.empty() && distinct.size() >= 2) {
    // Over thousands of frames the smallest spacing, shortened by the rounding of float32
    // times (1.2e-7 of the time: 4e-6 s at 33 s, 5e-4 of a 120 fps frame), can miscount
    // the frames by one: count them gap by gap instead.
    double dt = INFINITY;
    for (std::size_t k = 1; k < distinct.size(); ++k) {
      dt = std::min(dt, distinct[k] - distinct[k - 1]);
    }
    double frames = 0.0;
    for (std::size_t k = 1; k < distinct.size(); ++k) {
      frames += std::round((distinct[k] - distinct[k - 1]) / dt);
    }
    if (frames >= 1.0 &&
        frames <= std::max(64.0 * static_cast<double>(distinct.size()), 100000.0)) {
      grid = grid_through(distinct, static_cast<std::size_t>(frames));
    }
  }
  return grid;
}

}  // namespace stillpoint
