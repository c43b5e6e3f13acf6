// AnalyseUq on made-up outcomes (no simulation): statistics over the ok base
// samples only, bands across samples on different crank grids, convergence
// prefixes, and the indices of a linear function through the whole chain.
#include <gtest/gtest.h>

#include <cmath>

#include "ringsim/inverse/sampling.hpp"
#include "ringsim/inverse/uq.hpp"

namespace ringsim::inverse {
namespace {

// y = x1 + 2 x2 with x1, x2 ~ U(0, 1): V = 5/12, S = (1/5, 4/5), no interaction.
SweepOutcome Linear(const std::vector<double>& x, bool coarse_grid) {
  SweepOutcome o;
  o.ok = true;
  o.cycle_mean_power_W = x[0] + 2.0 * x[1];
  o.fmep_Pa = 7.0;  // constant: no indices
  o.crank_deg = coarse_grid ? std::vector<double>{0.0, 360.0} : std::vector<double>{0.0, 180.0, 360.0, 540.0};
  for (double t : o.crank_deg) {
    o.friction_N.push_back(x[0] * (1.0 + t / 360.0));
    o.h_min_trace_um.push_back(1.0 + x[1]);
  }
  return o;
}

TEST(AnalyseUq, StatisticsBandsConvergenceAndIndices) {
  UqStudy study;
  study.inputs.push_back({"x1", {DistributionKind::kUniform, 0.0, 1.0, 0.0}});
  study.inputs.push_back({"x2", {DistributionKind::kUniform, 0.0, 1.0, 0.0}});
  study.options.sampler = Sampler::kSobol;
  study.options.samples = 1024;
  study.options.sobol_indices = true;
  study.options.bootstrap = 50;
  const UqDesign design = BuildUqDesign(study);
  ASSERT_EQ(design.blocks, 4);
  std::vector<SweepOutcome> outcomes;
  for (std::size_t r = 0; r < design.runs.size(); ++r) outcomes.push_back(Linear(design.runs[r], r == 5));
  outcomes[3] = SweepOutcome{};  // a failed base sample
  outcomes[3].message = "solver error: …";
  outcomes[2 * 1024 + 7] = SweepOutcome{};  // a failed A_B^(1) run
  const UqResult r = AnalyseUq(study, design, outcomes);

  EXPECT_EQ(r.failed, 2);
  ASSERT_EQ(r.output_names[0], "cycle_mean_power_W");
  EXPECT_EQ(r.outputs[0].count, 1023);
  std::vector<double> base;
  for (int j = 0; j < 1024; ++j)
    if (j != 3) base.push_back(design.runs[static_cast<std::size_t>(j)][0] + 2.0 * design.runs[static_cast<std::size_t>(j)][1]);
  const UqStatistic expected = Describe(base);
  EXPECT_EQ(r.outputs[0].mean, expected.mean);
  EXPECT_EQ(r.outputs[0].p95, expected.p95);
  EXPECT_NEAR(r.outputs[0].mean, 1.5, 1e-3);
  EXPECT_NEAR(r.outputs[0].std, std::sqrt(5.0 / 12.0), 1e-3);
  EXPECT_EQ(r.outputs[1].std, 0.0);

  // Bands on the first ok sample's grid; sample 5 (two angles) interpolated.
  ASSERT_EQ(r.bands.crank_deg, (std::vector<double>{0.0, 180.0, 360.0, 540.0}));
  for (std::size_t s = 0; s < 4; ++s) {
    EXPECT_LE(r.bands.friction_N[s][0], r.bands.friction_N[s][1]);
    EXPECT_LE(r.bands.friction_N[s][1], r.bands.friction_N[s][2]);
  }
  EXPECT_NEAR(r.bands.h_min_um[0][1], 1.5, 0.01);  // median of 1 + U(0, 1)
  EXPECT_NEAR(r.bands.friction_N[2][1], 1.0, 0.01);  // 2 · median of U(0, 1)

  // Prefixes 2, 4, …, 512 and 1024; the last is the reported statistic.
  ASSERT_EQ(r.convergence.size(), 10u);
  EXPECT_EQ(r.convergence.front().samples, 2);
  EXPECT_EQ(r.convergence.back().samples, 1024);
  EXPECT_EQ(r.convergence.back().outputs[0].mean, r.outputs[0].mean);
  EXPECT_EQ(r.convergence[1].outputs[0].count, 3);  // the first 4 minus the failed one

  ASSERT_EQ(r.sobol.size(), r.output_names.size());
  EXPECT_EQ(r.sobol[0][0].used, 1022);
  EXPECT_NEAR(r.sobol[0][0].first, 0.2, 0.02);
  EXPECT_NEAR(r.sobol[0][1].first, 0.8, 0.02);
  EXPECT_NEAR(r.sobol[0][0].total, 0.2, 0.02);
  EXPECT_NEAR(r.sobol[0][1].total, 0.8, 0.02);
  EXPECT_TRUE(std::isnan(r.sobol[1][0].first));  // constant FMEP
}

}  // namespace
}  // namespace ringsim::inverse
