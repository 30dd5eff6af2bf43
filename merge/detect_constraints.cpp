#include "merge/detect_constraints.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "detect/elementary_constraint.hpp"
#include "detect/noise_floor.hpp"
#include "detect/object_pair.hpp"
#include "detect/relative_motion.hpp"
#include "detect/zone.hpp"
#include "kernel/parallel_for.hpp"
#include "merge/skeleton_implication.hpp"
#include "merge/world_implication.hpp"

namespace stillpoint {

namespace {

// Per frame, 1 where the pose of the pair's object or of its reference was filled in, not
// measured (Object::filled); empty when both were measured on every frame.
std::vector<char> unmeasured_frames(const Take& take, const ObjectPair& pair) {
  const Object& object = take.objects[pair.object];
  const Object* reference = pair.reference ? &take.objects[*pair.reference] : nullptr;
  if (object.filled_frames() == 0 && (reference == nullptr || reference->filled_frames() == 0)) {
    return {};
  }
  std::vector<char> out(take.frames, 0);
  for (std::size_t f = 0; f < take.frames; ++f) {
    out[f] = filled_at(take, pair.object, pair.reference, f) ? 1 : 0;
  }
  return out;
}

// `elementary` without the steps from or to a frame of `unmeasured`.
std::vector<ElementaryConstraint> measured_steps(std::vector<ElementaryConstraint> elementary,
                                                 const std::vector<char>& unmeasured) {
  const auto touches_gap = [&](const ElementaryConstraint& e) {
    return unmeasured[e.step] != 0 || unmeasured[e.step + 1] != 0;
  };
  elementary.erase(std::remove_if(elementary.begin(), elementary.end(), touches_gap),
                   elementary.end());
  return elementary;
}

}  // namespace

PairTolerances pair_tolerances(const Take& take, const DetectionSettings& settings) {
  PairTolerances t;
  // Saturated: a duration longer than any take is as many frames as can be counted.
  const double min_frames = std::ceil(settings.min_duration * take.fps - 1e-9);
  t.min_frames = min_frames < 0x1p63 ? static_cast<std::size_t>(std::max(0.0, min_frames))
                                     : std::numeric_limits<std::size_t>::max();
  t.step = settings.speed_tolerance / take.fps / take.metres_per_unit;
  t.drift = settings.drift_tolerance / take.metres_per_unit;
  t.creep = settings.creep_speed / take.fps / take.metres_per_unit;
  t.trim_floor = 1e-7 / take.metres_per_unit;  // 0.1 micrometre: rounding, not motion
  t.both_directions = settings.both_directions;
  return t;
}

Detection detect_constraints(const Take& take, const DetectionSettings& settings,
                             std::size_t threads) {
  Detection d;
  d.tolerances = pair_tolerances(take, settings);
  const std::vector<ObjectPair> pairs = select_pairs(take, settings);
  d.pairs = pairs.size();
  d.prop_examined_with_holder.assign(take.objects.size(), 0);
  for (const ObjectPair& p : pairs) {
    if (!p.reference) {
      d.examined_against_world.push_back(p.object);
    }
    if (p.reference && take.objects[p.object].prop != take.objects[*p.reference].prop) {
      d.prop_examined_with_holder[take.objects[p.object].prop ? p.object : *p.reference] = 1;
    }
  }
  std::sort(d.examined_against_world.begin(), d.examined_against_world.end());
  d.examined_against_world.erase(
      std::unique(d.examined_against_world.begin(), d.examined_against_world.end()),
      d.examined_against_world.end());
  std::vector<std::vector<Constraint>> per_pair(pairs.size());
  std::vector<std::size_t> elementary_count(pairs.size(), 0);
  std::vector<double> pair_step(pairs.size(), 0.0);
  // A thread for every 1 000 pair-frames: with the workers started while the files are read
  // and their heaps in huge pages, a second thread pays from a few hundred frames on (the
  // 500-frame walk, 15 500 pair-frames: docs/benchmarks.md).
  constexpr std::size_t kPairFramesPerThread = 1000;
  const std::size_t workers =
      thread_count(threads, pairs.size() * take.frames, kPairFramesPerThread);
  parallel_for(pairs.size(), workers, [&](std::size_t k) {
    const ObjectPair& pair = pairs[k];
    // Against the world the relative poses are the object's own: no copy.
    const std::vector<RigidTransform> relative =
        pair.reference ? relative_poses(take, pair) : std::vector<RigidTransform>{};
    const std::vector<RigidTransform>& poses =
        pair.reference ? relative : take.objects[pair.object].world;
    const Zone zone = zone_of(take, pair.object, settings);
    // The per-step tolerance is never below the pair's own jitter (noise_floor.hpp), so
    // white noise at a high frame rate does not break a constraint into pieces.
    const double step = settings.adapt_to_noise ? noise_adapted_step(poses, zone, d.tolerances.step)
                                                : d.tolerances.step;
    pair_step[k] = step;
    const std::vector<char> unmeasured =
        settings.split_at_gaps ? unmeasured_frames(take, pair) : std::vector<char>{};
    std::vector<ElementaryConstraint> elementary = elementary_constraints(poses, zone, step);
    if (!unmeasured.empty()) {
      elementary = measured_steps(std::move(elementary), unmeasured);
    }
    elementary_count[k] = elementary.size();
    per_pair[k] = reduce_pair(poses, zone, elementary, d.tolerances, unmeasured);
    for (Constraint& c : per_pair[k]) {
      c.object = pair.object;
      c.reference = pair.reference;
    }
  });
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    d.elementary += elementary_count[k];
    d.constraints.insert(d.constraints.end(), per_pair[k].begin(), per_pair[k].end());
    if (pair_step[k] > d.tolerances.step) {
      d.raised_steps.push_back({pairs[k].object, pairs[k].reference, pair_step[k]});
    }
  }
  // The minimal set across pairs: drop constraints between objects that follow from both
  // being still against the world (a foot planted beside a box at rest). Only pairs of
  // objects can hold such constraints.
  if (settings.keep_implied ||
      std::none_of(pairs.begin(), pairs.end(), [](const ObjectPair& p) { return p.reference; })) {
    return d;
  }
  std::vector<double> half_length(take.objects.size(), 0.0);
  for (std::size_t o = 0; o < take.objects.size(); ++o) {
    half_length[o] = zone_of(take, o, settings).extent();
  }
  const std::size_t found = d.constraints.size();
  d.constraints = without_implied_through_world(d.constraints, half_length, d.tolerances.drift);
  d.implied_through_world = found - d.constraints.size();
  std::vector<SkeletonObject> skeleton(take.objects.size());
  for (std::size_t o = 0; o < take.objects.size(); ++o) {
    skeleton[o] = {take.objects[o].parent, take.objects[o].prop, half_length[o]};
  }
  const std::size_t not_through_world = d.constraints.size();
  d.constraints = without_implied_along_skeleton(d.constraints, skeleton, d.tolerances.drift);
  d.implied_along_skeleton = not_through_world - d.constraints.size();
  return d;
}

}  // namespace stillpoint
