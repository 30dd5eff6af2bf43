#pragma once
// Guessing a take's length unit from the size of its skeletons.

#include <cstddef>
#include <string>
#include <vector>

#include "kernel/take.hpp"
#include "kernel/unit.hpp"

namespace stillpoint {

struct UnitGuess {
  Unit unit = Unit::m;
  std::string reason;     // one sentence: what was measured and what it was compared with
  bool measured = false;  // false: no skeleton or no extent to measure, metres assumed
  double size = 0.0;      // when measured: the skeleton's measure, file units
  double expected = 0.0;  // when measured: what it is expected to measure, metres
  // When measured: how many times too large or too small the skeleton is in `u` (1: exactly
  // the expected size).
  double misfit(Unit u) const;
};

// Measures the largest skeleton of the take (the root hierarchy with the most joints): the
// median, over up to 64 evenly spaced frames, of the largest side of the bounding box of its
// joint positions, the root excluded (some rigs keep a root on the ground that does not
// travel with the body). A full body (joint names with foot, ankle, toe, knee, leg or thigh, or no
// recognisable names) is expected to measure about 1.45 m; a hand alone (wrist, finger,
// thumb...) about 0.18 m. The unit whose metres-per-unit brings the measure closest to that
// size, on a log scale, wins. A take with only props, or with no extent, guesses metres.
// With `files` not empty, only the objects of those files (Object::file) count.
UnitGuess guess_unit(const Take& take, const std::vector<std::size_t>& files = {});

}  // namespace stillpoint
