// Golden regression of `simulate` on the shipped 1500 rpm problem. The file
// states its own tolerances; regenerate it (after a deliberate model change,
// explained in the commit) with RINGSIM_UPDATE_GOLDEN=1.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ringsim/cycle/simulator.hpp"
#include "ringsim/io/atomic_file.hpp"
#include "ringsim/io/problem_loader.hpp"
#include "tolerance.hpp"

namespace ringsim::cycle {
namespace {

const char* kGolden = RINGSIM_TEST_DATA_DIR "/golden/seed_engine_1500rpm.json";

/// The compared quantities: name → value of a row (engineering units).
nlohmann::ordered_json Row(const CrankStepResult& r) {
  return {{"crank_deg", r.crank_deg},
          {"h_min_um", r.h_min_m * 1e6},
          {"friction_N", r.friction_N},
          {"friction_boundary_N", r.friction_boundary_N},
          {"power_W", r.power_W},
          {"oil_flow_g_s", r.oil_flow_kg_s * 1e3},
          {"p_max_MPa", r.p_max_Pa * 1e-6}};
}

nlohmann::ordered_json Snapshot(const CycleResult& r) {
  nlohmann::ordered_json j;
  // Tolerances: relative, plus an absolute floor for values that pass
  // through zero (friction at dead centres, flow at reversal).
  j["tolerances"] = {{"relative", 2e-4},
                     {"absolute", {{"h_min_um", 1e-5},
                                   {"friction_N", 1e-3},
                                   {"friction_boundary_N", 1e-3},
                                   {"power_W", 1e-3},
                                   {"oil_flow_g_s", 1e-5},
                                   {"p_max_MPa", 1e-5}}}};
  j["summary"] = {{"cycle_mean_power_W", r.summary.cycle_mean_power_W},
                  {"fmep_Pa", r.summary.fmep_Pa},
                  {"cycles_to_periodic", r.summary.cycles_to_periodic}};
  for (const auto& s : r.strokes)
    j["strokes"][s.name] = {{"h_min_um", s.h_min_m * 1e6},
                            {"h_max_um", s.h_max_m * 1e6},
                            {"power_max_W", s.power_max_W},
                            {"oil_flow_max_g_s", s.oil_flow_max_kg_s * 1e3}};
  auto& rows = j["rows"] = nlohmann::ordered_json::array();
  for (const auto& row : r.steps)
    if (std::fmod(row.crank_deg, 10.0) == 0.0) rows.push_back(Row(row));
  return j;
}

TEST(Golden, SimulateSeedEngine1500rpm) {
  const Problem p = io::LoadProblem(RINGSIM_PROBLEMS_DIR "/seed_engine_1500rpm.toml");
  const auto now = Snapshot(SimulateCycle(p));
  if (std::getenv("RINGSIM_UPDATE_GOLDEN")) {
    io::WriteFileAtomically(kGolden, now.dump(1) + "\n");
    GTEST_SKIP() << "golden file rewritten: " << kGolden;
  }
  std::ifstream in(kGolden);
  ASSERT_TRUE(in) << "missing " << kGolden;
  const auto gold = nlohmann::json::parse(in);
  const double rel = gold["tolerances"]["relative"];
  const auto& abs = gold["tolerances"]["absolute"];
  EXPECT_EQ(now["summary"]["cycles_to_periodic"].get<int>(), gold["summary"]["cycles_to_periodic"].get<int>());
  for (const char* k : {"cycle_mean_power_W", "fmep_Pa"})
    EXPECT_REL_NEAR(now["summary"][k].get<double>(), gold["summary"][k].get<double>(), rel) << k;
  for (const auto& [stroke, values] : gold["strokes"].items())
    for (const auto& [k, v] : values.items())
      EXPECT_REL_NEAR(now["strokes"][stroke][k].get<double>(), v.get<double>(), rel)
          << stroke << "." << k;
  ASSERT_EQ(now["rows"].size(), gold["rows"].size());
  for (size_t i = 0; i < gold["rows"].size(); ++i) {
    const auto& g = gold["rows"][i];
    const auto& n = now["rows"][i];
    for (const auto& [k, a] : abs.items())
      EXPECT_TOL_NEAR(n[k].get<double>(), g[k].get<double>(), rel, a.get<double>())
          << k << " at " << g["crank_deg"] << " deg";
  }
}

}  // namespace
}  // namespace ringsim::cycle
