#include "kernel/unit.hpp"

#include <gtest/gtest.h>

namespace stillpoint {
namespace {

TEST(Unit, MetresPerUnit) {
  EXPECT_DOUBLE_EQ(metres_per_unit(Unit::m), 1.0);
  EXPECT_DOUBLE_EQ(metres_per_unit(Unit::dm), 0.1);
  EXPECT_DOUBLE_EQ(metres_per_unit(Unit::cm), 0.01);
  EXPECT_DOUBLE_EQ(metres_per_unit(Unit::mm), 0.001);
  EXPECT_DOUBLE_EQ(metres_per_unit(Unit::in), 0.0254);
  // CMU conversions: 1 unit = 1/0.45 inch.
  EXPECT_NEAR(metres_per_unit(Unit::cmu), 0.0564444444, 1e-9);
}

TEST(Unit, FromMetresPerUnit) {
  for (const Unit u : {Unit::m, Unit::dm, Unit::cm, Unit::mm, Unit::in, Unit::cmu}) {
    EXPECT_EQ(unit_of_metres(metres_per_unit(u)), u);
  }
  EXPECT_EQ(unit_of_metres(0.01 * static_cast<double>(2.54f)), Unit::in);  // a float factor
  EXPECT_FALSE(unit_of_metres(0.03));
  EXPECT_FALSE(unit_of_metres(0.0));
}

TEST(Unit, NamesRoundTrip) {
  for (Unit u : {Unit::m, Unit::dm, Unit::cm, Unit::mm, Unit::in, Unit::cmu}) {
    EXPECT_EQ(parse_unit(unit_name(u)), u);
  }
  EXPECT_FALSE(parse_unit("furlong"));
  EXPECT_FALSE(parse_unit(""));
  EXPECT_EQ(unit_choices(), "m|dm|cm|mm|in|cmu");
}

// Files name their unit in other spellings than the command line's.
TEST(Unit, DeclaredNamesInOtherSpellings) {
  EXPECT_EQ(parse_declared_unit("mm"), Unit::mm);
  EXPECT_EQ(parse_declared_unit(" MM "), Unit::mm);
  EXPECT_EQ(parse_declared_unit("Millimeters"), Unit::mm);
  EXPECT_EQ(parse_declared_unit("millimetre"), Unit::mm);
  EXPECT_EQ(parse_declared_unit("meters"), Unit::m);
  EXPECT_EQ(parse_declared_unit("Metre"), Unit::m);
  EXPECT_EQ(parse_declared_unit("centimeters"), Unit::cm);
  EXPECT_EQ(parse_declared_unit("decimetres"), Unit::dm);
  EXPECT_EQ(parse_declared_unit("inches"), Unit::in);
  EXPECT_EQ(parse_declared_unit("inch"), Unit::in);
  EXPECT_FALSE(parse_declared_unit("furlong"));
  EXPECT_FALSE(parse_declared_unit("metres per second"));
  EXPECT_FALSE(parse_declared_unit(""));
}

}  // namespace
}  // namespace stillpoint
