#pragma once
// Plain decimals read exactly and fast: the numbers of BVH motion data.
//
// A number of the form [-]digits[.digits] with a mantissa of at most 2^53 and at most 22
// fractional digits is m / 10^k with m and 10^k both exact doubles, so one IEEE division
// rounds it correctly (Clinger's fast path): the same double std::from_chars gives, bit for
// bit, at a fraction of its cost. Everything else (exponents, long mantissas, nan, inf,
// malformed text) is left to std::from_chars.

#include <cstdint>

namespace stillpoint {

// Reads a number at [p, end), which must be followed by end or a space. Returns the end of
// the number, or nullptr when it is not a plain decimal so read (v is then unchanged).
inline const char* read_plain_decimal(const char* p, const char* end, double& v) {
  static constexpr double kPow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                        1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  constexpr std::uint64_t kMaxExact = std::uint64_t{1} << 53;
  const bool negative = p != end && *p == '-';
  const char* q = negative ? p + 1 : p;
  std::uint64_t m = 0;
  const char* const first = q;
  for (; q != end && static_cast<unsigned char>(*q - '0') < 10; ++q) {
    m = 10 * m + static_cast<std::uint64_t>(*q - '0');
  }
  const auto whole = q - first;
  int fraction = 0;
  if (q != end && *q == '.') {
    const char* const point = ++q;
    for (; q != end && static_cast<unsigned char>(*q - '0') < 10; ++q) {
      m = 10 * m + static_cast<std::uint64_t>(*q - '0');
    }
    fraction = static_cast<int>(q - point);
    if (fraction == 0) {
      return nullptr;
    }
  }
  // At most 19 digits, leading zeros included, cannot overflow 64 bits; longer is left to
  // std::from_chars.
  if (whole == 0 || whole + fraction > 19 || fraction > 22 || m > kMaxExact) {
    return nullptr;
  }
  if (q != end &&
      !(*q == ' ' || *q == '\t' || *q == '\r' || *q == '\n' || *q == '\v' || *q == '\f')) {
    return nullptr;
  }
  const double magnitude = static_cast<double>(m) / kPow10[fraction];
  v = negative ? -magnitude : magnitude;
  return q;
}

}  // namespace stillpoint
