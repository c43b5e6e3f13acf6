// A measured bore table with the elastic ring (issue 4 part 3: "distortion
// orders, or a measured table of radius vs angle"): the film's Δ(φ) is the
// table's interpolant and the ring bends to it as to the same distortion
// given by its orders.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ringsim/cycle/simulator.hpp"
#include "ringsim/io/problem_loader.hpp"

namespace ringsim::cycle {
namespace {

Problem Coarse(const BoreSpec& bore) {
  Problem p = io::LoadProblem(std::string(RINGSIM_PROBLEMS_DIR) + "/bore_distortion_2d_elastic.toml");
  p.reynolds.nodes = 30;
  p.film.phi_nodes = 36;
  p.cycle.crank_step_deg = 4.0;
  p.bore = bore;
  return p;
}

double CycleMinimumFilm(const CycleResult& r) {
  double h = INFINITY;
  for (const auto& s : r.steps) h = std::min(h, s.h_min_m);
  return h;
}

TEST(ElasticBoreTable, MeasuredTableRunsAsTheSameDistortionGivenByOrders) {
  // The shipped 2 µm order 2 + 1 µm order 4, once as orders and once as a
  // table of 720 points (0.5°: the interpolant is within 2e-4 of the curve).
  BoreSpec orders;
  orders.orders = {2, 4};
  orders.cos_m = {2e-6, 1e-6};
  orders.sin_m = {0.0, 0.0};
  BoreSpec table;
  for (int k = 0; k < 720; ++k) {
    const double phi = 2.0 * M_PI * k / 720;
    table.table_phi_rad.push_back(phi);
    table.table_deviation_m.push_back(orders.Deviation_m(phi));
  }
  const CycleResult a = SimulateCycle(Coarse(orders)), b = SimulateCycle(Coarse(table));
  ASSERT_EQ(a.summary.termination, CycleTermination::kPeriodic) << a.summary.message;
  ASSERT_EQ(b.summary.termination, CycleTermination::kPeriodic) << b.summary.message;
  double deflection = 0.0;
  for (const auto& s : b.steps) deflection = std::max(deflection, s.ring_deflection_max_m - s.ring_deflection_min_m);
  std::printf("bore as orders / as a table: FMEP %.4f / %.4f Pa, minimum film %.5f / %.5f um; the ring bends by "
              "up to %.3f um with the table\n",
              a.summary.fmep_Pa, b.summary.fmep_Pa, CycleMinimumFilm(a) * 1e6, CycleMinimumFilm(b) * 1e6,
              deflection * 1e6);
  EXPECT_GT(deflection, 2e-6);  // it follows the 6 µm peak-to-peak bore
  EXPECT_NEAR(b.summary.fmep_Pa, a.summary.fmep_Pa, 1e-3 * a.summary.fmep_Pa);
  EXPECT_NEAR(CycleMinimumFilm(b), CycleMinimumFilm(a), 2e-2 * CycleMinimumFilm(a));
}

}  // namespace
}  // namespace ringsim::cycle
