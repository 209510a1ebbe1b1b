#include "field.hpp"

#include <atomic>
#include <cstdint>

namespace annsph::sph {
namespace {
constexpr std::size_t kPage = 4096, kLine = 64;
std::atomic<unsigned> next_line{0};  // the page offset, in cache lines, of the next large array
}  // namespace

void* allocate_field(std::size_t bytes) {
  if (bytes < kFieldStaggerBytes) return ::operator new(bytes, std::align_val_t{kLine});
  const std::size_t offset = kLine * (next_line.fetch_add(1, std::memory_order_relaxed) % (kPage / kLine));
  char* const page = static_cast<char*>(::operator new(bytes + kPage, std::align_val_t{kPage}));
  return page + offset;
}

void free_field(void* p, std::size_t bytes) {
  if (!p) return;
  if (bytes < kFieldStaggerBytes) return ::operator delete(p, std::align_val_t{kLine});
  // the block is page-aligned and the offset below a page
  void* const page = reinterpret_cast<void*>(reinterpret_cast<std::uintptr_t>(p) & ~std::uintptr_t{kPage - 1});
  ::operator delete(page, std::align_val_t{kPage});
}

}  // namespace annsph::sph
