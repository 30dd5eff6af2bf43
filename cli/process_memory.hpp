#pragma once
// Process-wide memory set-up for the stillpoint program, called once at the start of main.
//
// On the project's VMs (docs/benchmarks.md) the first touch of a 4 KiB page costs about
// 10 us, so a 500-frame take (1.5 MB of poses) spent more time in page faults than in
// detection. This keeps the heap in one contiguous region, grown in 64 MiB steps and never
// trimmed, whose 2 MiB-aligned part is advised for transparent huge pages (MADV_HUGEPAGE):
// a huge page is one fault. Memory that is freed is reused without new faults. The threads
// of parallel_for allocate from their own glibc arenas; each arena's heap is advised the
// same way when a thread first starts on it (kernel/worker_pool.hpp's worker_start_hook).
//
// It only changes where memory comes from, never what is computed. It does nothing where
// it does not apply (not Linux with glibc, sanitizer builds, transparent huge pages off),
// or when the environment sets STILLPOINT_PLAIN_MALLOC.

namespace stillpoint {

void tune_process_memory();

}  // namespace stillpoint
