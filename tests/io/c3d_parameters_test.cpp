// The parameter section's walk, lookup and values, on sections written byte by byte.

#include "io/c3d_parameters.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "c3d_test_file.hpp"
#include "io/input_error.hpp"

namespace stillpoint {
namespace {

// A group entry of number `number` named `name`, without a description.
void group(test::C3dBytes& b, int number, const std::string& name) {
  b.u8(static_cast<int>(name.size()));
  b.u8(-number);
  b.bytes += name;
  b.i16(3);
  b.u8(0);
}

std::string int16s(const std::vector<int>& v, int processor = 84) {
  test::C3dBytes d(processor);
  for (const int x : v) {
    d.i16(x);
  }
  return d.bytes;
}

TEST(C3dParameters, EntriesSayWhereEachPartLies) {
  test::C3dBytes b(84);
  group(b, 1, "Point");
  test::c3d_parameter(b, 1, "used", 2, {}, int16s({40000}));
  test::c3d_parameter(b, 1, "LABELS", -1, {4, 3}, std::string("  A B\t  C\0\0\0", 12));
  b.u8(0), b.u8(0);
  const std::vector<C3dParameterEntry> e =
      c3d_parameter_entries({b.bytes, C3dProcessor::intel}, 0, "p.c3d");
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].id, -1);
  EXPECT_EQ(e[0].name, "POINT");  // names in upper case
  EXPECT_EQ(e[0].start, 0u);
  EXPECT_EQ(e[0].next_at, 7u);
  EXPECT_EQ(e[0].name_length(), 5u);
  EXPECT_EQ(e[0].next, 3);
  EXPECT_EQ(e[1].start, 10u);
  EXPECT_EQ(e[1].name, "USED");
  EXPECT_EQ(e[1].type, 2);
  EXPECT_TRUE(e[1].dims.empty());
  EXPECT_EQ(e[1].data, 10u + 2 + 4 + 2 + 2);
  EXPECT_EQ(e[1].bytes, 2u);
  EXPECT_EQ(e[2].dims, (std::vector<std::size_t>{4, 3}));
  EXPECT_EQ(e[2].bytes, 12u);
  const C3dWords words{b.bytes, C3dProcessor::intel};
  // A count is read unsigned; strings trimmed of blanks and NULs at both ends.
  EXPECT_EQ(c3d_count(words, e[1]), std::optional<std::size_t>(40000));
  EXPECT_EQ(c3d_numbers(words, e[1]), std::vector<double>{40000 - 65536});
  EXPECT_EQ(c3d_strings(words, e[2]), (std::vector<std::string>{"A", "B", "C"}));
  EXPECT_EQ(c3d_count(words, e[2]), std::nullopt);
  EXPECT_TRUE(c3d_numbers(words, e[2]).empty());
}

TEST(C3dParameters, WordsFollowTheProcessor) {
  for (const int processor : {84, 85, 86}) {
    test::C3dBytes b(processor);
    b.i16(-2);
    b.f32(0.375);
    const C3dWords words{b.bytes, static_cast<C3dProcessor>(processor - 84)};
    EXPECT_EQ(words.i16(0), -2) << processor;
    EXPECT_EQ(words.u16(0), 65534) << processor;
    EXPECT_EQ(words.f32(2), 0.375) << processor;
  }
}

// What c3d_word and c3d_float write, C3dWords reads back, in each format; and the same bytes
// as the test files' writer (tests/io/c3d_test_file.hpp).
TEST(C3dParameters, WordsWrittenReadBack) {
  for (const int processor : {84, 85, 86}) {
    const C3dProcessor p = static_cast<C3dProcessor>(processor - 84);
    for (const float v : {0.0f, 1.5f, -3.25e-5f, 0.14f, 59.99f, -1e30f, 0x1p-125f}) {
      const std::string bytes = c3d_float(p, v);
      EXPECT_EQ((C3dWords{bytes, p}.f32(0)), static_cast<double>(v)) << processor << " " << v;
      test::C3dBytes expected(processor);
      expected.f32(v);
      EXPECT_EQ(bytes, expected.bytes) << processor << " " << v;
    }
    for (const int v : {0, 1, 255, 256, 32767, 40000, 65535}) {
      const std::string bytes = c3d_word(p, static_cast<std::uint16_t>(v));
      EXPECT_EQ((C3dWords{bytes, p}.u16(0)), v) << processor;
      test::C3dBytes expected(processor);
      expected.i16(v);
      EXPECT_EQ(bytes, expected.bytes) << processor << " " << v;
    }
  }
}

