// The protocol's state machine on a model packing E(phi) = c (phi - phi_J)^6 that relaxes
// instantly: consolidation must land in [E_t/4, E_t], expansion must lower E to the floor.
#include "polyhedron_protocol.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace PolyGeom;

namespace {

double model_energy(double phi) { return phi > 0.62 ? 50.0 * std::pow(phi - 0.62, 6.0) : 0.0; }

}    // namespace

TEST(PolyhedronProtocol, ConsolidatesIntoTheTargetBandThenExpandsTowardsJamming)
{
  JamParameters par;
  par.gamma = 0.1;
  JamProtocol protocol(par);
  double phi = 0.05;
  EXPECT_EQ(protocol.pending_strain(), 0.0);    // the start is relaxed first
  double last_expansion_energy = 1e300;
  int expansions = 0;
  while (protocol.stage() != JamStage::DONE) {
    phi /= 1.0 + protocol.pending_strain();    // phi ~ 1/V
    const JamStage before = protocol.stage();
    const double e = model_energy(phi);
    protocol.observe(e, e > 0.0);
    if (before == JamStage::CONSOLIDATE && protocol.stage() == JamStage::EXPAND) {
      EXPECT_GE(e, 0.25 * par.target);
      EXPECT_LE(e, par.target);
    }
    if (before == JamStage::EXPAND) {
      EXPECT_LT(e, last_expansion_energy);
      last_expansion_energy = e;
      ++expansions;
    }
    ASSERT_LT(protocol.steps(), 5000);
  }
  EXPECT_TRUE(protocol.consolidated());
  EXPECT_GT(expansions, 5);
  EXPECT_GT(phi, 0.62);
  EXPECT_LT(model_energy(phi), par.floor);
}

TEST(PolyhedronProtocol, OvershootExpandsAndRefinesTheStrain)
{
  JamParameters par;
  JamProtocol protocol(par);
  protocol.observe(0.0, false);    // dilute: compress by eps
  EXPECT_DOUBLE_EQ(protocol.pending_strain(), par.strain);
  protocol.observe(10 * par.target, true);    // too dense: back off 3/4 and refine
  EXPECT_DOUBLE_EQ(protocol.pending_strain(), -0.75 * par.strain);
  protocol.observe(0.1 * par.target, true);
  EXPECT_DOUBLE_EQ(protocol.pending_strain(), 0.25 * par.strain);
  EXPECT_EQ(protocol.stage(), JamStage::CONSOLIDATE);
}

TEST(PolyhedronProtocol, StateRoundTripResumesIdentically)
{
  JamProtocol a, b;
  for (double e : {0.0, 0.0, 1e-3, 1e-6, 2e-5}) a.observe(e, e > 0);
  b.restore(a.state());
  EXPECT_EQ(b.state(), a.state());
  a.observe(1e-5, true);
  b.observe(1e-5, true);
  EXPECT_EQ(b.state(), a.state());
}

TEST(PolyhedronProtocol, AStartAboveTheTargetBacksOffWholeSteps)
{
  JamParameters par;
  JamProtocol protocol(par);
  protocol.observe(100 * par.target, true);
  EXPECT_DOUBLE_EQ(protocol.pending_strain(), -par.strain);
  protocol.observe(10 * par.target, true);
  EXPECT_DOUBLE_EQ(protocol.pending_strain(), -par.strain);
  protocol.observe(0.1 * par.target, true);    // now below: the paper's refinement applies
  protocol.observe(10 * par.target, true);
  EXPECT_DOUBLE_EQ(protocol.pending_strain(), -0.75 * par.strain);
}

TEST(PolyhedronProtocol, AStepThatDropsTheEnergyTooFarIsUndoneAndLaterStepsHalved)
{
  JamParameters par;
  JamProtocol protocol(par);
  protocol.observe(0.0, false);              // dilute: compress
  protocol.observe(0.5 * par.target, true);    // accepted: expand
  const double first = protocol.pending_strain();
  ASSERT_GT(first, 0.0);
  protocol.observe(1e-3 * 0.5 * par.target, true);    // E fell 1000-fold (> backoff 100): undo
  EXPECT_EQ(protocol.backoffs(), 1);
  EXPECT_NEAR((1.0 + first) * (1.0 + protocol.pending_strain()), 1.0, 1e-15);
  EXPECT_EQ(protocol.stage(), JamStage::EXPAND);
  protocol.observe(0.5 * par.target, true);    // back at the accepted state's volume
  EXPECT_NEAR(protocol.pending_strain(), 0.5 * first, 1e-15);
  protocol.observe(0.1 * par.target, true);    // a 5-fold drop is fine
  EXPECT_EQ(protocol.backoffs(), 1);
  const std::vector<double> saved = protocol.state();
  JamProtocol resumed(par);
  resumed.restore(saved);
  EXPECT_EQ(resumed.backoffs(), 1);
  EXPECT_EQ(resumed.pending_strain(), protocol.pending_strain());
}

