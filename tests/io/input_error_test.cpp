#include "io/input_error.hpp"

#include <gtest/gtest.h>

#include <string>

namespace stillpoint {
namespace {

TEST(InputError, WhatIsOneLineWhateverTheNameAndMessageHold) {
  const InputError e("take\nname.bvh", 3, "expected a number, found 'a\r\nb'");
  EXPECT_STREQ(e.what(),
               "take?name.bvh:3: expected a number, found 'a?"
               "?b'");
  EXPECT_EQ(InputError("t.c3d", 0, "bad").what(), std::string("t.c3d: bad"));
}

TEST(InputError, QuotedBytesArePrintableAndShort) {
  EXPECT_EQ(quote_bytes("ROOT"), "'ROOT'");
  EXPECT_EQ(quote_bytes(std::string("a\0b\n\x7f\xff", 6)), "'a?b" + std::string(3, '?') + "'");
  EXPECT_EQ(quote_bytes(std::string(40, 'x')), "'" + std::string(32, 'x') + "...'");
}

}  // namespace
}  // namespace stillpoint
