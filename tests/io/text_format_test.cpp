#include "io/text_format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

namespace stillpoint {
namespace {

std::string printf_double(double v, char conversion, int precision, int width, Align align) {
  const std::string spec =
      std::string("%") + (align == Align::left ? "-" : "") + "*.*" + conversion;
  char buf[512];
  std::snprintf(buf, sizeof buf, spec.c_str(), width, precision, v);
  return buf;
}

std::string formatted(double v, char conversion, int precision, int width, Align align) {
  std::string s;
  append_double(s, v, conversion == 'f' ? std::chars_format::fixed : std::chars_format::general,
                precision, width, align);
  return s;
}

void expect_as_printf(double v) {
  for (const char conversion : {'f', 'g'}) {
    for (const int precision : {0, 2, 3, 4, 6}) {
      for (const Align align : {Align::right, Align::left}) {
        EXPECT_EQ(formatted(v, conversion, precision, 8, align),
                  printf_double(v, conversion, precision, 8, align))
            << v << " " << conversion << precision;
      }
    }
  }
}

TEST(TextFormat, DoublesAsPrintf) {
  // Ties in the exact binary value, signed zeros, carries into a new digit, huge and tiny.
  for (const double v :
       {0.0, -0.0, 0.125, -0.125, 0.375, 2.5, 3.5, 0.0005, 0.0015, 9.9995, 99.9995, -0.0004, 1e-300,
        1e300, 123456789.0, 5e-324, std::numeric_limits<double>::max(), 0.1, 1.0 / 3.0}) {
    expect_as_printf(v);
  }
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    expect_as_printf(std::ldexp(mantissa(rng), static_cast<int>(rng() % 40) - 20));
  }
}

TEST(TextFormat, SizesAndPadding) {
  std::string s;
  append_size(s, 42, 6);
  append_size(s, 7, 4, Align::left);
  append_size(s, 1234567, 3);
  append_padded(s, "line", 6, Align::left);
  append_padded(s, "longer than", 4, Align::right);
  char expected[128];
  std::snprintf(expected, sizeof expected, "%6zu%-4zu%3zu%-6s%4s", std::size_t{42}, std::size_t{7},
                std::size_t{1234567}, "line", "longer than");
  EXPECT_EQ(s, expected);
}

}  // namespace
}  // namespace stillpoint
