// CHOLMOD's large-page allocator (section/cholmod_setup): SuiteSparse's
// malloc/calloc/realloc/free keep their contracts across the 2 MB switch
// (contents kept through realloc in both directions, calloc zeroed), large
// blocks are huge-page aligned, and a block malloc'd before the switch
// (another SuiteSparse user's) is still freed and reallocated correctly.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "section/cholmod_setup.hpp"

#ifdef RINGSIM_HAVE_CHOLMOD
#include <SuiteSparse_config.h>

namespace ringsim::section::detail {
namespace {

constexpr std::size_t kMiB = std::size_t{1} << 20;

void Fill(void* p, std::size_t n, unsigned char seed) {
  auto* b = static_cast<unsigned char*>(p);
  for (std::size_t i = 0; i < n; i += 4093) b[i] = static_cast<unsigned char>(seed + i);
  b[n - 1] = seed;
}

// The first `n` bytes of a block Fill wrote `seed` into (n ≤ its size;
// the block's last byte only when n is its size).
bool Holds(const void* p, std::size_t n, unsigned char seed, bool whole = true) {
  const auto* b = static_cast<const unsigned char*>(p);
  for (std::size_t i = 0; i < n; i += 4093)
    if (b[i] != static_cast<unsigned char>(seed + i) && i != n - 1) return false;
  return !whole || b[n - 1] == seed;
}

TEST(CholmodSetup, AllocatorKeepsTheSuiteSparseContracts) {
  void* foreign = std::malloc(3 * kMiB);  // as another SuiteSparse user's block
  Fill(foreign, 3 * kMiB, 7);
  ConfigureCholmod();
  ConfigureCholmod();  // idempotent
  auto& c = SuiteSparse_config;

  void* small = c.malloc_func(1000);
  void* large = c.malloc_func(5 * kMiB);
  ASSERT_NE(small, nullptr);
  ASSERT_NE(large, nullptr);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(large) % (2 * kMiB), 0u);
  Fill(small, 1000, 1);
  Fill(large, 5 * kMiB, 2);

  void* zeros = c.calloc_func(3 * kMiB / 8, 8);
  ASSERT_NE(zeros, nullptr);
  const auto* z = static_cast<const unsigned char*>(zeros);
  for (std::size_t i = 0; i < 3 * kMiB; i += 1111) ASSERT_EQ(z[i], 0) << i;

  small = c.realloc_func(small, 4 * kMiB);  // small → large keeps the contents
  ASSERT_NE(small, nullptr);
  EXPECT_TRUE(Holds(small, 1000, 1));
  large = c.realloc_func(large, 9 * kMiB);  // large → larger
  ASSERT_NE(large, nullptr);
  EXPECT_TRUE(Holds(large, 5 * kMiB, 2));
  void* const before = large;
  large = c.realloc_func(large, 1 * kMiB);  // shrinks in place
  EXPECT_EQ(large, before);
  EXPECT_TRUE(Holds(large, 1 * kMiB, 2, /*whole=*/false));

  foreign = c.realloc_func(foreign, 8 * kMiB);  // malloc's block, grown past the switch
  ASSERT_NE(foreign, nullptr);
  EXPECT_TRUE(Holds(foreign, 3 * kMiB, 7));

  c.free_func(small);
  c.free_func(large);
  c.free_func(zeros);
  c.free_func(foreign);
  c.free_func(nullptr);
}

}  // namespace
}  // namespace ringsim::section::detail
#endif
