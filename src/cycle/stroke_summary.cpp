// SPEC §7: the per-stroke figures of the seed's Tables 4–6 (see cycle_result.hpp).
#include <algorithm>
#include <cmath>

#include "ringsim/cycle/cycle_result.hpp"

namespace ringsim::cycle {

int StrokeOf(double crank_deg) {
  double theta = std::fmod(crank_deg, 720.0);
  if (theta < 0.0) theta += 720.0;
  return std::clamp(static_cast<int>(theta / 180.0), 0, 3);
}

std::array<StrokeSummary, 4> SummariseStrokes(const std::vector<CrankStepResult>& steps) {
  std::array<StrokeSummary, 4> out;
  for (int k = 0; k < 4; ++k) {
    out[k].name = kStrokeNames[k];
    out[k].h_min_m = INFINITY;
    out[k].h_max_m = -INFINITY;
  }
  for (const auto& row : steps) {
    StrokeSummary& s = out[StrokeOf(row.crank_deg)];
    s.h_min_m = std::min(s.h_min_m, row.h_min_m);
    s.h_max_m = std::max(s.h_max_m, row.h_min_m);
    s.power_max_W = std::max(s.power_max_W, row.power_W);
    s.oil_flow_max_kg_s = std::max(s.oil_flow_max_kg_s, std::abs(row.oil_flow_kg_s));
  }
  return out;
}

}  // namespace ringsim::cycle
