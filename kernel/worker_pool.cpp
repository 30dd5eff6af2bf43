#include "kernel/worker_pool.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#ifdef __linux__
#include <pthread.h>
#include <sched.h>
#endif

namespace stillpoint {
namespace {

// Lets `t` run on every CPU the process may use but the one the calling thread is on, when
// there are others. Linux wakes a sleeping thread on its waker's CPU when it can (the
// waker's caches are warm), where it waits until the waker sleeps or is balanced away: timed
// per slice of a parallel read, a woken worker began 0.1 to 1.7 ms late or not at all, the
// caller doing the whole loop alone; kept off the caller's CPU, it began every time, 0.3 to
// 0.7 ms in (docs/benchmarks.md). The caller itself stays free to move.
void keep_off_this_cpu(std::thread& t) {
#ifdef __linux__
  cpu_set_t set;
  const int here = sched_getcpu();
  if (here >= 0 && sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 1 &&
      CPU_ISSET(here, &set)) {
    CPU_CLR(here, &set);
    pthread_setaffinity_np(t.native_handle(), sizeof set, &set);  // a hint: failure is harmless
  }
#else
  (void)t;
#endif
}

// One task being run: the workers engaged in it count down as they return from it.
struct Job {
  WorkerTask task;
  std::atomic<std::size_t> pending{0};
  std::mutex mutex;
  std::condition_variable finished;
};

struct Worker {
  std::atomic<bool> claimed{false};  // by a caller of run_with_workers, until the job is done
  std::atomic<Job*> job{nullptr};    // set (under `mutex`) by the caller that claimed it
  bool quit = false;                 // under `mutex`: leave the loop (stop_workers)
  std::mutex mutex;
  std::condition_variable wake;
  std::thread thread;

  void loop() {
    if (worker_start_hook != nullptr) {
      worker_start_hook();
    }
    const auto ready = [this] { return job.load(std::memory_order_acquire) != nullptr || quit; };
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(mutex);
        wake.wait(lock, ready);
        if (quit) {
          return;  // stop_workers: no job is given to a worker any more
        }
      }
      Job* j = job.load(std::memory_order_acquire);
      j->task.fn(j->task.context);
      job.store(nullptr, std::memory_order_relaxed);
      // Idle before the job is done, so that a loop right after this one finds the worker
      // free; a new job waits in `job` until this block is left.
      claimed.store(false, std::memory_order_release);
      {
        // Under the job's mutex: the caller takes it before it returns, so the job outlives
        // this block.
        const std::lock_guard<std::mutex> lock(j->mutex);
        j->pending.fetch_sub(1, std::memory_order_release);
        j->finished.notify_one();
      }
    }
  }
};

class Pool {
 public:
  // Never throws: run() calls it with workers already engaged in a job on its stack.
  void start(std::size_t count) noexcept {
    count = std::min(count, kMaxWorkers);
    if (count_.load(std::memory_order_acquire) >= count) {
      return;
    }
    try {
      const std::lock_guard<std::mutex> lock(start_mutex_);
      for (std::size_t i = count_.load(std::memory_order_relaxed); i < count; ++i) {
        auto w = std::make_unique<Worker>();
        w->thread = std::thread([raw = w.get()] { raw->loop(); });
        keep_off_this_cpu(w->thread);
        workers_[i] = std::move(w);
        count_.store(i + 1, std::memory_order_release);
      }
    } catch (const std::exception&) {
      // No more threads or memory to be had: the workers running share the work.
    }
  }

  std::size_t started() const { return count_.load(std::memory_order_acquire); }

  // No task runs (stop_workers' contract). The stopped workers' objects are kept, never
  // destroyed: their threads may still be leaving.
  void stop() noexcept {
    const std::lock_guard<std::mutex> lock(start_mutex_);
    const std::size_t n = count_.load(std::memory_order_relaxed);
    for (std::size_t i = 0; i < n; ++i) {
      Worker& w = *workers_[i];
      {
        const std::lock_guard<std::mutex> worker_lock(w.mutex);
        w.quit = true;
      }
      w.wake.notify_one();
      w.thread.detach();
      try {
        retired_.push_back(std::move(workers_[i]));
      } catch (const std::exception&) {
        workers_[i].release();  // left to the process's end, as it would have been
      }
    }
    count_.store(0, std::memory_order_release);
  }

  void run(std::size_t helpers, const WorkerTask& task) {
    Job job;
    job.task = task;
    std::size_t engaged = 0;
    std::size_t i = 0;  // workers_[0, i) were tried
    while (engaged < helpers) {
      const std::size_t n = count_.load(std::memory_order_acquire);
      for (; i < n && engaged < helpers; ++i) {
        Worker& w = *workers_[i];
        bool idle = false;
        if (!w.claimed.compare_exchange_strong(idle, true, std::memory_order_acq_rel)) {
          continue;  // busy with another task
        }
        job.pending.fetch_add(1, std::memory_order_relaxed);
        ++engaged;
        {
          const std::lock_guard<std::mutex> lock(w.mutex);
          w.job.store(&job, std::memory_order_release);
        }
        w.wake.notify_one();
      }
      if (engaged == helpers) {
        break;
      }
      // Too few idle workers (a loop inside a loop): more, as many as are missing.
      start(n + helpers - engaged);
      if (count_.load(std::memory_order_acquire) == n) {
        break;  // no more to be had
      }
    }
    task.fn(task.context);
    if (engaged > 0) {
      std::unique_lock<std::mutex> lock(job.mutex);
      job.finished.wait(lock, [&job] { return job.pending.load(std::memory_order_acquire) == 0; });
    }
  }

 private:
  std::mutex start_mutex_;
  std::array<std::unique_ptr<Worker>, kMaxWorkers> workers_;
  std::atomic<std::size_t> count_{0};             // workers_[0, count_) are started
  std::vector<std::unique_ptr<Worker>> retired_;  // stopped by stop()
};

// Never destroyed: at exit the workers sleep, and the process ends them.
Pool& pool() {
  static Pool* p = new Pool;
  return *p;
}

}  // namespace

void start_workers(std::size_t count) {
  pool().start(count);
}

void stop_workers() {
  pool().stop();
}

std::size_t started_workers() {
  return pool().started();
}

void run_with_workers(std::size_t helpers, const WorkerTask& task) {
  pool().run(helpers, task);
}

}  // namespace stillpoint