TEST(PolyhedronProtocol, BackOffZeroKeepsThePapersProtocol)
{
  JamParameters par;
  par.backoff = 0.0;
  JamProtocol protocol(par);
  protocol.observe(0.0, false);
  protocol.observe(0.5 * par.target, true);
  protocol.observe(1e-12, true);    // far below: the paper's protocol expands on
  EXPECT_EQ(protocol.backoffs(), 0);
  EXPECT_GT(protocol.pending_strain(), 0.0);
}

TEST(PolyhedronProtocol, APackingThatStaysBelowTheFloorAfterAnUndoIsConsolidatedAgain)
{
  JamParameters par;
  JamProtocol protocol(par);
  protocol.observe(0.0, false);
  protocol.observe(0.5 * par.target, true);    // accepted: expand
  protocol.observe(1e-9, true);                // fell 16000-fold: undo
  ASSERT_EQ(protocol.backoffs(), 1);
  protocol.observe(1e-16, true);    // back at the old volume, still below the floor: it rearranged
  EXPECT_EQ(protocol.stage(), JamStage::CONSOLIDATE);
  EXPECT_EQ(protocol.reconsolidations(), 1);
  EXPECT_DOUBLE_EQ(protocol.pending_strain(), par.strain);
  protocol.observe(0.5 * par.target, true);    // the new structure consolidated: expand it
  EXPECT_EQ(protocol.stage(), JamStage::EXPAND);
  JamProtocol resumed(par);
  resumed.restore(protocol.state());
  EXPECT_EQ(resumed.reconsolidations(), 1);
}

// A compression that jams a rearranged packing: below E_t/4 before it, and after it an energy that
// falls linearly with expansion but is 1.1 E_t at the density it came from. The paper's quartered
// expansions add up to that density and never reach E_t (the study's cube at E_t = 3.2e-8 ran its
// 2000 steps there); keeping the strain where the extrapolation cannot reach E_t consolidates it.
TEST(PolyhedronProtocol, AJammedOvershootThatTheQuarteredStepsCannotBringBelowTheTargetKeepsItsStrain)
{
  JamParameters par;
  JamProtocol protocol(par);
  double log_volume = 0.0;    // ln(V / V before the compression)
  bool compressed = false;
  while (protocol.stage() == JamStage::CONSOLIDATE && protocol.steps() < 200) {
    log_volume += std::log1p(protocol.pending_strain());
    compressed = compressed || log_volume < 0.0;
    const double e = compressed ? std::max(0.0, par.target * (1.1 - 40.0 * log_volume)) : 0.1 * par.target;
    protocol.observe(e, true);
  }
  EXPECT_TRUE(protocol.consolidated());
  EXPECT_LT(protocol.steps(), 30);
  EXPECT_GT(log_volume, 0.0);    // past the density the compression started from
}

TEST(PolyhedronProtocol, TheOvershootEnergySurvivesTheStateRoundTrip)
{
  JamParameters par;
  JamProtocol a(par);
  a.observe(0.1 * par.target, true);
  a.observe(3.0 * par.target, true);    // overshoot
  JamProtocol b(par);
  b.restore(a.state());
  a.observe(2.0 * par.target, true);
  b.observe(2.0 * par.target, true);
  EXPECT_EQ(a.state(), b.state());
  std::vector<double> old = a.state();
  old.pop_back();    // a state from before the overshoot energy was kept still restores
  JamProtocol c(par);
  EXPECT_NO_THROW(c.restore(old));
}

TEST(PolyhedronProtocol, ExpansionEndsAfterTheGivenNumberOfUnrelaxedStatesInARow)
{
  for (int limit : {0, 1, 3}) {
    JamParameters par;
    par.unrelaxed = limit;
    JamProtocol protocol(par);
    protocol.observe(0.5 * par.target, true);    // consolidated: expansion begins
    ASSERT_EQ(protocol.stage(), JamStage::EXPAND);
    double e = 0.5 * par.target;
    if (limit != 1) {
      // one unrelaxed state, then a relaxed one: the run starts again
      protocol.observe(e *= 0.5, true, 1);
      protocol.observe(e *= 0.5, true, 0);
    }
    for (int run = 1; run <= 5 && protocol.stage() == JamStage::EXPAND; run++) {
      protocol.observe(e *= 0.5, true, run);
      EXPECT_EQ(protocol.stage() == JamStage::DONE, limit > 0 && run >= limit) << "limit " << limit << " run " << run;
    }
    EXPECT_EQ(protocol.stage() == JamStage::DONE, limit > 0) << "limit " << limit;
  }
}
