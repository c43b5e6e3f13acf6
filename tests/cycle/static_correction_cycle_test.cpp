// The static correction of the truncated in-plane modes in the cycle
// (docs/theory.md, "Static correction of the truncated modes"): with it the
// elastic cycle's answer no longer depends on how many modes are kept, as
// the ring's ends get their full compliance; without it 8 modes are far
// from converged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ringsim/cycle/simulator.hpp"
#include "ringsim/io/problem_loader.hpp"

namespace ringsim::cycle {
namespace {

/// The shipped elastic problem (order-2 + order-4 bore, 2 + 1 µm, 0.2 mm
/// gap) on a coarser film and crank step, `modes` in-plane modes on the
/// same 80-element ring.
Problem Shipped(int modes, bool correction) {
  Problem p = io::LoadProblem(std::string(RINGSIM_PROBLEMS_DIR) + "/bore_distortion_2d_elastic.toml");
  p.reynolds.nodes = 30;
  p.film.phi_nodes = 36;
  p.cycle.crank_step_deg = 4.0;
  p.ring.structure.elements = 80;
  p.ring.structure.in_plane_modes = modes;
  p.ring.structure.static_correction = correction;
  return p;
}

double CycleMinimumFilm(const CycleResult& r) {
  double h = INFINITY;
  for (const auto& s : r.steps) h = std::min(h, s.h_min_m);
  return h;
}

TEST(StaticCorrectionCycle, AnswerNoLongerDependsOnTheKeptModes) {
  const CycleResult few = SimulateCycle(Shipped(8, true)), many = SimulateCycle(Shipped(24, true));
  const CycleResult plain = SimulateCycle(Shipped(8, false));
  for (const CycleResult* r : {&few, &many, &plain})
    ASSERT_EQ(r->summary.termination, CycleTermination::kPeriodic) << r->summary.message;
  std::printf("FMEP: 8 modes %.4f Pa, 24 modes %.4f Pa with the correction, 8 modes alone %.4f Pa; "
              "minimum film %.5f / %.5f / %.5f um\n",
              few.summary.fmep_Pa, many.summary.fmep_Pa, plain.summary.fmep_Pa, CycleMinimumFilm(few) * 1e6,
              CycleMinimumFilm(many) * 1e6, CycleMinimumFilm(plain) * 1e6);
  EXPECT_NEAR(few.summary.fmep_Pa, many.summary.fmep_Pa, 1e-5 * many.summary.fmep_Pa);
  EXPECT_NEAR(CycleMinimumFilm(few), CycleMinimumFilm(many), 1e-3 * CycleMinimumFilm(many));
  // The kept modes alone: the ends too stiff, their film far thinner.
  EXPECT_GT(std::abs(plain.summary.fmep_Pa - many.summary.fmep_Pa), 1e-2 * many.summary.fmep_Pa);
  EXPECT_LT(CycleMinimumFilm(plain), 0.7 * CycleMinimumFilm(many));
}

}  // namespace
}  // namespace ringsim::cycle
