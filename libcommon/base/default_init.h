// An allocator whose value-less construction leaves trivial elements uninitialised, so that a
// std::vector<T, DefaultInitAllocator<T>> sized by resize(n) does not write its memory: the
// pages are first touched by whoever fills them (for example the threads that fill a large
// buffer piece by piece, which then share the page faults). Construction with arguments
// (assign(n, v), push_back, copies) behaves as with std::allocator.
#pragma once

#include <memory>
#include <new>
#include <type_traits>
#include <utility>

namespace base {

template <typename T>
class DefaultInitAllocator : public std::allocator<T> {
 public:
  using value_type = T;
  template <typename U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };

  DefaultInitAllocator() noexcept = default;
  template <typename U>
  DefaultInitAllocator(const DefaultInitAllocator<U>& other) noexcept : std::allocator<T>(other) {}

  // Default-initialises (no value is written for trivial types).
  template <typename U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    std::allocator_traits<std::allocator<T>>::construct(static_cast<std::allocator<T>&>(*this), p,
                                                        std::forward<Args>(args)...);
  }
};

}  // namespace base
