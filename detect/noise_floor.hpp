#pragma once
// An estimate of the frame-to-frame jitter of a pair's relative motion.

#include <vector>

#include "detect/zone.hpp"
#include "kernel/rigid_transform.hpp"

namespace stillpoint {

// 2.5 times the 25th percentile, over frames, of the largest second difference
// |p(j+1) - 2 p(j) + p(j-1)| of the zone's points in reference coordinates (file units).
// For white noise of deviation s per axis, a step moves a still point more than this on about
// one step in a thousand, while smooth motion sampled fast enough contributes almost nothing.
// Zero for fewer than three frames.
double jitter_floor(const std::vector<RigidTransform>& poses, const Zone& zone);

// The per-step tolerance adapted to the pair's jitter, max(step, jitter_floor(poses, zone))
// exactly (file units), without the percentile once a quarter of the frames are quiet enough
// to show that it is `step` (most pairs at the default tolerances).
double noise_adapted_step(const std::vector<RigidTransform>& poses, const Zone& zone, double step);

}  // namespace stillpoint
