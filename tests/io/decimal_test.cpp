#include "io/decimal.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>

namespace stillpoint {
namespace {

std::uint64_t bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// std::from_chars is the reference: correctly rounded for every input.
double reference(const std::string& s) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  EXPECT_EQ(ec, std::errc()) << s;
  EXPECT_EQ(ptr, s.data() + s.size()) << s;
  return v;
}

void expect_same_bits(const std::string& s) {
  double v = 12345.0;
  const char* end = read_plain_decimal(s.data(), s.data() + s.size(), v);
  ASSERT_EQ(end, s.data() + s.size()) << s;
  EXPECT_EQ(bits(v), bits(reference(s))) << s;
}

void expect_declined(const std::string& s) {
  double v = 12345.0;
  EXPECT_EQ(read_plain_decimal(s.data(), s.data() + s.size(), v), nullptr) << s;
  EXPECT_EQ(v, 12345.0) << s;
}

TEST(Decimal, EdgeCasesMatchFromChars) {
  for (const char* s :
       {"0", "-0", "0.0", "-0.000000", "1", "-1", "10", "0.1", "0.2", "0.3", "123.456",
        "-98.7654321", "9007199254740992", "0.9007199254740992", "00000000000000001.5",
        "900719925474099.2", "-179.999999", "359.9999999999999"}) {
    expect_same_bits(s);
  }
}

TEST(Decimal, RandomDecimalsMatchFromCharsBitForBit) {
  std::mt19937_64 rng(20261213);
  for (int i = 0; i < 200000; ++i) {
    const int int_digits = 1 + static_cast<int>(rng() % 10);
    const int frac_digits = static_cast<int>(rng() % 13);
    std::string s = rng() % 2 ? "-" : "";
    for (int k = 0; k < int_digits; ++k) {
      s += static_cast<char>('0' + rng() % 10);
    }
    if (frac_digits > 0) {
      s += '.';
      for (int k = 0; k < frac_digits; ++k) {
        s += static_cast<char>('0' + rng() % 10);
      }
    }
    double v = 0.0;
    const char* end = read_plain_decimal(s.data(), s.data() + s.size(), v);
    if (end == nullptr) {
      continue;  // over 2^53: from_chars reads it
    }
    ASSERT_EQ(end, s.data() + s.size()) << s;
    ASSERT_EQ(bits(v), bits(reference(s))) << s;
  }
}

TEST(Decimal, StopsAtASpace) {
  const std::string s = "-12.5\t7";
  double v = 0.0;
  const char* end = read_plain_decimal(s.data(), s.data() + s.size(), v);
  EXPECT_EQ(end, s.data() + 5);
  EXPECT_EQ(v, -12.5);
}

TEST(Decimal, LeavesEverythingElseToFromChars) {
  for (const char* s :
       {"", "-", ".5", "5.", "1e3", "1.5E-2", "nan", "inf", "-inf", "0x10", "12a", "1.2.3", "--1",
        "+1", "9007199254740993", "12345678901234567890", "1.00000000000000000000001", "1,5",
        "0000000000000000000000001.5"}) {  // over 19 digits, leading zeros included
    expect_declined(s);
  }
}

}  // namespace
}  // namespace stillpoint
