#include "kernel/ascii.hpp"

#include <string_view>

#include <gtest/gtest.h>

namespace stillpoint {
namespace {

TEST(Ascii, TrimBlankTakesTheBlanksOfBothEndsOnly) {
  const auto space = [](char c) { return c == ' ' || c == '\t'; };
  EXPECT_EQ(trim_blank(" \tmm \t", space), "mm");
  EXPECT_EQ(trim_blank("milli metres", space), "milli metres");
  EXPECT_EQ(trim_blank(" \t ", space), "");
  EXPECT_EQ(trim_blank("", space), "");
  const std::string_view padded("Box\0\0 ", 6);
  EXPECT_EQ(trim_blank(padded, [](char c) { return c == ' ' || c == '\0'; }), "Box");
  EXPECT_EQ(trim_blank(padded, space), std::string_view("Box\0\0", 5));
}

TEST(Ascii, CaseFoldsAsciiLettersOnly) {
  EXPECT_TRUE(ascii_iequals("Frame Time:", "frame time:"));
  EXPECT_FALSE(ascii_iequals("frame", "frames"));
  EXPECT_EQ(ascii_lower(std::string("MM\xC3\x89")), "mm\xC3\x89");
  EXPECT_EQ(lower_extension("dir.v2/Take.BVH"), ".bvh");
  EXPECT_EQ(lower_extension("take"), "");
}

}  // namespace
}  // namespace stillpoint
