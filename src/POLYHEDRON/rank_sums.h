/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#ifndef LMP_RANK_SUMS_H
#define LMP_RANK_SUMS_H

#include "exact_sum.h"

#include <mpi.h>

#include <cstdint>
#include <vector>

namespace LAMMPS_NS {

// n sums over the terms of all ranks. Plain: each rank's running sum, then MPI_SUM, so the last
// bits follow the domain decomposition. Exact (pair_style polyhedron/overlap ... reproducible yes):
// every term into an ExactSum, so the sums are the same bits on any number of ranks.
class RankSums {
 public:
  RankSums(int n, bool exact) : exact_(exact), plain_(n, 0.0), sums_(exact ? n : 0) {}

  void add(int k, double term)
  {
    if (exact_)
      sums_[k].add(term);
    else
      plain_[k] += term;
  }

  // terms already summed exactly; exact sums only
  void add(int k, const PolyGeom::ExactSum &terms) { sums_[k].merge(terms); }

  // the n totals, the same on every rank; collective
  void reduce(MPI_Comm world, double *totals)
  {
    const int n = (int) plain_.size();
    if (!exact_) {
      MPI_Allreduce(plain_.data(), totals, n, MPI_DOUBLE, MPI_SUM, world);
      return;
    }
    constexpr int W = PolyGeom::ExactSum::WORDS;
    std::vector<std::int64_t> mine((std::size_t) n * W), all((std::size_t) n * W);
    for (int k = 0; k < n; k++) {
      const std::int64_t *words = sums_[k].words_to_reduce();
      for (int w = 0; w < W; w++) mine[(std::size_t) k * W + w] = words[w];
    }
    MPI_Allreduce(mine.data(), all.data(), n * W, MPI_INT64_T, MPI_SUM, world);
    for (int k = 0; k < n; k++) totals[k] = PolyGeom::ExactSum::from_words(&all[(std::size_t) k * W]).value();
  }

 private:
  bool exact_;
  std::vector<double> plain_;
  std::vector<PolyGeom::ExactSum> sums_;
};

}    // namespace LAMMPS_NS

#endif