TEST(C3dParameters, LookUpByGroupAndNameAsTheFileLastSaysIt) {
  test::C3dBytes b(84);
  group(b, 1, "POINT");
  test::c3d_parameter(b, 1, "RATE", 2, {}, int16s({50}));
  test::c3d_parameter(b, 2, "RATE", 2, {}, int16s({60}));
  test::c3d_parameter(b, 1, "RATE", 2, {}, int16s({100}));  // of two, the last
  test::c3d_parameter(b, 3, "RATE", 2, {}, int16s({7}));    // group 3 is named nowhere
  group(b, 2, "ANALOG");
  b.u8(0), b.u8(0);
  const C3dWords words{b.bytes, C3dProcessor::intel};
  const C3dParameters params(words, 0, "p.c3d");
  ASSERT_EQ(params.entries().size(), 6u);
  ASSERT_NE(params.find("POINT", "RATE"), nullptr);
  EXPECT_EQ(c3d_count(words, *params.find("POINT", "RATE")), std::optional<std::size_t>(100));
  // A group entry after its parameters names them too.
  ASSERT_NE(params.find("ANALOG", "RATE"), nullptr);
  EXPECT_EQ(c3d_count(words, *params.find("ANALOG", "RATE")), std::optional<std::size_t>(60));
  EXPECT_EQ(params.find("POINT", "USED"), nullptr);
  EXPECT_EQ(params.find("EVENT", "RATE"), nullptr);
}

TEST(C3dParameters, CountsOfEveryType) {
  test::C3dBytes b(84);
  test::c3d_parameter(b, 1, "BYTE", 1, {}, std::string(1, '\xc8'));
  test::C3dBytes f(84);
  f.f32(70000.75);
  test::c3d_parameter(b, 1, "FLOAT", 4, {}, f.bytes);
  test::C3dBytes negative(84);
  negative.f32(-1.0);
  test::c3d_parameter(b, 1, "NEGATIVE", 4, {}, negative.bytes);
  test::c3d_parameter(b, 1, "EMPTY", 2, {0}, "");
  b.u8(0), b.u8(0);
  const C3dWords words{b.bytes, C3dProcessor::intel};
  const std::vector<C3dParameterEntry> e = c3d_parameter_entries(words, 0, "p.c3d");
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(c3d_count(words, e[0]), std::optional<std::size_t>(200));
  EXPECT_EQ(c3d_count(words, e[1]), std::optional<std::size_t>(70000));
  EXPECT_EQ(c3d_count(words, e[2]), std::nullopt);
  EXPECT_EQ(c3d_count(words, e[3]), std::nullopt);
  EXPECT_TRUE(c3d_numbers(words, e[3]).empty());
}

TEST(C3dParameters, AStringArrayWithAZeroDimensionHoldsNone) {
  test::C3dBytes b(84);
  test::c3d_parameter(b, 1, "LABELS", -1, {8, 6, 0}, "");
  b.u8(0), b.u8(0);
  const C3dWords words{b.bytes, C3dProcessor::intel};
  const std::vector<C3dParameterEntry> e = c3d_parameter_entries(words, 0, "p.c3d");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].bytes, 0u);
  EXPECT_TRUE(c3d_strings(words, e[0]).empty());
}

// Each malformed entry: the message names the byte and what was expected there.
TEST(C3dParameters, MalformedEntriesAreAnError) {
  struct Case {
    std::string what;
    std::string bytes;
    std::string message;
  };
  test::C3dBytes bad_type(84);
  test::c3d_parameter(bad_type, 1, "X", 3, {}, "abc");
  test::C3dBytes beyond(84);
  test::c3d_parameter(beyond, 1, "X", 4, {100}, "");
  // Ten dimensions of 128 make 2^70 values, which wrapped round to none in a 64-bit count.
  test::C3dBytes wrapping(84);
  test::c3d_parameter(wrapping, 1, "BIG", 1, std::vector<int>(10, 128), "");
  const std::vector<Case> cases = {
      {"no entry", std::string(1, '\x01'), "at byte 0: expected a parameter entry, found the end"},
      {"a name cut short", std::string("\x05\x01PO", 4),
       "at byte 2: expected a parameter name and offset"},
      {"a type of 3", bad_type.bytes, "a parameter type of -1, 1, 2 or 4 for 'X', found 3"},
      {"values beyond the file", beyond.bytes, "expected the data of 'X', found the end"},
      {"a count of values that wraps round", wrapping.bytes, "expected the data of 'BIG'"},
  };
  for (const Case& c : cases) {
    try {
      c3d_parameter_entries({c.bytes, C3dProcessor::intel}, 0, "bad.c3d");
      ADD_FAILURE() << c.what << ": no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "bad.c3d") << c.what;
      EXPECT_NE(e.message().find(c.message), std::string::npos) << c.what << ": " << e.message();
    }
  }
}

}  // namespace
}  // namespace stillpoint
