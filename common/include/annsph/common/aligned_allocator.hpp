#pragma once
// A std::allocator with a fixed alignment, through C++17's aligned operator new. Eigen's
// aligned_allocator follows EIGEN_MAX_ALIGN_BYTES, which the ISA-dispatched kernels hold at 16
// (cmake/annsph_isa.cmake); a kernel that loads full 64-byte vectors from a buffer needs the
// buffer on a cache-line boundary whatever that setting, or every load straddles two lines.
#include <cstddef>
#include <new>
#include <vector>

namespace annsph {

template <class T, std::size_t Align>
struct AlignedAllocator {
  static_assert(Align >= alignof(T) && (Align & (Align - 1)) == 0, "alignment must be a power of two");
  using value_type = T;
  template <class U>
  struct rebind {
    using other = AlignedAllocator<U, Align>;
  };
  AlignedAllocator() noexcept = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U, Align>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{Align})); }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, std::align_val_t{Align}); }
  template <class U>
  bool operator==(const AlignedAllocator<U, Align>&) const noexcept { return true; }
};

inline constexpr std::size_t kCacheLine = 64;

// The solver's per-particle fields and the buffers the vector kernels load from.
using AlignedDoubles = std::vector<double, AlignedAllocator<double, kCacheLine>>;
}  // namespace annsph
