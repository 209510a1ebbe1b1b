#pragma once
// The storage of one per-particle quantity (sph::Field): a vector of doubles whose allocator places
// each array of a page or more at its own offset within a 4 KiB page, 64-byte aligned. Left to
// malloc, every large array is mapped fresh and starts 16 bytes into a page, so the ~70 arrays the
// material update streams through (and the pair sums' rates) all share their low 12 address bits:
// they compete for the same L1 sets, and a load waits on an earlier store to another array at the
// same page offset (4K aliasing). The offsets cycle through the 64 cache lines of a page in the order
// the arrays are allocated. Addresses enter no result.
#include <cstddef>
#include <new>
#include <vector>

namespace annsph::sph {

// bytes >= kFieldStaggerBytes: a staggered block; below: plain 64-byte aligned
inline constexpr std::size_t kFieldStaggerBytes = 4096;
void* allocate_field(std::size_t bytes);
void free_field(void* p, std::size_t bytes);

template <class T>
struct FieldAllocator {
  using value_type = T;
  FieldAllocator() = default;
  template <class U>
  FieldAllocator(const FieldAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(allocate_field(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { free_field(p, n * sizeof(T)); }
  template <class U>
  bool operator==(const FieldAllocator<U>&) const noexcept { return true; }
};

using Field = std::vector<double, FieldAllocator<double>>;

}  // namespace annsph::sph
