#include "cli/process_memory.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <iterator>
#include <mutex>

#include "kernel/parallel_for.hpp"

#if defined(__linux__) && defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#define STILLPOINT_TUNE_MEMORY 1
#endif

namespace stillpoint {
namespace {

#ifdef STILLPOINT_TUNE_MEMORY
constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
// glibc's thread arenas are heaps of HEAP_MAX_SIZE (2 * 32 MiB on 64-bit) aligned to it.
constexpr std::uintptr_t kArenaHeap = std::uintptr_t{64} << 20;

std::uintptr_t main_heap_start = 0;  // the break before tune_process_memory moved it

// A worker thread's arena, when the thread starts: advise its heap for huge pages and fill
// the rest of its first 2 MiB region, where malloc has already written its headers in 4 KiB
// pages, with a block that is never touched nor freed (address space only). Allocations
// then start on a huge page. An arena is prepared once: a later thread that is handed it
// (glibc reuses the arenas of finished threads) finds it in `prepared`.
void prepare_worker_heap() {
  void* probe = std::malloc(64);
  const auto at = reinterpret_cast<std::uintptr_t>(probe);
  const std::uintptr_t heap = at & ~(kArenaHeap - 1);
  const bool main_arena = at >= main_heap_start && at < reinterpret_cast<std::uintptr_t>(sbrk(0));
  static std::mutex mutex;
  static std::uintptr_t prepared[64];
  static std::size_t count = 0;
  const std::lock_guard<std::mutex> lock(mutex);
  const bool seen = std::find(prepared, prepared + count, heap) != prepared + count;
  if (!main_arena && !seen && count < std::size(prepared)) {
    prepared[count++] = heap;
    madvise(reinterpret_cast<void*>(heap), kArenaHeap, MADV_HUGEPAGE);
    const std::uintptr_t region_end = (at + kHuge) & ~(kHuge - 1);
    if (region_end - at > 4096) {
      [[maybe_unused]] void* volatile pad = std::malloc(region_end - at - 4096);
    }
  }
  std::free(probe);
}
#endif

}  // namespace

void tune_process_memory() {
#ifdef STILLPOINT_TUNE_MEMORY
  if (std::getenv("STILLPOINT_PLAIN_MALLOC") != nullptr) {
    return;
  }
  constexpr std::size_t step = std::size_t{64} << 20;
  // Allocations up to 32 MiB come from the heap, which is never given back.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, static_cast<int>(step));
  // Move the break to one page below a 2 MiB boundary: malloc writes its chunk headers
  // there, outside the huge-page region (a region with any 4 KiB page mapped in it can no
  // longer become a huge page).
  const auto brk0 = reinterpret_cast<std::uintptr_t>(sbrk(0));
  main_heap_start = brk0;
  const std::uintptr_t boundary = (brk0 + 4096 + kHuge - 1) & ~(kHuge - 1);
  if (sbrk(static_cast<intptr_t>(boundary - 4096 - brk0)) == reinterpret_cast<void*>(-1)) {
    return;
  }
  // Grow the heap now, by one block ending 16 MiB past the boundary: the header malloc then
  // writes at the block's end spoils one 2 MiB region, not the first.
  void* volatile grow = std::malloc(std::size_t{16} << 20);
  std::free(grow);
  const std::uintptr_t top = reinterpret_cast<std::uintptr_t>(sbrk(0)) & ~(kHuge - 1);
  if (top > boundary) {
    madvise(reinterpret_cast<void*>(boundary), top - boundary, MADV_HUGEPAGE);
  }
  worker_start_hook = prepare_worker_heap;
#endif
}

}  // namespace stillpoint
