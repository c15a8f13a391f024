/* ----------------------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   Protocol kernel: the jamming protocol's state machine (see the header).
------------------------------------------------------------------------- */

#include "polyhedron_protocol.h"

#include <cmath>
#include <stdexcept>

namespace PolyGeom {

static constexpr int MAX_BACKOFFS = 10;
static constexpr int MAX_RECONSOLIDATIONS = 3;

double JamProtocol::expansion_strain(double energy) const
{
  return scale_ * par_.gamma * std::pow(energy, 1.0 / (3.0 * par_.exponent));
}

bool JamProtocol::stays_above_target(double energy, double previous) const
{
  if (previous <= 0.0 || applied_ == 0.0) return false;
  const double decrease_per_strain = (previous - energy) / std::fabs(applied_);
  return energy - decrease_per_strain * std::fabs(eps_) > par_.target;
}

bool JamProtocol::backs_off(double energy) const
{
  return par_.backoff > 0.0 && last_energy_ > 0.0 && applied_ > 0.0 && energy * par_.backoff < last_energy_ &&
      backoffs() < MAX_BACKOFFS;
}

int JamProtocol::backoffs() const
{
  return (int) std::lround(-std::log2(scale_));
}

void JamProtocol::observe(double energy, bool has_contacts, int unrelaxed_run)
{
  ++steps_;
  ++stage_steps_;
  applied_ = pending_;
  if (stage_ == JamStage::CONSOLIDATE) {
    const double overshoot_before = overshoot_energy_;
    overshoot_energy_ = 0.0;
    if (energy < 0.25 * par_.target) {
      seen_low_ = true;
      pending_ = eps_;
    } else if (energy <= par_.target) {
      consolidated_ = true;
      stage_ = JamStage::EXPAND;
      stage_steps_ = 0;
      last_energy_ = energy;
      pending_ = expansion_strain(energy);
    } else if (!seen_low_) {
      // a start above the target: back off whole steps until the energy is low
      pending_ = -eps_;
    } else {
      // the paper's step: expand by 3/4 of the strain and quarter it; those steps add up to |eps_|
      // at most, so where the last expansion's energy decrease, extrapolated linearly over that
      // remainder, stays above the target (the compression jammed a rearranged packing above the
      // target at the density it came from) the strain is kept, not quartered, or the recursion
      // would converge above the target and never end
      pending_ = -0.75 * eps_;
      if (!stays_above_target(energy, overshoot_before)) eps_ *= 0.25;
      overshoot_energy_ = energy;
    }
    if (stage_ == JamStage::CONSOLIDATE && stage_steps_ >= par_.max_steps) stage_ = JamStage::DONE;
  } else if (stage_ == JamStage::EXPAND) {
    const bool after_undo = undoing_;
    undoing_ = false;
    if (backs_off(energy)) {
      // undo the step (V -> V / (1 + s)); the state it came from is relaxed again
      pending_ = 1.0 / (1.0 + applied_) - 1.0;
      scale_ *= 0.5;
      undoing_ = true;
      return;
    }
    if (after_undo && (energy < par_.floor || !has_contacts) && reconsolidations_ < MAX_RECONSOLIDATIONS) {
      // the packing rearranged for good: consolidate the new structure and expand it anew
      ++reconsolidations_;
      stage_ = JamStage::CONSOLIDATE;
      stage_steps_ = 0;
      eps_ = par_.strain;
      seen_low_ = true;
      last_energy_ = 0.0;
      pending_ = eps_;
      return;
    }
    last_energy_ = energy;
    if (energy < par_.floor || !has_contacts || stage_steps_ >= par_.max_steps || ends_expansion(unrelaxed_run)) {
      stage_ = JamStage::DONE;
      pending_ = 0.0;
    } else {
      pending_ = expansion_strain(energy);
    }
  }
}

std::vector<double> JamProtocol::state() const
{
  return {(double) stage_,     eps_, pending_, (double) steps_, (double) stage_steps_, consolidated_ ? 1.0 : 0.0,
          seen_low_ ? 1.0 : 0.0, scale_, last_energy_,    applied_, (double) reconsolidations_,
          undoing_ ? 1.0 : 0.0, overshoot_energy_};
}

void JamProtocol::restore(const std::vector<double> &s)
{
  // 12 entries: a restart file written before the overshoot energy was kept
  if (s.size() != 12 && s.size() != 13) throw std::invalid_argument("JamProtocol::restore: wrong state size");
  stage_ = (JamStage) (int) s[0];
  eps_ = s[1];
  pending_ = s[2];
  steps_ = (int) s[3];
  stage_steps_ = (int) s[4];
  consolidated_ = s[5] != 0.0;
  seen_low_ = s[6] != 0.0;
  scale_ = s[7];
  last_energy_ = s[8];
  applied_ = s[9];
  reconsolidations_ = (int) s[10];
  undoing_ = s[11] != 0.0;
  overshoot_energy_ = s.size() > 12 ? s[12] : 0.0;
}

}    // namespace PolyGeom
