// Both directions of crank-angle resampling are lookups in a CrankTrace, so
// the wrap and interval search live in one place (crank_trace.cpp).
#include "ringsim/common/resample.hpp"

#include <cassert>
#include <cmath>

namespace ringsim {

std::vector<double> SampleTrace(const CrankTrace& model, const std::vector<double>& crank_deg,
                                double phase_offset_deg) {
  assert(!model.empty() && std::isfinite(phase_offset_deg));
  std::vector<double> out;
  out.reserve(crank_deg.size());
  for (const double deg : crank_deg) out.push_back(model.At(deg + phase_offset_deg));
  return out;
}

std::vector<double> ResampleOntoGrid(const std::vector<double>& sample_deg,
                                     const std::vector<double>& sample_values,
                                     const std::vector<double>& grid_deg) {
  assert(sample_deg.size() == sample_values.size() && sample_deg.size() >= 2);
  // CrankTrace owns copies of its points; a measured trace is small.
  return SampleTrace(CrankTrace(sample_deg, sample_values), grid_deg);
}

}  // namespace ringsim
