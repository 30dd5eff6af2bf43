#include "kernel/order_statistics.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace stillpoint {
namespace {

TEST(OrderStatistics, NthSmallestAndUpperMedianWhateverTheOrder) {
  std::vector<double> v{5.0, -1.0, 3.0, 3.0, 9.0, 0.5};
  EXPECT_EQ(nth_smallest(v, 0), -1.0);
  EXPECT_EQ(nth_smallest(v, 2), 3.0);
  EXPECT_EQ(nth_smallest(v, 5), 9.0);
  EXPECT_EQ(median({5.0, -1.0, 3.0, 3.0, 9.0, 0.5}), 3.0);  // upper of an even count
  EXPECT_EQ(median({9.0, 0.5, 5.0, 3.0, -1.0, 3.0}), 3.0);
  EXPECT_EQ(median({2.0, 1.0, 4.0}), 2.0);
  EXPECT_EQ(median({7.0}), 7.0);
}

}  // namespace
}  // namespace stillpoint
