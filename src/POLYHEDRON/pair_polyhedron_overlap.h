/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   This file is part of the POLYHEDRON package, distributed under the
   GNU General Public License (the same license as LAMMPS).
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(polyhedron/overlap,PairPolyhedronOverlap);
// clang-format on
#else

#ifndef LMP_PAIR_POLYHEDRON_OVERLAP_H
#define LMP_PAIR_POLYHEDRON_OVERLAP_H

#include "pair.h"
#include "exact_sum.h"
#include "polyhedron_hessian.h"
#include "polyhedron_overlap.h"
#include "rank_sums.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

// one touching pair, for the contact computes
struct PolyhedronContact {
  int i, j;            // local indices (j may be a ghost)
  tagint tag_i, tag_j;
  double volume, depth, area;
  double normal[3];    // unit, from i into j
  int topology;        // PolyGeom::Topology
  double volume_fraction;    // V / min(V_i, V_j)
};

class PairPolyhedronOverlap : public Pair {
 public:
  PairPolyhedronOverlap(class LAMMPS *);
  ~PairPolyhedronOverlap() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;

  void min_xf_pointers(int, double **, double **) override;
  void min_xf_get(int) override;
  void min_x_set(int) override;
  double memory_usage() override;
  void *extract(const char *, int &) override;

  // the pair style in use, or an error saying that `who` needs it
  static PairPolyhedronOverlap *require(class LAMMPS *, const std::string &who);

  // every touching pair once across all ranks (each rank lists its share)
  void collect_contacts(std::vector<PolyhedronContact> &);
  // the tag pairs (i, j, i, j, ...) of every rank's contacts, gathered on rank 0 (empty elsewhere); collective
  static std::vector<tagint> contact_tags_on_rank0(const std::vector<PolyhedronContact> &, MPI_Comm world);
  double energy_exponent() const { return exponent; }
  bool rotates() const { return rotate != 0; }
  double diameter(int i) const;
  // |F_i|^2 + |torque_i / D_i|^2: the squared energy gradient of particle i in the minimizer's metric
  double gradient_sqr(int i) const;
  // this rank's terms of sum |F_ij| over touching pairs (at k) and of their number (at k + 1), from
  // the last compute, into sums (exact when reproducible)
  void add_contact_sums(RankSums &sums, int k) const;
  // reproducible yes: sums that do not depend on the number of ranks (see the doc page)
  bool reproducible() const { return reproducible_sums != 0; }
  // this rank's largest overlap V / (V_i + V_j) in the last compute (0 when nothing touches)
  double largest_overlap() const { return largest_reduced; }
  // sqrt(mean over particles of gradient_sqr) / mean |F_ij| over touching pairs, from global sums:
  // a scale-free equilibrium measure (0 when nothing touches: then there is no force at all)
  static double relative_residual(double gradient_sqr_sum, double natoms, double force_sum, double touching);
  // this rank's share of the Hessian of the energy in 6 coordinates per particle, (x, u = D theta),
  // particle with ID t at 6 (t - 1): (row, column, value) triplets, flat; returns the pairs done.
  // stiffness_only: the stiffness part d2E/dV2 grad V grad V^T alone (no pre-stress term).
  // Collective: a pair the kernel cannot handle is an error on every rank
  int hessian_triplets(std::vector<double> &triplets, bool stiffness_only = false);

 protected:
  double exponent;      // m of E = Y V^m (V_i+V_j)^(1-m) / m
  int rotate;           // 1: torques and orientation dofs in the minimizer
  double rotmax;        // largest rotation (rad) of one line-search step
  int reproducible_sums;    // 1: forces, torques, energy, virial and the minimizers' sums exact per term
  double **modulus;     // Y per type pair
  class AtomVecPolyhedron *avec;
  PolyGeom::OverlapCalculator calculator;
  PolyGeom::PairHessian pair_hessian;

  double force_sum, touching;    // see add_contact_sums() (force_sum with plain sums only)
  // reproducible sums: each atom's share of a pair, added in partner order after the loop
  struct PairShare {
    int atom;
    tagint partner;
    double del[3], f[3], t[3];
  };
  std::vector<PairShare> shares;
  PolyGeom::ExactSum force_sum_exact, tally_exact[7];    // sum |F_ij|; energy and virial
  void add_to_atom(int i, const PolyGeom::Vec3 &force, const PolyGeom::Vec3 &turn);
  void add_shares_in_order();
  double largest_reduced;        // see largest_overlap()
  int nmax_min;                  // length of the minimizer arrays
  double *min_rot, *min_torque;  // rotation coordinate u = D phi and its force, 3 per atom

  void allocate();
  PolyGeom::Pose pose(int) const;
  bool overlap(int i, const PolyGeom::Pose &pose_i, int j, PolyGeom::Overlap &ov, unsigned want);
  std::string kernel_failure;    // the first pair the kernel (overlap or Hessian) rejected since the last check
  void raise_kernel_failure();
  double largest_circumradius() const;
  void check_run_settings(double cutmax);
  void grow_min_arrays();
};

}    // namespace LAMMPS_NS

#endif
#endif
