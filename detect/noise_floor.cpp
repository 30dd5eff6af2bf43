#include "detect/noise_floor.hpp"

#include <algorithm>
#include <cmath>

#include "kernel/order_statistics.hpp"

namespace stillpoint {

namespace {

// The largest squared second difference of the zone's points at frame j, 0 < j < n - 1.
double second_difference(const std::vector<RigidTransform>& poses, const Zone& zone,
                         std::size_t j) {
  // The second difference of a point q is (R+ - 2R + R-) q + (t+ - 2t + t-).
  const Eigen::Matrix3d r = poses[j + 1].rotation - 2.0 * poses[j].rotation + poses[j - 1].rotation;
  const Eigen::Vector3d t =
      poses[j + 1].translation - 2.0 * poses[j].translation + poses[j - 1].translation;
  double worst = 0.0;
  for (const Eigen::Vector3d& q : zone.points) {
    worst = std::max(worst, (r * q + t).squaredNorm());
  }
  return worst;
}

constexpr double kJitterFactor = 2.5;

// The percentile of the squared second differences: the value of rank size / 4.
double quarter_rank(std::vector<double>& second) {
  return nth_smallest(second, second.size() / 4);
}

}  // namespace

double jitter_floor(const std::vector<RigidTransform>& poses, const Zone& zone) {
  // With a zero step only exactly still frames count as quiet, and a quarter of them gives
  // a floor of zero: the percentile itself.
  return noise_adapted_step(poses, zone, 0.0);
}

double noise_adapted_step(const std::vector<RigidTransform>& poses, const Zone& zone, double step) {
  if (poses.size() < 3) {
    return std::max(step, 0.0);
  }
  // A value at most `quiet` gives a floor below step, for certain: 2.5 sqrt(quiet) is
  // step (1 - 5e-13), far beyond the rounding of the square, the root and the product.
  const double quiet = (step / kJitterFactor) * (step / kJitterFactor) * (1.0 - 1e-12);
  const std::size_t rank = (poses.size() - 2) / 4;
  std::size_t quiet_frames = 0;
  std::vector<double> second;
  second.reserve(poses.size() - 2);
  for (std::size_t j = 1; j + 1 < poses.size(); ++j) {
    second.push_back(second_difference(poses, zone, j));
    // rank + 1 values at most `quiet`: the value of that rank is too.
    if (second.back() <= quiet && ++quiet_frames > rank) {
      return step;
    }
  }
  return std::max(step, kJitterFactor * std::sqrt(quarter_rank(second)));
}

}  // namespace stillpoint
