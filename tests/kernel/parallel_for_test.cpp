#include "kernel/parallel_for.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace stillpoint {
namespace {

// Runs parallel_for over `count` indices on `threads` threads: how often each index ran,
// and the distinct threads that ran any.
struct Coverage {
  std::vector<int> runs;
  std::size_t threads_used = 0;
};

Coverage cover(std::size_t count, std::size_t threads) {
  Coverage c;
  std::vector<std::atomic<int>> runs(count);
  std::vector<std::thread::id> by(count);
  parallel_for(count, threads, [&](std::size_t i) {
    ++runs[i];
    by[i] = std::this_thread::get_id();
    // Enough work per index that a second thread gets some when there is one.
    volatile double x = 0.0;
    for (int k = 0; k < 20000; ++k) {
      x = x + 1.0;
    }
  });
  for (const auto& r : runs) {
    c.runs.push_back(r.load());
  }
  c.threads_used = std::set<std::thread::id>(by.begin(), by.end()).size();
  return c;
}

TEST(ParallelFor, EveryIndexRunsExactlyOnceForAnyThreadCount) {
  for (const std::size_t threads : {1u, 2u, 3u, 8u, 33u}) {
    for (const std::size_t count : {0u, 1u, 2u, 7u, 100u}) {
      const Coverage c = cover(count, threads);
      EXPECT_EQ(c.runs, std::vector<int>(count, 1)) << threads << " threads, " << count;
      EXPECT_LE(c.threads_used, std::max<std::size_t>(1, std::min(threads, count)));
    }
  }
}

TEST(ParallelFor, OneThreadMeansTheCallingThreadOnly) {
  const auto caller = std::this_thread::get_id();
  parallel_for(50, 1, [&](std::size_t) { EXPECT_EQ(std::this_thread::get_id(), caller); });
}

TEST(ParallelFor, ResultsByIndexDoNotDependOnTheThreadCount) {
  const auto squares = [](std::size_t threads) {
    std::vector<double> out(1000);
    parallel_for(out.size(), threads, [&](std::size_t i) { out[i] = 0.5 * i * i; });
    return out;
  };
  const std::vector<double> one = squares(1);
  for (const std::size_t threads : {2u, 4u, 16u}) {
    EXPECT_EQ(squares(threads), one);
  }
}

TEST(ParallelFor, AnExceptionReachesTheCallerAndThePoolStillWorks) {
  std::atomic<int> ran{0};
  EXPECT_THROW(parallel_for(200, 4,
                            [&](std::size_t i) {
                              ++ran;
                              if (i == 3) {
                                throw std::runtime_error("three");
                              }
                            }),
               std::runtime_error);
  EXPECT_GE(ran.load(), 1);
  EXPECT_LE(ran.load(), 200);
  // Indices not yet started are skipped, and the next loop runs in full.
  EXPECT_EQ(cover(64, 4).runs, std::vector<int>(64, 1));
}

TEST(ParallelFor, LoopsInsideLoopsComplete) {
  // As in `stillpoint batch`: takes side by side, each with its own parallel detection.
  std::vector<std::vector<int>> inner(12, std::vector<int>(40, 0));
  parallel_for(inner.size(), 4, [&](std::size_t i) {
    parallel_for(inner[i].size(), 4, [&](std::size_t k) { inner[i][k] += static_cast<int>(k); });
  });
  for (const auto& row : inner) {
    for (std::size_t k = 0; k < row.size(); ++k) {
      EXPECT_EQ(row[k], static_cast<int>(k));
    }
  }
}

TEST(ParallelFor, ALoopInsideALoopGetsItsThreadsToo) {
  // Each inner loop's two indices wait for each other: they finish only if they run on two
  // threads at once, while the outer loop holds workers of its own.
  std::atomic<int> met{0};
  parallel_for(3, 3, [&](std::size_t) {
    std::atomic<int> arrived{0};
    parallel_for(2, 2, [&](std::size_t) {
      ++arrived;
      const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (arrived.load() < 2 && std::chrono::steady_clock::now() < give_up) {
        std::this_thread::yield();
      }
      met += arrived.load() == 2;
    });
  });
  EXPECT_EQ(met.load(), 6);
}

TEST(ParallelFor, CallersOnSeveralThreadsShareThePool) {
  std::vector<std::thread> callers;
  std::vector<std::vector<int>> seen(6);
  for (std::size_t t = 0; t < seen.size(); ++t) {
    callers.emplace_back([&seen, t] {
      for (int round = 0; round < 20; ++round) {
        std::vector<std::atomic<int>> runs(30);
        parallel_for(runs.size(), 3, [&](std::size_t i) { ++runs[i]; });
        for (const auto& r : runs) {
          seen[t].push_back(r.load());
        }
      }
    });
  }
  for (std::thread& c : callers) {
    c.join();
  }
  for (const auto& s : seen) {
    EXPECT_EQ(s, std::vector<int>(600, 1));
  }
}

}  // namespace
}  // namespace stillpoint
