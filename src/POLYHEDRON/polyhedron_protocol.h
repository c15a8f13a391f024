/* -*- c++ -*- ----------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Protocol kernel (plain C++17, no LAMMPS types).

   The strain-step / target-energy jamming protocol of Smith, Alam & Fisher
   (2010, Sec. II) as a state machine: after each relaxation it is told the
   mean energy per particle and decides the next volumetric strain.
   Consolidation: compress by eps while E < E_t/4; at equilibrium accept
   E_t/4 <= E <= E_t, or expand by -3/4 eps and continue with eps/4 (a start
   above E_t, which the paper's rule cannot undo, first expands by whole -eps).
   Expansion: strain gamma E^(1/(3m)) per step until E < floor, no contacts
   are left, the step limit, or a number of states in a row that the
   minimizer could not bring to equilibrium (near the threshold, face-face
   contacts 1e-6 deep beside vertex-face contacts a thousand times deeper
   make relaxation crawl; the paper meets the same limit, App. D). Where one step drops E by more than the
   back-off factor (an ordered packing can fall from E ~ 1e-5 to 1e-20 in
   one step, leaving too few states to fit), the step is undone and all
   later expansion strains are halved, at most 10 times. If the packing
   relaxed after the undo stays below the floor (it rearranged, e.g.
   crystallized, and keeps the new structure), it is consolidated again
   from there and expanded anew (at most 3 times); the fits use the last
   expansion.
------------------------------------------------------------------------- */

#ifndef POLYHEDRON_PROTOCOL_H
#define POLYHEDRON_PROTOCOL_H

#include <vector>

namespace PolyGeom {

struct JamParameters {
  double target = 3.2e-5;      // E_t, mean energy per particle
  double strain = -0.036;      // eps_V of consolidation (< 0: compression)
  double gamma = 0.3;          // expansion strain gamma E^(1/(3m))
  double exponent = 2.0;       // m of the pair style
  double floor = 1.0e-14;      // expansion ends below this mean energy
  int max_steps = 2000;        // strain steps per stage
  double backoff = 100.0;      // an expansion step lowering E by more than this is undone (0: never)
  int unrelaxed = 2;           // expansion states in a row out of equilibrium that end it (0: never)
};

enum class JamStage { CONSOLIDATE = 0, EXPAND = 1, DONE = 2 };

class JamProtocol {
 public:
  explicit JamProtocol(const JamParameters &p = JamParameters()) : par_(p), eps_(p.strain) {}

  JamStage stage() const { return stage_; }
  // volumetric strain dV/V to apply before the next relaxation (0 before the first)
  double pending_strain() const { return pending_; }
  // a relaxation may stop as soon as E falls below this: in consolidation (criterion 1) the box is
  // compressed further, in expansion the floor ends the protocol (an unjammed state decays to E = 0
  // and no relative criterion ends that decay)
  double halt_energy() const { return stage_ == JamStage::CONSOLIDATE ? 0.25 * par_.target : par_.floor; }
  int steps() const { return steps_; }
  bool consolidated() const { return consolidated_; }
  const JamParameters &parameters() const { return par_; }
  void set_exponent(double m) { par_.exponent = m; }    // the pair style's m
  int backoffs() const;    // expansion steps undone so far
  int reconsolidations() const { return reconsolidations_; }

  // The relaxation after the pending strain ended at mean energy `energy`; unrelaxed_run counts
  // the expansion states in a row, this one included, that it left out of equilibrium above the
  // floor (0: this one is in equilibrium).
  void observe(double energy, bool has_contacts, int unrelaxed_run = 0);
  // whether that many unrelaxed expansion states in a row end the expansion (keyword unrelaxed)
  bool ends_expansion(int unrelaxed_run) const { return par_.unrelaxed > 0 && unrelaxed_run >= par_.unrelaxed; }

  std::vector<double> state() const;
  void restore(const std::vector<double> &state);

 private:
  JamParameters par_;
  JamStage stage_ = JamStage::CONSOLIDATE;
  double eps_;
  double pending_ = 0.0;
  int steps_ = 0, stage_steps_ = 0;
  bool consolidated_ = false;
  bool seen_low_ = false;    // a consolidation state below E_t/4 was seen
  double scale_ = 1.0;         // of the expansion strains, halved at each back-off
  double last_energy_ = 0.0;   // of the previous expansion state (0: none yet)
  double applied_ = 0.0;       // the strain that led to the state being observed
  int reconsolidations_ = 0;   // times a rearranged packing was consolidated again
  bool undoing_ = false;       // the state being observed is the relaxation after an undo
  double overshoot_energy_ = 0.0;    // of the previous consolidation state if it was above E_t (0: not)

  double expansion_strain(double energy) const;
  bool backs_off(double energy) const;
  bool stays_above_target(double energy, double previous) const;
};

}    // namespace PolyGeom

#endif
