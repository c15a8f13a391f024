/* ----------------------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Minimization kernel (plain C++17 + CHOLMOD, no LAMMPS types).
------------------------------------------------------------------------- */

#include "polyhedron_block_cache.h"

#include <SuiteSparse_config.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <unordered_map>
#include <utility>
#include <vector>
#ifdef __linux__
#include <sys/mman.h>
#endif

namespace PolyGeom {

namespace {

struct CacheState {
  std::mutex lock;
  int scopes = 0;
  std::unordered_map<void *, std::size_t> handed_out;    // large blocks SuiteSparse holds, with their sizes
  std::vector<std::pair<std::size_t, void *>> kept;      // large blocks it freed
};

// never destroyed: SuiteSparse may free blocks from other static destructors
CacheState &state()
{
  static CacheState *cache = new CacheState;
  return *cache;
}

void free_kept_if(CacheState &cache, bool (*drop)(std::size_t kept_size, std::size_t request), std::size_t request)
{
  auto last = std::remove_if(cache.kept.begin(), cache.kept.end(), [&](const std::pair<std::size_t, void *> &block) {
    if (!drop(block.first, request)) return false;
    std::free(block.second);
    return true;
  });
  cache.kept.erase(last, cache.kept.end());
}

// huge pages where the system grants them on request (Linux, transparent huge pages in madvise
// mode): a factor's triangular solves walk the whole block, and 4 KiB pages made them TLB-bound
void ask_for_huge_pages(void *block, std::size_t size)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t HUGE_PAGE = std::uintptr_t(1) << 21;
  const std::uintptr_t begin = ((std::uintptr_t) block + HUGE_PAGE - 1) & ~(HUGE_PAGE - 1);
  const std::uintptr_t end = ((std::uintptr_t) block + size) & ~(HUGE_PAGE - 1);
  if (end > begin) madvise((void *) begin, end - begin, MADV_HUGEPAGE);
#else
  (void) block;
  (void) size;
#endif
}

void route_suitesparse_allocations()
{
#if SUITESPARSE_MAIN_VERSION >= 7
  SuiteSparse_config_malloc_func_set(&CholmodBlockCache::allocate);
  SuiteSparse_config_calloc_func_set(&CholmodBlockCache::allocate_zeroed);
  SuiteSparse_config_realloc_func_set(&CholmodBlockCache::reallocate);
  SuiteSparse_config_free_func_set(&CholmodBlockCache::release);
#else
  SuiteSparse_config.malloc_func = &CholmodBlockCache::allocate;
  SuiteSparse_config.calloc_func = &CholmodBlockCache::allocate_zeroed;
  SuiteSparse_config.realloc_func = &CholmodBlockCache::reallocate;
  SuiteSparse_config.free_func = &CholmodBlockCache::release;
#endif
}

}    // namespace

CholmodBlockCache::CholmodBlockCache()
{
  static std::once_flag routed;
  std::call_once(routed, route_suitesparse_allocations);
  CacheState &cache = state();
  std::lock_guard<std::mutex> guard(cache.lock);
  cache.scopes++;
}

CholmodBlockCache::~CholmodBlockCache()
{
  CacheState &cache = state();
  std::lock_guard<std::mutex> guard(cache.lock);
  if (--cache.scopes == 0)
    free_kept_if(cache, [](std::size_t, std::size_t) { return true; }, 0);
}

std::size_t CholmodBlockCache::kept_bytes()
{
  CacheState &cache = state();
  std::lock_guard<std::mutex> guard(cache.lock);
  std::size_t bytes = 0;
  for (const auto &block : cache.kept) bytes += block.first;
  return bytes;
}

int CholmodBlockCache::kept_blocks()
{
  CacheState &cache = state();
  std::lock_guard<std::mutex> guard(cache.lock);
  return (int) cache.kept.size();
}

void *CholmodBlockCache::allocate(std::size_t bytes)
{
  if (bytes < LARGE_BYTES) return std::malloc(bytes);
  CacheState &cache = state();
  std::lock_guard<std::mutex> guard(cache.lock);
  // the smallest kept block that fits and is not REUSE_RATIO times larger
  auto best = cache.kept.end();
  for (auto block = cache.kept.begin(); block != cache.kept.end(); ++block)
    if (block->first >= bytes && block->first <= REUSE_RATIO * bytes &&
        (best == cache.kept.end() || block->first < best->first))
      best = block;
  if (best != cache.kept.end()) {
    const auto reused = *best;
    cache.kept.erase(best);
    cache.handed_out[reused.second] = reused.first;
    return reused.second;
  }
  // none fits: the kept blocks smaller than this were outgrown (a factor that gained fill)
  free_kept_if(cache, [](std::size_t kept_size, std::size_t request) { return kept_size < request; }, bytes);
  const std::size_t size = (std::size_t) (HEADROOM * (double) bytes);
  void *block = std::malloc(size);
  if (!block) return nullptr;
  ask_for_huge_pages(block, size);
  cache.handed_out[block] = size;
  return block;
}

void *CholmodBlockCache::allocate_zeroed(std::size_t count, std::size_t size)
{
  if (size && count > SIZE_MAX / size) return nullptr;
  const std::size_t bytes = count * size;
  if (bytes < LARGE_BYTES) return std::calloc(count, size);
  void *block = allocate(bytes);
  if (block) std::memset(block, 0, bytes);
  return block;
}

void *CholmodBlockCache::reallocate(void *block, std::size_t bytes)
{
  if (!block) return allocate(bytes);
  std::size_t size = 0;
  {
    CacheState &cache = state();
    std::lock_guard<std::mutex> guard(cache.lock);
    const auto held = cache.handed_out.find(block);
    if (held == cache.handed_out.end()) return std::realloc(block, bytes);    // the C library's block
    size = held->second;
  }
  if (bytes <= size) return block;
  void *grown = allocate(bytes);
  if (!grown) return nullptr;
  std::memcpy(grown, block, size);
  release(block);
  return grown;
}

void CholmodBlockCache::release(void *block)
{
  if (!block) return;
  CacheState &cache = state();
  std::lock_guard<std::mutex> guard(cache.lock);
  const auto held = cache.handed_out.find(block);
  if (held == cache.handed_out.end() || cache.scopes == 0) {
    if (held != cache.handed_out.end()) cache.handed_out.erase(held);
    std::free(block);
    return;
  }
  cache.kept.emplace_back(held->second, block);
  cache.handed_out.erase(held);
  if ((int) cache.kept.size() > KEPT_BLOCKS) {
    const auto smallest = std::min_element(cache.kept.begin(), cache.kept.end());
    std::free(smallest->second);
    cache.kept.erase(smallest);
  }
}

}    // namespace PolyGeom
