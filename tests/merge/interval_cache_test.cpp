#include "merge/interval_cache.hpp"

#include <gtest/gtest.h>

#include <cstddef>

namespace stillpoint {
namespace {

struct Stored {
  std::size_t s = 0;
  std::size_t e = 0;
  bool set = false;
};

TEST(IntervalCache, ARepeatedIntervalIsFoundAndNeverAnother) {
  IntervalCache<Stored> cache;
  std::size_t found = 0, made = 0;
  // Far more intervals than slots, each asked twice in a row and then again later: an
  // entry found is always the interval's own, whatever replaced what in between.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t s = 0; s < 300; ++s) {
      for (std::size_t e = s + 1; e < s + 40; e += 3) {
        for (int again = 0; again < 2; ++again) {
          auto [v, fresh] = cache.find_or_insert(s, e);
          if (fresh) {
            EXPECT_FALSE(v.set);  // value-initialised
            v = {s, e, true};
            ++made;
          } else {
            ASSERT_TRUE(v.set);
            EXPECT_EQ(v.s, s);
            EXPECT_EQ(v.e, e);
            ++found;
          }
          if (again == 1) {
            EXPECT_FALSE(fresh);  // just made: still there
          }
        }
      }
    }
  }
  EXPECT_GE(found, made);
  // The table is smaller than the 3 900 intervals: some of the second pass were made again.
  EXPECT_GT(made, 3900u);
}

TEST(IntervalCache, IntervalsThatDifferOnlyInOneEndAreDistinct) {
  IntervalCache<Stored> cache;
  cache.find_or_insert(5, 9).first = {5, 9, true};
  auto [other, fresh] = cache.find_or_insert(5, 10);
  EXPECT_TRUE(fresh);
  other = {5, 10, true};
  auto [again, fresh_again] = cache.find_or_insert(5, 10);
  EXPECT_FALSE(fresh_again);
  EXPECT_EQ(again.e, 10u);
}

}  // namespace
}  // namespace stillpoint
