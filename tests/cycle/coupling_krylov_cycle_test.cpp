// The elastic coupling's Jacobian-free Newton–Krylov step (ElasticCoupling::
// KrylovDirection, docs/theory.md "Elastic ring in the cycle") in the cycle:
// the shipped elastic problem at 0.5° with 20 in-plane modes on a 40 × 48
// film, where the diagonal-film Newton stalls just after firing TDC (363°).
// Before the Krylov step the modal Newton finished that step with its
// finite-difference Jacobian, 286 film solves (one balance per mode and
// residual shape); the Krylov step needs a few balances. The answer is the
// same: the cycle's FMEP agrees with the modal Newton's (2401.5994893 Pa,
// main at 70de708) to 1e-6 relative, far below the coupling tolerance's
// effect, and no step comes near the modal Newton's count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "ringsim/cycle/simulator.hpp"
#include "ringsim/io/problem_loader.hpp"

namespace ringsim::cycle {
namespace {

TEST(CouplingKrylovCycle, StalledStepsNeedFewSolvesAndKeepTheAnswer) {
  Problem p = io::LoadProblem(std::string(RINGSIM_PROBLEMS_DIR) + "/bore_distortion_2d_elastic.toml");
  p.cycle.crank_step_deg = 0.5;
  p.ring.structure.in_plane_modes = 20;
  p.ring.structure.elements = 80;
  const CycleResult r = SimulateCycle(p);
  ASSERT_EQ(r.summary.termination, CycleTermination::kPeriodic) << r.summary.message;
  int most = 0;
  double at = 0.0;
  for (const auto& s : r.steps)
    if (s.reynolds_solves > most) most = s.reynolds_solves, at = s.crank_deg;
  std::printf("FMEP %.7f Pa; most film solves in a step: %d at %.1f deg; %.2f per step\n", r.summary.fmep_Pa, most,
              at, r.summary.mean_reynolds_solves);
  EXPECT_NEAR(r.summary.fmep_Pa, 2401.5994893, 1e-6 * 2401.6);
  // The modal Newton's Jacobian alone takes 2 × (20 modes + residual shapes).
  EXPECT_LT(most, 60);
  EXPECT_LT(r.summary.mean_reynolds_solves, 4.2);  // 4.25 with the modal Newton, 4.04 with the Krylov step
}

}  // namespace
}  // namespace ringsim::cycle
