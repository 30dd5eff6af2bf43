#pragma once
// IntervalCache<Value>: values by frame interval [s, e], for the fits of one pair, where a
// value is a pure function of its interval (a lost entry is recomputed to the same bits).
// Direct-mapped and of fixed size: an insertion replaces whatever shared its slot, so the
// table never grows nor rehashes and stays small enough for the CPU's caches, while the
// sweeps ask for the intervals they have just made again (the fit, then its tolerance; the
// line sweep, then the point sweep over the same starts).

#include <array>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>

namespace stillpoint {

template <class Value>
class IntervalCache {
 public:
  // 512 measured fastest of 16 to 8 192 (docs/benchmarks.md): the reuse is of intervals just
  // made, and a small table stays in the first-level caches.
  static constexpr int kSlotBits = 9;
  static constexpr std::size_t kSlots = std::size_t{1} << kSlotBits;

  // The value for [s, e] and whether it was just made (value-initialised). The reference
  // stays valid until the next insertion.
  std::pair<Value&, bool> find_or_insert(std::size_t s, std::size_t e) {
    assert(s <= e);
    if (!keys_) {
      keys_ = std::make_unique<std::array<std::uint64_t, kSlots>>();
      keys_->fill(kEmpty);
      values_ = std::make_unique<Value[]>(kSlots);
    }
    const std::uint64_t key = pack(s, e);
    const std::size_t i = index(key);
    if ((*keys_)[i] == key) {
      return {values_[i], false};
    }
    (*keys_)[i] = key;
    values_[i] = Value{};
    return {values_[i], true};
  }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};

  static std::uint64_t pack(std::size_t s, std::size_t e) {
    return (static_cast<std::uint64_t>(s) << 32) ^ static_cast<std::uint64_t>(e);
  }

  static std::size_t index(std::uint64_t key) {
    // Fibonacci hashing: the high bits of key * 2^64 / phi.
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> (64 - kSlotBits));
  }

  std::unique_ptr<std::array<std::uint64_t, kSlots>> keys_;
  std::unique_ptr<Value[]> values_;
};

}  // namespace stillpoint
