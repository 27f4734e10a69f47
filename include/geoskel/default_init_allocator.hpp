#pragma once

// A std::vector allocator that leaves elements of trivial types uninitialised where the vector
// would value-initialise them (resize, the size constructor). For arrays that a parallel loop
// then fills completely (the kNN lists, LevelSets::crossings): their pages are first touched
// by the threads that write them, not by one thread's zero fill. On the VM measured, the first
// touch of fresh memory costs 3.3 s a GB from one thread and 1.5 s from two. Written here because
// the standard library has no such allocator; it is the usual allocator-aware construct() override
// and nothing more.

#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace geoskel {

template <class T, class Base = std::allocator<T>>
class DefaultInitAllocator : public Base {
  using Traits = std::allocator_traits<Base>;

 public:
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U, typename Traits::template rebind_alloc<U>>;
  };

  using Base::Base;

  /// Default-initialises (for a trivial U: leaves the bytes as they are) instead of
  /// value-initialising.
  template <class U>
  void construct(U* where) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(where)) U;
  }
  template <class U, class... Args>
  void construct(U* where, Args&&... args) {
    Traits::construct(static_cast<Base&>(*this), where, std::forward<Args>(args)...);
  }
};

/// A vector whose resize leaves trivial elements unwritten, for the caller to fill.
template <class T>
using DefaultInitVector = std::vector<T, DefaultInitAllocator<T>>;

}  // namespace geoskel
