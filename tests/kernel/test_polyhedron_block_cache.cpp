// The block cache under SuiteSparse's allocations: large blocks freed inside a scope come back for
// the next request they fit, with the contents malloc, calloc and realloc promise; blocks the C
// library handed out go back to it; nothing stays kept once the last scope ends.
#include "polyhedron_block_cache.h"

#include <Eigen/CholmodSupport>
#include <SuiteSparse_config.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>

using PolyGeom::CholmodBlockCache;

namespace {

constexpr std::size_t LARGE = CholmodBlockCache::LARGE_BYTES;

bool all_bytes_are(const void *block, std::size_t bytes, unsigned char value)
{
  const auto *byte = static_cast<const unsigned char *>(block);
  for (std::size_t k = 0; k < bytes; k++)
    if (byte[k] != value) return false;
  return true;
}

}    // namespace

TEST(CholmodBlockCache, AFreedLargeBlockServesTheNextRequestItFits)
{
  CholmodBlockCache scope;
  void *first = CholmodBlockCache::allocate(2 * LARGE);
  ASSERT_NE(first, nullptr);
  CholmodBlockCache::release(first);
  EXPECT_EQ(CholmodBlockCache::kept_blocks(), 1);
  // a little larger still fits the headroom, and the block leaves the cache while handed out
  void *second = CholmodBlockCache::allocate((std::size_t) (2.2 * LARGE));
  EXPECT_EQ(second, first);
  EXPECT_EQ(CholmodBlockCache::kept_blocks(), 0);
  CholmodBlockCache::release(second);
}

TEST(CholmodBlockCache, ABlockMuchLargerThanTheRequestIsNotHandedOut)
{
  CholmodBlockCache scope;
  void *big = CholmodBlockCache::allocate(8 * LARGE);
  CholmodBlockCache::release(big);
  void *small = CholmodBlockCache::allocate(2 * LARGE);    // 8 x 1.25 / 2 > REUSE_RATIO
  EXPECT_NE(small, big);
  EXPECT_EQ(CholmodBlockCache::kept_blocks(), 1);
  CholmodBlockCache::release(small);
}

TEST(CholmodBlockCache, ARequestNoKeptBlockFitsFreesTheOutgrownOnes)
{
  CholmodBlockCache scope;
  void *outgrown = CholmodBlockCache::allocate(LARGE);
  CholmodBlockCache::release(outgrown);
  ASSERT_EQ(CholmodBlockCache::kept_blocks(), 1);
  void *grown = CholmodBlockCache::allocate(3 * LARGE);
  EXPECT_EQ(CholmodBlockCache::kept_blocks(), 0);
  CholmodBlockCache::release(grown);
}

TEST(CholmodBlockCache, ZeroedRequestsGetZerosEvenOnAReusedBlock)
{
  CholmodBlockCache scope;
  const std::size_t bytes = 2 * LARGE;
  void *dirty = CholmodBlockCache::allocate(bytes);
  std::memset(dirty, 0xff, bytes);
  CholmodBlockCache::release(dirty);
  void *zeroed = CholmodBlockCache::allocate_zeroed(bytes / sizeof(double), sizeof(double));
  ASSERT_EQ(zeroed, dirty);
  EXPECT_TRUE(all_bytes_are(zeroed, bytes, 0));
  CholmodBlockCache::release(zeroed);
  EXPECT_EQ(CholmodBlockCache::allocate_zeroed(SIZE_MAX / 2, 4), nullptr);    // count x size overflows
}

TEST(CholmodBlockCache, ReallocationKeepsTheContents)
{
  CholmodBlockCache scope;
  auto *block = static_cast<unsigned char *>(CholmodBlockCache::allocate(LARGE));
  std::memset(block, 0x5a, LARGE);
  // shrinking and growing within the headroom keep the block; growing past it moves the contents
  EXPECT_EQ(CholmodBlockCache::reallocate(block, LARGE / 2), block);
  EXPECT_EQ(CholmodBlockCache::reallocate(block, LARGE + LARGE / 8), block);
  void *moved = CholmodBlockCache::reallocate(block, 4 * LARGE);
  ASSERT_NE(moved, nullptr);
  EXPECT_TRUE(all_bytes_are(moved, LARGE, 0x5a));
  CholmodBlockCache::release(moved);
  // a small block of the C library stays the C library's when it grows
  auto *small = static_cast<unsigned char *>(CholmodBlockCache::allocate(64));
  std::memset(small, 0x33, 64);
  void *large = CholmodBlockCache::reallocate(small, 2 * LARGE);
  ASSERT_NE(large, nullptr);
  EXPECT_TRUE(all_bytes_are(large, 64, 0x33));
  CholmodBlockCache::release(large);
}

TEST(CholmodBlockCache, BlocksOfTheCLibraryGoBackToIt)
{
  CholmodBlockCache scope;
  void *foreign = std::malloc(2 * LARGE);
  CholmodBlockCache::release(foreign);    // freed, not kept (valgrind and ASan would see a wrong free)
  EXPECT_EQ(CholmodBlockCache::kept_blocks(), 0);
  void *small = CholmodBlockCache::allocate(LARGE / 2);
  CholmodBlockCache::release(small);
  EXPECT_EQ(CholmodBlockCache::kept_blocks(), 0);
}

TEST(CholmodBlockCache, NothingIsKeptOutsideAScope)
{
  {
    CholmodBlockCache outer;
    {
      CholmodBlockCache inner;
      CholmodBlockCache::release(CholmodBlockCache::allocate(2 * LARGE));
    }
    EXPECT_EQ(CholmodBlockCache::kept_blocks(), 1);    // the outer scope still keeps it
    EXPECT_GE(CholmodBlockCache::kept_bytes(), 2 * LARGE);
  }
  EXPECT_EQ(CholmodBlockCache::kept_blocks(), 0);
  void *unscoped = CholmodBlockCache::allocate(2 * LARGE);
  CholmodBlockCache::release(unscoped);
  EXPECT_EQ(CholmodBlockCache::kept_blocks(), 0);
}

TEST(CholmodBlockCache, SuiteSparseAllocatesThroughIt)
{
  CholmodBlockCache scope;
  void *block = SuiteSparse_malloc(2, LARGE);
  ASSERT_NE(block, nullptr);
  SuiteSparse_free(block);
  EXPECT_EQ(CholmodBlockCache::kept_blocks(), 1);
  EXPECT_EQ(SuiteSparse_malloc(2, LARGE), block);
  SuiteSparse_free(block);
}

TEST(CholmodBlockCache, CholmodsStartAndFinishLeaveTheRoutingAlone)
{
  // a block the cache handed out must never reach the C library's free with a stale record left,
  // so nothing may put SuiteSparse's default hooks back while the process runs
  CholmodBlockCache scope;
  { Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> factor; }    // cholmod_start, cholmod_finish
  void *block = SuiteSparse_malloc(2, LARGE);
  SuiteSparse_free(block);
  EXPECT_EQ(CholmodBlockCache::kept_blocks(), 1);
}
