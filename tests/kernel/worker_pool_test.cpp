#include "kernel/worker_pool.hpp"

#include <gtest/gtest.h>

#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "kernel/parallel_for.hpp"

namespace stillpoint {
namespace {

TEST(WorkerPool, NoHelpersRunsTheTaskOnTheCaller) {
  struct Context {
    std::thread::id id;
  } context;
  run_with_workers(
      0, {[](void* c) { static_cast<Context*>(c)->id = std::this_thread::get_id(); }, &context});
  EXPECT_EQ(context.id, std::this_thread::get_id());
}

TEST(WorkerPool, AllIdleWorkersAskedForAreEngagedOnce) {
  // No task is running, so every worker is idle: the caller and three of them.
  start_workers(3);
  struct Context {
    std::mutex mutex;
    std::vector<std::thread::id> ids;
  } context;
  run_with_workers(3, {[](void* c) {
                         auto* ctx = static_cast<Context*>(c);
                         const std::lock_guard<std::mutex> lock(ctx->mutex);
                         ctx->ids.push_back(std::this_thread::get_id());
                       },
                       &context});
  EXPECT_EQ(context.ids.size(), 4u);
  EXPECT_EQ(std::set<std::thread::id>(context.ids.begin(), context.ids.end()).size(), 4u);
}

// Stopped workers leave, and the next task has new ones: the same number of threads take
// part, none of them a stopped worker still running a task.
TEST(WorkerPool, AfterStopTasksStartNewWorkers) {
  struct Context {
    std::mutex mutex;
    std::vector<std::thread::id> ids;
  };
  const auto run = [](Context& context) {
    run_with_workers(2, {[](void* c) {
                           auto* ctx = static_cast<Context*>(c);
                           const std::lock_guard<std::mutex> lock(ctx->mutex);
                           ctx->ids.push_back(std::this_thread::get_id());
                         },
                         &context});
  };
  start_workers(2);
  Context before;
  run(before);
  stop_workers();
  stop_workers();  // nothing left to stop
  Context after;
  run(after);
  EXPECT_EQ(std::set<std::thread::id>(before.ids.begin(), before.ids.end()).size(), 3u);
  EXPECT_EQ(std::set<std::thread::id>(after.ids.begin(), after.ids.end()).size(), 3u);
  EXPECT_EQ(after.ids.size(), 3u);
}

// Workers already started are worth waking for less work than a thread is worth starting.
TEST(WorkerPool, StartedWorkersAreWokenForLessWork) {
  stop_workers();
  EXPECT_EQ(started_workers(), 0u);
  EXPECT_EQ(thread_count(4, 500, 1000, 100), 1u);  // none started: 1 + 500 / 1000
  EXPECT_EQ(thread_count(4, 2500, 1000, 100), 3u);
  start_workers(2);
  EXPECT_EQ(started_workers(), 2u);
  EXPECT_EQ(thread_count(4, 500, 1000, 100), 3u);   // the two woken
  EXPECT_EQ(thread_count(4, 150, 1000, 100), 2u);   // one worth waking
  EXPECT_EQ(thread_count(4, 50, 1000, 100), 1u);    // none
  EXPECT_EQ(thread_count(4, 3500, 1000, 100), 4u);  // and one more started
  EXPECT_EQ(thread_count(2, 3500, 1000, 100), 2u);  // never more than asked for
  stop_workers();
  EXPECT_EQ(started_workers(), 0u);
}

}  // namespace
}  // namespace stillpoint
