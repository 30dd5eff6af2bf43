#pragma once
// The whole detection of a take: pairs, elementary constraints, temporal merge.

#include <cstddef>
#include <optional>
#include <vector>

#include "kernel/constraint.hpp"
#include "kernel/detection_settings.hpp"
#include "kernel/take.hpp"
#include "merge/reduction.hpp"

namespace stillpoint {

// A pair whose per-step tolerance its own jitter raised above the speed tolerance
// (DetectionSettings::adapt_to_noise, detect/noise_floor.hpp).
struct RaisedStep {
  std::size_t object = 0;
  std::optional<std::size_t> reference;  // nullopt: the world
  double step = 0.0;                     // the per-step tolerance used, file units per step
};

struct Detection {
  std::vector<Constraint> constraints;  // by object, then world before objects, then start
  std::size_t pairs = 0;                // (object, reference) pairs examined
  std::size_t elementary = 0;           // elementary constraints found over all steps
  // Constraints between two objects left out because both objects are still against the
  // world over their frames (merge/world_implication.hpp).
  std::size_t implied_through_world = 0;
  // Constraints between two segments of one hierarchy left out because they follow from
  // constraints against a segment between them (merge/skeleton_implication.hpp).
  std::size_t implied_along_skeleton = 0;
  // Per object: 1 for a prop examined against some object that is no prop (either way
  // round), which could have held it.
  std::vector<char> prop_examined_with_holder;
  // The objects examined against the world, in take order.
  std::vector<std::size_t> examined_against_world;
  PairTolerances tolerances;  // the settings in the take's unit and frame rate
  // The pairs whose per-step tolerance was raised above tolerances.step, in pair order (by
  // object, then reference, the world first); empty without noise adaptation.
  std::vector<RaisedStep> raised_steps;
};

// The tolerances of `settings` for `take`: speeds times the frame time, lengths divided by
// metres per unit.
PairTolerances pair_tolerances(const Take& take, const DetectionSettings& settings);

// Runs detection on every selected pair, in parallel over pairs on `threads` threads (0: one
// per hardware thread; kernel/parallel_for.hpp); the result does not depend on the number of
// threads. settings must be valid; throws std::invalid_argument for unknown object names.
Detection detect_constraints(const Take& take, const DetectionSettings& settings,
                             std::size_t threads = 0);

}  // namespace stillpoint
