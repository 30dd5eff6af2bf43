#pragma once
// UninitializedAllocator<T>: std::allocator whose value-less construct() default-initialises,
// so resize() of a vector of doubles allocates without writing. For buffers that parallel
// loops fill: the memory is first touched by the thread that writes it, not zeroed serially
// beforehand. Every element must be written before it is read.

#include <memory>
#include <new>
#include <utility>

namespace stillpoint {

template <class T>
struct UninitializedAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UninitializedAllocator<U>;
  };

  UninitializedAllocator() = default;
  template <class U>
  UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}

  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

}  // namespace stillpoint
