/* -*- c++ -*- ----------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Minimization kernel (plain C++17 + CHOLMOD, no LAMMPS types).

   Every new Hessian gets a new CHOLMOD factor, and near jamming that factor
   is nearly dense (about 100 MB of values at N = 2000, 12000 dofs, and
   more of work space). Freed, the C library returns such blocks to the
   system, and the next factor's pages are mapped and zeroed again by the
   kernel on first touch: measured at N = 2000, 0.4-0.7 s of a 1.9 s
   Newton iteration. While a CholmodBlockCache lives, SuiteSparse's large
   blocks are kept when freed and handed out again to the next request
   they fit.
------------------------------------------------------------------------- */

#ifndef POLYHEDRON_BLOCK_CACHE_H
#define POLYHEDRON_BLOCK_CACHE_H

#include <cstddef>

namespace PolyGeom {

class CholmodBlockCache {
 public:
  // smaller requests go straight to the C library, which keeps such blocks for reuse itself
  // (glibc's mmap threshold rises to at most 32 MiB; at N = 400 caching from 1 MiB on measured no gain)
  static constexpr std::size_t LARGE_BYTES = std::size_t(32) << 20;
  static constexpr int KEPT_BLOCKS = 8;
  // a new large block is this much larger than asked (untouched pages cost nothing), so the next
  // factor, a little larger as contacts form, still fits
  static constexpr double HEADROOM = 1.25;
  // a kept block serves requests down to 1 / REUSE_RATIO of its size
  static constexpr double REUSE_RATIO = 2.0;

  // the first one routes SuiteSparse's allocations through the cache (for the rest of the process;
  // blocks the cache did not hand out still go to the C library); the last one to end frees the
  // kept blocks
  CholmodBlockCache();
  ~CholmodBlockCache();
  CholmodBlockCache(const CholmodBlockCache &) = delete;
  CholmodBlockCache &operator=(const CholmodBlockCache &) = delete;

  static std::size_t kept_bytes();
  static int kept_blocks();

  // SuiteSparse's malloc, calloc, realloc and free
  static void *allocate(std::size_t bytes);
  static void *allocate_zeroed(std::size_t count, std::size_t size);
  static void *reallocate(void *block, std::size_t bytes);
  static void release(void *block);
};

}    // namespace PolyGeom

#endif
