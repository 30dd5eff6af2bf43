#pragma once
// Order statistics of samples by partial sorting (std::nth_element): linear time, and the
// value found does not depend on the order of the samples.

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <vector>

namespace stillpoint {

// The k-th smallest value of v, 0-based; reorders v. k < v.size().
inline double nth_smallest(std::vector<double>& v, std::size_t k) {
  assert(k < v.size());
  const auto at = v.begin() + static_cast<std::ptrdiff_t>(k);
  std::nth_element(v.begin(), at, v.end());
  return *at;
}

// The upper median of v: its (size / 2)-th smallest value. v is not empty.
inline double median(std::vector<double> v) {
  return nth_smallest(v, v.size() / 2);
}

}  // namespace stillpoint
