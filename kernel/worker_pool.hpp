#pragma once
// The process's worker threads, shared by every parallel_for (kernel/parallel_for.hpp).
//
// Workers are started once, as early as the caller likes (`stillpoint detect` starts them
// before it reads the files), and kept until the last parallel loop is done (stop_workers)
// or the process exits; between tasks they sleep.
// One command runs up to three parallel loops (reading, posing, detection): on the project's
// VMs a new thread took 0.2 to 3 ms to start running, against 6 to 25 ms for a whole take,
// and its heap had to be prepared each time (docs/benchmarks.md). Spinning between tasks
// instead of sleeping was measured and was slower: the VM's two CPUs slow each other down
// when both are busy.
//
// Scheduling only: which thread runs what never changes what is computed.

#include <cstddef>

namespace stillpoint {

constexpr std::size_t kMaxWorkers = 255;

// Work for the workers: fn(context), once on each engaged worker. fn must not throw.
struct WorkerTask {
  void (*fn)(void*) = nullptr;
  void* context = nullptr;
};

// Called first on every worker thread, when set: the program's memory set-up
// (cli/process_memory.hpp) prepares the thread's heap there. It must not affect what any
// task computes.
inline void (*worker_start_hook)() = nullptr;

// Starts workers until `count` exist (at most kMaxWorkers; fewer when the system refuses
// threads). Calling it early lets the threads start while the caller reads its input.
void start_workers(std::size_t count);

// Ends the workers, when the last parallel loop of a command is done: each is woken now and
// leaves while the caller goes on, so the process's exit need not wake it (on the project's
// VMs, ending a sleeping thread at exit added about 1 ms to every run, docs/benchmarks.md).
// Call it when no task runs. Later tasks start new workers.
void stop_workers();

// The workers started and not stopped: those a parallel loop may wake rather than start.
std::size_t started_workers();

// Runs `task` on the calling thread and on `helpers` idle workers, and returns once all of
// them have returned from it. Workers busy with another task (a parallel loop inside a
// parallel loop) are not waited for: more are started instead. Fewer helpers only when the
// system refuses threads or kMaxWorkers are busy.
void run_with_workers(std::size_t helpers, const WorkerTask& task);

}  // namespace stillpoint
