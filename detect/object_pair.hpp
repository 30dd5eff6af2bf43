#pragma once
// Which (object, reference) pairs to examine.

#include <cstddef>
#include <optional>
#include <vector>

#include "kernel/detection_settings.hpp"
#include "kernel/take.hpp"

namespace stillpoint {

// The most pairs one detection examines: --references all on 1 414 objects, or 1 000 objects
// against 1 000 props.
constexpr std::size_t kMaxPairs = 1'000'000;

struct ObjectPair {
  std::size_t object = 0;                // index into Take::objects
  std::optional<std::size_t> reference;  // nullopt: the world
};

// The pairs selected by settings.objects and settings.references, in a fixed order: by object,
// then world before objects, then by reference index. Default references: the world and every
// prop. "all": the world and every other object, each unordered pair of objects once (the
// object is the later one in take order, so a child is examined against its parent). An
// object is never its own reference. Throws std::invalid_argument for an unknown name (in
// objects, references or zone_radii), and
// std::length_error naming the take's first file for more than kMaxPairs pairs (a file of
// thousands of one-joint ROOTs, each a prop: every object against every prop), before
// allocating any.
std::vector<ObjectPair> select_pairs(const Take& take, const DetectionSettings& settings);

}  // namespace stillpoint
