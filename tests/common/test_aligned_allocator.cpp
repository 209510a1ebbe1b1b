// The EOS kernels' buffers (eos/src/ann_block_kernels.hpp, AnnNet's scalar copies) rely on
// AlignedAllocator for cache-line alignment whatever Eigen's alignment setting.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "annsph/common/aligned_allocator.hpp"

namespace {

using Lines = std::vector<double, annsph::AlignedAllocator<double, annsph::kCacheLine>>;

bool on_line(const void* p) { return reinterpret_cast<std::uintptr_t>(p) % annsph::kCacheLine == 0; }

TEST(AlignedAllocator, EveryAllocationStartsOnACacheLine) {
  std::vector<Lines> keep;  // held together, so the allocator cannot hand back one block each time
  for (int n = 1; n <= 300; n += 7) {
    keep.emplace_back(n, 1.0);
    EXPECT_TRUE(on_line(keep.back().data())) << n << " doubles";
  }
}

TEST(AlignedAllocator, CopiesAndGrowthStayAligned) {
  Lines a(3, 2.0);
  for (int i = 0; i < 1000; ++i) {
    a.push_back(i);
    ASSERT_TRUE(on_line(a.data())) << "after " << i + 1 << " push_back";
  }
  const Lines b = a;
  EXPECT_TRUE(on_line(b.data()));
  EXPECT_EQ(b, a);
  std::vector<Lines> nested(4, Lines(5, 1.0));
  for (const Lines& v : nested) EXPECT_TRUE(on_line(v.data()));
}

}  // namespace
