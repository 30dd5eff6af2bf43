#pragma once
// parallel_for(count, threads, body): body(i) for every i in [0, count), on up to `threads`
// threads (0: one per hardware thread), the calling thread and the process's workers
// (kernel/worker_pool.hpp). Indices are handed out one at a time in increasing order, so
// uneven work (one long pair among short ones) still balances. Results written by index are
// independent of the thread count.
//
// The first exception thrown by a body is rethrown on the calling thread once every thread
// has stopped; indices not yet started are skipped.
//
// Why not oneTBB here: Debian ships oneTBB as a shared library only, and the stillpoint
// program is linked statically, which saves about 2 ms of loading and relocation per process
// on the project's VMs, a fifth of the 10 ms budget for a whole 500-frame take (issue 6,
// docs/benchmarks.md). The work here is a flat loop over a few dozen to a few thousand
// independent items, which a few kept threads and one atomic counter serve fully.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>

#include "kernel/worker_pool.hpp"

#ifdef __linux__
#include <sched.h>
#endif

namespace stillpoint {

// The thread count `requested` means: itself, or when 0 the number of CPUs this process may
// run on (its affinity mask, as `nproc` and `taskset` see it), at least 1.
inline std::size_t thread_count(std::size_t requested) {
  if (requested > 0) {
    return requested;
  }
#ifdef __linux__
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) {
    return static_cast<std::size_t>(std::max(1, CPU_COUNT(&set)));
  }
#endif
  return std::max<std::size_t>(1, std::thread::hardware_concurrency());
}

// The threads worth starting for `work` units when a thread must have `per_thread` of them
// to pay for its start: 1 + work / per_thread, at most thread_count(requested).
inline std::size_t thread_count(std::size_t requested, std::size_t work, std::size_t per_thread) {
  return std::min(thread_count(requested), 1 + work / per_thread);
}

// The same, when waking a worker already started (start_workers) pays from `per_woken` units
// (per_woken <= per_thread): a loop of a command that started its workers early uses them
// for less work than would pay for starting a thread.
inline std::size_t thread_count(std::size_t requested, std::size_t work, std::size_t per_thread,
                                std::size_t per_woken) {
  const std::size_t woken = std::min(started_workers(), work / per_woken);
  return std::min(thread_count(requested), 1 + std::max(work / per_thread, woken));
}

template <class Body>
void parallel_for(std::size_t count, std::size_t threads, Body&& body) {
  const std::size_t n = std::min(thread_count(threads), count);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    for (std::size_t i = next++; i < count && !failed; i = next++) {
      try {
        body(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) {
          error = std::current_exception();
        }
        failed = true;
      }
    }
  };
  if (n > 1) {
    const WorkerTask task{[](void* w) { (*static_cast<decltype(work)*>(w))(); }, &work};
    run_with_workers(n - 1, task);
  } else {
    work();
  }
  if (error) {
    std::rethrow_exception(error);
  }
}

}  // namespace stillpoint
