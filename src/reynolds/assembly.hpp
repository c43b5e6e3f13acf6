#pragma once
// Node properties and the finite-volume rows of the 1D Reynolds equation
// (SPEC §5, docs/theory.md "Discretisation"); private to the reynolds module.
#include <algorithm>
#include <cmath>

#include "ringsim/lubricant/lubricant.hpp"
#include "ringsim/reynolds/options.hpp"
#include "ringsim/reynolds/reynolds1d.hpp"

namespace ringsim::reynolds::detail {

using reynolds::kDivergedPressure_Pa;  // options.hpp: the film solvers' divergence bound

/// Largest |p| [Pa]; ∞ when a NaN is present (quiet comparisons: no FP
/// trap); what the 2D solvers test against kDivergedPressure_Pa.
/// Four running maxima (independent chains: the test runs every 2D
/// iteration over every node) and a NaN flag (std::isnan: quiet, no FP trap).
template <class V>
double MaxAbsPressure(const V& p) {
  double m[4] = {0.0, 0.0, 0.0, 0.0};
  bool nan = false;
  const long n = static_cast<long>(p.size());
  long i = 0;
  for (; i + 4 <= n; i += 4)
    for (int k = 0; k < 4; ++k) {
      const double a = std::abs(p[i + k]);
      nan |= std::isnan(a);
      m[k] = a > m[k] ? a : m[k];
    }
  for (; i < n; ++i) {
    const double a = std::abs(p[i]);
    nan |= std::isnan(a);
    m[0] = a > m[0] ? a : m[0];
  }
  return nan ? INFINITY : std::max(std::max(m[0], m[1]), std::max(m[2], m[3]));
}

/// True when ρ or η depends on pressure (the Newton Jacobian differs from A).
bool PressureDependent(const lubricant::Lubricant& oil);

/// Cross shear-thinning factor η/μ1 per node at the Couette shear rate |U|/h
/// (SPEC §4; linear in μ1, so it does not change with pressure).
void UpdateThinning(const lubricant::Lubricant& oil, const Reynolds1DInput& in,
                    Reynolds1DWorkspace& ws);

/// Starts a solve with the oil at this temperature: the node properties
/// evaluated by an earlier solve stay valid only for the same oil state and
/// shear-thinning factors (without shear thinning they do not depend on h).
void BeginProperties(const lubricant::Lubricant& oil, const lubricant::IsothermalOil& iso,
                     Reynolds1DWorkspace& ws);

/// η, ρ, ρ/η and their pressure derivatives at the current pressure
/// (isothermal conjunction, SPEC §4). Only nodes whose pressure changed since
/// their last evaluation are evaluated again: the cavitated nodes, pinned at
/// p_cav, cost nothing after the first iteration.
void UpdateProperties(const lubricant::IsothermalOil& oil, Reynolds1DWorkspace& ws);

/// The same properties at every node, those of the oil at p_Pa (a cold
/// start's first iteration), recorded as evaluated at p_Pa: UpdateProperties
/// then evaluates only the nodes whose pressure differs from it.
void UniformProperties(const lubricant::IsothermalOil& oil, double p_Pa, Reynolds1DWorkspace& ws);

/// Finite-volume rows of F(p) = A p − b for the interior nodes: the negated
/// mass balance of each control volume, (flux out − flux in) + dx ∂t(ρh).
/// With `jacobian`, lower/diag/upper receive ∂F/∂p including the pressure
/// dependence of ρ and η (Newton); otherwise A (Picard, as SOR uses it).
void Assemble(const Grid1D& g, const Reynolds1DInput& in, Reynolds1DWorkspace& ws, bool jacobian);

}  // namespace ringsim::reynolds::detail
