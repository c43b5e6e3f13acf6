// SPEC §5: 1D Reynolds with Swift–Stieber cavitation as an LCP.
#include "ringsim/reynolds/reynolds1d.hpp"

#include <algorithm>
#include <cmath>

#include "ringsim/common/input_error.hpp"
#include "ringsim/reynolds/film_balance.hpp"
#include "assembly.hpp"
#include "projected_tridiagonal.hpp"
#include "tridiagonal.hpp"

namespace ringsim::reynolds {
namespace {

using detail::Assemble;
using detail::PressureDependent;
using detail::UpdateProperties;
using detail::UpdateThinning;

/// Seed Eq. 20 on pressures relative to p_cav (the seed works in gauge). The
/// denominator is floored at 1 Pa per node so that a film at the cavitation
/// pressure everywhere (dead centre, no squeeze) does not divide by zero.
double RelativeChange(const std::vector<double>& p, const std::vector<double>& p_prev,
                      double p_cav) {
  double num = 0.0, den = 0.0;
  const int n = static_cast<int>(p.size());
  for (int i = 1; i + 1 < n; ++i) {
    num += std::abs(p[i] - p_prev[i]);
    den += std::abs(p[i] - p_cav);
  }
  return num / std::max(den, 1.0 * (n - 2));
}

/// The natural residual r_i = min(p_i − p_cav, F_i/A_ii) [Pa] of the
/// current iterate (zero at a solution) against the tolerance, and the
/// active-set rule for the next set: node i is cavitated when
/// F_i > A_ii (p_i − p_cav) (degenerate nodes, p = p_cav and F = 0, may flip
/// in roundoff without harm).
struct ResidualTest {
  int active = 0;        ///< interior nodes the rule marks cavitated
  double scale = 0.0;    ///< pressure scale of the tolerance [Pa]
  double gap_sum = 0.0;  ///< Σ|p − p_cav|, Eq. 20's denominator [Pa]
  bool finite = true;    ///< no NaN or infinity in p or F
  bool within = false;   ///< max|r_i| ≤ tolerance × scale
};

/// `scale0`: the floor of the pressure scale, which grows to max|p − p_cav|.
/// A_ii > 0, so |r_i| ≤ T ⇔ |min(A_ii (p_i − p_cav), F_i)| ≤ T A_ii: the
/// test needs no division, and stops at the first node that fails it.
ResidualTest TestResidual(Reynolds1DWorkspace& ws, int n, double p_cav, double scale0,
                          double tolerance) {
  ResidualTest t;
  t.scale = scale0;
  double probe = 0.0;  // stays 0 unless a NaN or infinity passes through
  double p_max = 0.0;  // largest absolute pressure [Pa]
  for (int i = 1; i + 1 < n; ++i) {
    const double gap = ws.p_Pa[i] - p_cav;
    const double F = ws.residual[i];
    probe += 0.0 * gap + 0.0 * F;
    p_max = std::max(p_max, std::abs(ws.p_Pa[i]));
    t.scale = std::max(t.scale, std::abs(gap));
    t.gap_sum += std::abs(gap);
    ws.cavitated[i] = F > ws.a_diag[i] * gap ? 1 : 0;
    t.active += ws.cavitated[i];
  }
  // Not finite, or diverging towards an overflow (detail::kDivergedPressure_Pa).
  t.finite = probe == 0.0 && p_max <= detail::kDivergedPressure_Pa;
  if (!t.finite) return t;
  const double limit = tolerance * t.scale;
  t.within = true;
  for (int i = 1; i + 1 < n && t.within; ++i) {
    const double a = ws.a_diag[i];
    t.within = std::abs(std::min(a * (ws.p_Pa[i] - p_cav), ws.residual[i])) <= limit * a;
  }
  return t;
}

/// p += δ (ws.scratch) on the interior; returns Σ|δ|, Eq. 20's numerator.
/// After a direct step (`projected`), a node the step put on its bound
/// δ = p_cav − p is set to p_cav itself, which p + (p_cav − p) can miss by
/// an ulp: the node properties evaluated at p_cav then stay valid there.
double ApplyStep(Reynolds1DWorkspace& ws, int n, bool projected, double p_cav) {
  double sum = 0.0;
  for (int i = 1; i + 1 < n; ++i) {
    const double d = ws.scratch[i];
    ws.p_Pa[i] = projected && d == ws.t_bound[i] ? p_cav : ws.p_Pa[i] + d;
    sum += std::abs(d);
  }
  return sum;
}

void InitialGuess(const Reynolds1DInput& in, double p_cav, Reynolds1DWorkspace& ws) {
  const int n = static_cast<int>(ws.p_Pa.size());
  const double inv_span = 1.0 / (n - 1);
  for (int i = 0; i < n; ++i) {
    const double s = i * inv_span;
    ws.p_Pa[i] = std::max(p_cav, (1.0 - s) * in.p_combustion_Pa + s * in.p_crankcase_Pa);
  }
}

/// The split nodes of a direct complementarity step (projected_tridiagonal.hpp)
/// for the cavitated set of the current iterate, one per block, into
/// ws.splits; returns the number of blocks (0: the set is empty). A block's
/// split is its most strongly cavitated node (largest F_i/A_ii − (p_i − p_cav)),
/// the most likely to stay cavitated — except after a block with cavitated
/// nodes right of its split, where the next block's first node is taken so
/// that the segment between them has active nodes on one side only (the
/// segments are one-sided problems; ws.split_free_left says which way).
int FindSplits(Reynolds1DWorkspace& ws, int n, double p_cav) {
  int blocks = 0;
  bool active_right_of_split = false;  // of the previous block
  for (int i = 1; i + 1 < n; ++i) {
    if (!ws.cavitated[i]) continue;
    const int first = i;
    while (i + 2 < n && ws.cavitated[i + 1]) ++i;
    const int last = i;
    int split = first;
    if (blocks > 0 && active_right_of_split) {
      ws.split_free_left[blocks] = 0;  // segment: cavitated, then free toward this block
    } else {
      double depth = -INFINITY;
      for (int k = first; k <= last; ++k) {
        const double d = ws.residual[k] / ws.a_diag[k] - (ws.p_Pa[k] - p_cav);
        if (d > depth) depth = d, split = k;
      }
      if (blocks > 0) ws.split_free_left[blocks] = 1;  // free, then cavitated toward the split
    }
    ws.splits[blocks++] = split;
    active_right_of_split = split < last;
  }
  return blocks;
}

/// SolveProjectedStep with the second right-hand side ws.b_rhs, whose
/// solution for the active set found goes into ws.dp_dh.
void SolveProjectedStep2(Reynolds1DWorkspace& ws, int n, int blocks) {
  if (blocks == 1)
    detail::SolveSplitProjected2(ws.t_lower, ws.t_diag, ws.t_upper, ws.t_rhs, ws.b_rhs, ws.t_bound, 1,
                                 n - 2, ws.splits[0], ws.scratch, ws.dp_dh);
  else
    detail::SolveMultiSplitProjected2(ws.t_lower, ws.t_diag, ws.t_upper, ws.t_rhs, ws.b_rhs, ws.t_bound,
                                      1, n - 2, ws.splits, ws.split_free_left, blocks, ws.scratch,
                                      ws.dp_dh);
}

/// The Newton step J δ = −F on all interior rows into ws.scratch; returns
/// the node where p + δ is lowest if that is below p_cav, else −1.
int UnconstrainedStep(Reynolds1DWorkspace& ws, int n, double p_cav) {
  for (int i = 1; i + 1 < n; ++i) {
    ws.t_lower[i] = ws.lower[i];
    ws.t_upper[i] = ws.upper[i];
    ws.t_diag[i] = ws.diag[i];
    ws.t_rhs[i] = -ws.residual[i];
  }
  ws.t_lower[1] = 0.0;
  ws.t_upper[n - 2] = 0.0;
  detail::SolveTridiagonal(ws.t_lower, ws.t_diag, ws.t_upper, ws.t_rhs, 1, n - 2, ws.scratch);
  int lowest = -1;
  double gap = 0.0;
  for (int i = 1; i + 1 < n; ++i) {
    const double g = ws.p_Pa[i] + ws.scratch[i] - p_cav;
    if (g < gap) gap = g, lowest = i;
  }
  return lowest;
}

/// UnconstrainedStep for the matrix A of the last assembly (no Newton
/// terms): with face fluxes g_f = k_f (p_{f+1} − p_f)/dx, row i reads
/// g_{i−1} − g_i = b_i, so g_f = g_0 − Σ_{i≤f} b_i, and the edge pressures
/// fix g_0 through p_{n−1} − p_0 = Σ_f g_f dx/k_f. Prefix sums instead of a
/// Thomas solve, whose chain of divisions is the latency of a cold start's
/// first step.
int UnconstrainedPicardStep(const Grid1D& g, Reynolds1DWorkspace& ws, int n, double p_cav) {
  const double dx = g.dx_m;
  double resistance = 0.0, weighted = 0.0, cumulative = 0.0;  // Σ dx/k, Σ B_f dx/k, B_f
  for (int f = 0; f + 1 < n; ++f) {
    if (f > 0) cumulative += ws.rhs[f];
    const double r = dx / ws.k_face[f];
    ws.t_bound[f] = r;  // scratch: dx/k_f
    resistance += r;
    weighted += cumulative * r;
  }
  const double g0 = (ws.p_Pa[n - 1] - ws.p_Pa[0] + weighted) / resistance;
  int lowest = -1;
  double gap = 0.0, p = ws.p_Pa[0], flux = g0;
  for (int i = 1; i + 1 < n; ++i) {
    p += flux * ws.t_bound[i - 1];
    flux -= ws.rhs[i];
    ws.scratch[i] = p - ws.p_Pa[i];
    if (p - p_cav < gap) gap = p - p_cav, lowest = i;
  }
  return lowest;
}

/// The direct step on rows [1, n−2] with the splits of FindSplits: one
/// block by the interleaved two-sided solve, several segment by segment.
void SolveProjectedStep(Reynolds1DWorkspace& ws, int n, int blocks) {
  if (blocks == 1)
    detail::SolveSplitProjected(ws.t_lower, ws.t_diag, ws.t_upper, ws.t_rhs, ws.t_bound, 1, n - 2,
                                ws.splits[0], ws.scratch);
  else
    detail::SolveMultiSplitProjected(ws.t_lower, ws.t_diag, ws.t_upper, ws.t_rhs, ws.t_bound, 1, n - 2,
                                     ws.splits, ws.split_free_left, blocks, ws.scratch);
}

/// Semismooth Newton / primal–dual active-set method (Hintermüller, Ito &
/// Kunisch 2002) on the natural residual min(p − p_cav, F(p)/A_ii): node i
/// is cavitated when F_i > A_ii (p_i − p_cav). For a fixed set and constant
/// ρ, η one tridiagonal solve is exact; with pressure-dependent ρ(p), η(p)
/// the same step is a Newton step on the full nonlinear residual (the
/// Jacobian stays tridiagonal), so both converge in the same loop.
Reynolds1DSummary SolveActiveSet(const Grid1D& g, const lubricant::Lubricant& oil,
                                 const ReynoldsOptions& opt, const Reynolds1DInput& in,
                                 bool cold, Reynolds1DWorkspace& ws) {
  const int n = g.nodes();
  const double p_cav = opt.cavitation_pressure_Pa;
  const bool nonlinear = PressureDependent(oil);
  const lubricant::IsothermalOil iso = oil.AtTemperature(in.temperature_K);
  UpdateThinning(oil, in, ws);
  detail::BeginProperties(oil, iso, ws);
  Reynolds1DSummary s;
  bool have_previous = false;  // a step has been taken
  bool picard = !nonlinear;    // lower/diag/upper hold A itself (no Newton terms)
  double step_sum = 0.0;       // Σ|δ| of the last step
  // From a cold start the cavitated set's edge can move one node per side
  // per iteration, so the limit grows with the grid; warm starts need 1–3.
  const int limit = std::max(opt.max_iterations, n);
  // The direct step assumes an M-matrix; the Newton Jacobian of a strongly
  // pressure-dependent rheology may not be one, so after a few iterations
  // without convergence the plain active-set steps take over (they converge
  // from anywhere, if slowly).
  constexpr int kProjectedIterations = 8;
  for (int it = 0; it < limit; ++it) {
    const bool projected_steps = it < kProjectedIterations;
    if (it == 0 || nonlinear) {
      // From the linear guess the first step only has to find the
      // cavitated zone; the guess's pressures (between the edge values) are
      // nowhere near the film's, so ρ and η per node would be no better
      // than the oil at p_cav, evaluated once — and valid as they stand at
      // the nodes that step leaves cavitated.
      // With uniform properties the Newton terms would only carry the
      // guess's gradients: the first step is a Picard one, on A itself.
      const bool uniform = it == 0 && cold && nonlinear;
      if (uniform)
        detail::UniformProperties(iso, p_cav, ws);
      else
        UpdateProperties(iso, ws);
      picard = uniform || !nonlinear;
      Assemble(g, in, ws, /*jacobian=*/!picard);
    } else {
      for (int i = 1; i + 1 < n; ++i)
        ws.residual[i] = ws.diag[i] * ws.p_Pa[i] + ws.lower[i] * ws.p_Pa[i - 1] +
                         ws.upper[i] * ws.p_Pa[i + 1] - ws.rhs[i];
    }
    // Convergence on the natural residual (TestResidual). Pressure scale
    // of the tolerance: the film's gauge range, floored at 1 % of the
    // absolute level so that roundoff of absolute pressures (~1e5 Pa)
    // cannot stall the test.
    const double scale0 = std::max({std::abs(in.p_combustion_Pa - in.p_crankcase_Pa),
                                    1e-2 * std::max({p_cav, in.p_combustion_Pa, in.p_crankcase_Pa}), 1.0});
    const ResidualTest test = TestResidual(ws, n, p_cav, scale0, std::max(opt.tolerance, 1e-11));
    // Divergence check (issue 9): a NaN or infinity in p or F never turns
    // back into a solution; stop now and report it, instead of iterating to
    // the cap on NaN (the radial balance then takes the film as too thin).
    if (!test.finite) {
      s.change = INFINITY;
      s.iterations = it;
      s.converged = false;
      return s;
    }
    const int active = test.active;
    const double scale = test.scale;
    // Eq. 20 for the report: the last step against the new pressures.
    s.change = have_previous ? step_sum / std::max(test.gap_sum, 1.0 * (n - 2)) : 1.0;
    s.active_nodes = active;
    s.iterations = it;
    if (have_previous && test.within) {
      // Report the set of the converged solution, not the roundoff flips.
      s.active_nodes = 0;
      for (int i = 1; i + 1 < n; ++i) {
        ws.cavitated[i] = ws.p_Pa[i] - p_cav <= 1e-9 * scale ? 1 : 0;
        s.active_nodes += ws.cavitated[i];
      }
      s.converged = true;
      return s;
    }
    // Newton step δ. Dirichlet edges: δ = 0.
    have_previous = true;
    int blocks = projected_steps ? FindSplits(ws, n, p_cav) : 0;
    if (projected_steps && active == 0) {
      // Nothing cavitated (a cold start from the linear guess): the
      // unconstrained Newton step, the active-set step for an empty set,
      // shows where the film would fall below p_cav; its lowest node seeds
      // one block for the direct step, which then finds the whole zone at
      // once (an active-set iteration from the unconstrained step's
      // negative region needs a few more assemblies).
      const int lowest = picard ? UnconstrainedPicardStep(g, ws, n, p_cav) : UnconstrainedStep(ws, n, p_cav);
      if (lowest < 0) {
        step_sum = ApplyStep(ws, n, false, p_cav);
        s.iterations = it + 1;
        continue;
      }
      ws.splits[0] = lowest;
      blocks = 1;
    }
    if (blocks > 0) {
      // Solve the linearised complementarity problem p + δ ≥ p_cav,
      // F + J δ ≥ 0 directly, which places both edges of every cavitated
      // block at once (projected_tridiagonal.hpp).
      for (int i = 1; i + 1 < n; ++i) {
        ws.t_lower[i] = ws.lower[i];
        ws.t_upper[i] = ws.upper[i];
        ws.t_diag[i] = ws.diag[i];
        ws.t_rhs[i] = -ws.residual[i];
        ws.t_bound[i] = p_cav - ws.p_Pa[i];
      }
      ws.t_lower[1] = 0.0;
      ws.t_upper[n - 2] = 0.0;
      SolveProjectedStep(ws, n, blocks);
      step_sum = ApplyStep(ws, n, true, p_cav);
      s.iterations = it + 1;
      continue;
    }
    // Active-set step: cavitated rows pin p + δ = p_cav, free rows J δ = −F.
    for (int i = 1; i + 1 < n; ++i) {
      if (ws.cavitated[i]) {
        ws.t_lower[i] = ws.t_upper[i] = 0.0;
        ws.t_diag[i] = 1.0;
        ws.t_rhs[i] = p_cav - ws.p_Pa[i];
      } else {
        ws.t_lower[i] = ws.lower[i];
        ws.t_upper[i] = ws.upper[i];
        ws.t_diag[i] = ws.diag[i];
        ws.t_rhs[i] = -ws.residual[i];
      }
    }
    ws.t_lower[1] = 0.0;
    ws.t_upper[n - 2] = 0.0;
    detail::SolveTridiagonal(ws.t_lower, ws.t_diag, ws.t_upper, ws.t_rhs, 1, n - 2, ws.scratch);
    step_sum = ApplyStep(ws, n, false, p_cav);
    s.iterations = it + 1;
  }
  s.converged = false;
  return s;
}

/// The seed's method: Gauss–Seidel with over-relaxation γ (Eq. 19),
/// projected onto p ≥ p_cav after each node update (Swift–Stieber), ρ and η
/// refreshed every sweep, stopped by the relative change of Eq. 20.
Reynolds1DSummary SolveSor(const Grid1D& g, const lubricant::Lubricant& oil,
                           const ReynoldsOptions& opt, const Reynolds1DInput& in,
                           Reynolds1DWorkspace& ws) {
  const int n = g.nodes();
  const double p_cav = opt.cavitation_pressure_Pa;
  const double w = opt.sor_relaxation;
  const bool nonlinear = PressureDependent(oil);
  const lubricant::IsothermalOil iso = oil.AtTemperature(in.temperature_K);
  UpdateThinning(oil, in, ws);
  detail::BeginProperties(oil, iso, ws);
  Reynolds1DSummary s;
  for (int sweep = 0; sweep < opt.sor_max_sweeps; ++sweep) {
    if (sweep == 0 || nonlinear) {
      UpdateProperties(iso, ws);
      Assemble(g, in, ws, /*jacobian=*/false);
    }
    ws.p_prev = ws.p_Pa;
    for (int i = 1; i + 1 < n; ++i) {
      const double gs = (ws.rhs[i] - ws.lower[i] * ws.p_Pa[i - 1] - ws.upper[i] * ws.p_Pa[i + 1]) /
                        ws.diag[i];
      ws.p_Pa[i] = std::max(p_cav, (1.0 - w) * ws.p_Pa[i] + w * gs);
    }
    s.change = RelativeChange(ws.p_Pa, ws.p_prev, p_cav);
    s.iterations = sweep + 1;
    if (!std::isfinite(s.change)) break;  // diverged (issue 9): not converged, reported as such
    if (s.change <= opt.sor_tolerance) {
      s.converged = true;
      break;
    }
  }
  s.active_nodes = 0;
  for (int i = 1; i + 1 < n; ++i) {
    ws.cavitated[i] = ws.p_Pa[i] <= p_cav ? 1 : 0;
    s.active_nodes += ws.cavitated[i];
  }
  return s;
}

}  // namespace

void Reynolds1DWorkspace::Resize(int nodes) {
  if (static_cast<int>(p_Pa.size()) == nodes) return;
  for (auto* v : {&p_Pa, &rho_kg_m3, &eta_Pa_s, &drho_dp, &dlneta_dp, &thinning, &residual, &a_diag, &lower,
                  &diag, &upper, &rhs, &t_diag, &t_rhs, &t_upper, &p_prev, &t_lower, &t_bound, &scratch,
                  &rho_over_eta, &d_rho_over_eta_dp, &p_properties_Pa, &dp_dh, &b_sensitivity, &b_step,
                  &b_rhs})
    v->assign(nodes, 0.0);
  properties_valid = false;
  dp_dh_valid = false;
  k_face.assign(nodes - 1, 0.0);
  couette_face.assign(nodes - 1, 0.0);
  half_cube_face.assign(nodes - 1, 0.0);
  cavitated.assign(nodes, 0);
  splits.assign(nodes, 0);
  split_free_left.assign(nodes, 0);
  warm = false;
}

Reynolds1DSummary SolveReynolds1D(const Grid1D& grid, const lubricant::Lubricant& oil,
                                  const ReynoldsOptions& options, const Reynolds1DInput& input,
                                  Reynolds1DWorkspace& ws) {
  const int n = grid.nodes();
  if (static_cast<int>(input.h_node_m.size()) != n ||
      static_cast<int>(input.h_face_m.size()) != n - 1 ||
      (input.dt_s > 0.0 && static_cast<int>(input.rho_h_old_kg_m2.size()) != n))
    throw SolverError("SolveReynolds1D: film arrays do not match the grid");
  ws.Resize(n);
  const bool cold = !ws.warm;
  if (cold) InitialGuess(input, options.cavitation_pressure_Pa, ws);
  ws.p_Pa[0] = input.p_combustion_Pa;
  ws.p_Pa[n - 1] = input.p_crankcase_Pa;
  ws.cavitated[0] = ws.cavitated[n - 1] = 0;
  const Reynolds1DSummary s = options.method == Method::kSor
                                  ? SolveSor(grid, oil, options, input, ws)
                                  : SolveActiveSet(grid, oil, options, input, cold, ws);
  ws.warm = s.converged;
  ws.dp_dh_valid = false;  // p is new
  return s;
}

double FaceMassFlux(const Grid1D& grid, const Reynolds1DWorkspace& ws, int f) {
  return ws.couette_face[f] - ws.k_face[f] * (ws.p_Pa[f + 1] - ws.p_Pa[f]) / grid.dx_m;
}

namespace {

/// −∂F_i/∂h_m at node i for a uniform film shift, ρ and η held (k ∝ h³ →
/// dk/dh = 3k/h; Couette u ρ h → u ρ; squeeze dx ρ h/dt → dx ρ/dt).
struct FilmShiftDerivative {
  FilmShiftDerivative(const Grid1D& g, const Reynolds1DInput& in, const Reynolds1DWorkspace& ws)
      : in(in), ws(ws), inv_dx(1.0 / g.dx_m), squeeze(in.dt_s > 0.0),
        squeeze_factor(squeeze ? g.dx_m / in.dt_s : 0.0) {}
  double operator()(int i) const {
    const auto& p = ws.p_Pa;
    // dk/dh = 3k/h = ½((ρ/η)_f + (ρ/η)_{f+1}) h²/4, without a division.
    auto dk = [&](int f) {
      const double h = in.h_face_m[f];
      return 0.125 * (ws.rho_over_eta[f] + ws.rho_over_eta[f + 1]) * h * h;
    };
    auto rho_face = [&](int f) { return 0.5 * (ws.rho_kg_m3[f] + ws.rho_kg_m3[f + 1]); };
    double db = -in.entrainment_m_s * (rho_face(i) - rho_face(i - 1));
    if (squeeze) db -= squeeze_factor * ws.rho_kg_m3[i];
    const double dA_p = (dk(i - 1) * (p[i] - p[i - 1]) + dk(i) * (p[i] - p[i + 1])) * inv_dx;
    return db - dA_p;
  }
  const Reynolds1DInput& in;
  const Reynolds1DWorkspace& ws;
  double inv_dx;
  bool squeeze;
  double squeeze_factor;
};

}  // namespace

double LoadSensitivity(const Grid1D& g, const Reynolds1DInput& in, Reynolds1DWorkspace& ws) {
  // J dp/dh_m = −∂F/∂h_m at the converged p and active set.
  const int n = g.nodes();
  const double dx = g.dx_m;
  const FilmShiftDerivative minus_dF_dh(g, in, ws);
  for (int i = 1; i + 1 < n; ++i) {
    if (ws.cavitated[i]) {
      ws.t_diag[i] = 1.0;
      ws.t_rhs[i] = 0.0;
      ws.t_upper[i] = 0.0;
      ws.t_lower[i] = 0.0;
      continue;
    }
    ws.t_diag[i] = ws.diag[i];
    ws.t_rhs[i] = minus_dF_dh(i);
    ws.t_upper[i] = ws.upper[i];
    ws.t_lower[i] = ws.lower[i];
  }
  ws.t_lower[1] = 0.0;
  ws.t_upper[n - 2] = 0.0;
  std::vector<double>& dp = ws.scratch;
  dp[0] = dp[n - 1] = 0.0;
  detail::SolveTridiagonal(ws.t_lower, ws.t_diag, ws.t_upper, ws.t_rhs, 1, n - 2, dp);
  double dW = 0.0;
  for (int i = 1; i + 1 < n; ++i) dW += dp[i] * dx;  // edges have dp = 0 (trapezoid)
  ws.dp_dh = dp;
  ws.dp_dh_valid = true;
  return dW;
}

void PredictUniformShift(double dh_m, double p_cav, Reynolds1DWorkspace& ws) {
  if (!ws.warm || !ws.dp_dh_valid) return;
  const int n = static_cast<int>(ws.p_Pa.size());
  for (int i = 1; i + 1 < n; ++i)
    if (!ws.cavitated[i]) ws.p_Pa[i] = std::max(p_cav, ws.p_Pa[i] + dh_m * ws.dp_dh[i]);
  ws.dp_dh_valid = false;
}


FilmLoadResult SolveReynoldsWithLoad(const Grid1D& g, const lubricant::Lubricant& oil,
                                     const ReynoldsOptions& opt, const Reynolds1DInput& in,
                                     std::vector<double>& h_node, std::vector<double>& h_face,
                                     double h_guess_m, const FilmLoadBalance& bal,
                                     Reynolds1DWorkspace& ws) {
  FilmLoadResult r;
  const int n = g.nodes();
  // Swift–Stieber only: the JFO film (jfo1d.hpp) has its own unknowns (θ)
  // and inputs, and its own bordered iteration (SolveJfo1DWithLoad).
  if (opt.method != Method::kLcp || opt.cavitation != Cavitation::kSwiftStieber ||
      oil.spec().shear_thinning || bal.asperity == nullptr ||
      !(bal.applied_N_per_m > 0.0)) {
    r.applicable = false;
    return r;
  }
  if (static_cast<int>(h_node.size()) != n || static_cast<int>(h_face.size()) != n - 1 ||
      in.h_node_m.data() != h_node.data() || in.h_face_m.data() != h_face.data() ||
      (in.dt_s > 0.0 && static_cast<int>(in.rho_h_old_kg_m2.size()) != n))
    throw SolverError("SolveReynoldsWithLoad: film arrays do not match the grid");
  ws.Resize(n);
  const double p_cav = opt.cavitation_pressure_Pa;
  if (!ws.warm) InitialGuess(in, p_cav, ws);
  ws.p_Pa[0] = in.p_combustion_Pa;
  ws.p_Pa[n - 1] = in.p_crankcase_Pa;
  ws.cavitated[0] = ws.cavitated[n - 1] = 0;
  ws.warm = false;
  ws.dp_dh_valid = false;
  const bool nonlinear = PressureDependent(oil);
  const lubricant::IsothermalOil iso = oil.AtTemperature(in.temperature_K);
  UpdateThinning(oil, in, ws);  // factor 1 (no shear thinning): independent of h
  detail::BeginProperties(oil, iso, ws);
  const double dx = g.dx_m;
  const double p_scale0 = std::max({std::abs(in.p_combustion_Pa - in.p_crankcase_Pa),
                                    1e-2 * std::max({p_cav, in.p_combustion_Pa, in.p_crankcase_Pa}),
                                    1.0});
  double h = std::clamp(h_guess_m, bal.min_film_m, bal.max_film_m);
  double slope = NAN;
  bool have_sensitivity = false;
  constexpr int kProjectedIterations = 8;  // as SolveActiveSet
  for (int it = 0; it < bal.max_iterations; ++it) {
    for (int i = 0; i < n; ++i) h_node[i] = h + bal.s_node_m[i];
    for (int f = 0; f + 1 < n; ++f) h_face[f] = h + bal.s_face_m[f];
    UpdateProperties(iso, ws);
    Assemble(g, in, ws, /*jacobian=*/nonlinear);
    ++r.evaluations;
    // Natural residual and the active-set rule, as SolveActiveSet.
    const ResidualTest test = TestResidual(ws, n, p_cav, p_scale0, std::max(opt.tolerance, 1e-11));
    const int active = test.active;
    const double scale = test.scale;
    double film = 0.5 * (ws.p_Pa[0] + ws.p_Pa[n - 1]);
    for (int i = 1; i + 1 < n; ++i) film += ws.p_Pa[i];
    film *= dx;
    double dw_a;
    const double residual = RecordLoadBalance(bal, h, film, r, &dw_a);
    r.reynolds.iterations = it;
    r.reynolds.active_nodes = active;
    if (!test.finite || !std::isfinite(residual)) break;
    if (test.within && r.relative_residual <= bal.load_tolerance) {
      r.reynolds.active_nodes = 0;
      for (int i = 1; i + 1 < n; ++i) {
        ws.cavitated[i] = ws.p_Pa[i] - p_cav <= 1e-9 * scale ? 1 : 0;
        r.reynolds.active_nodes += ws.cavitated[i];
      }
      double gauge = 0.5 * (ws.p_Pa[0] + ws.p_Pa[n - 1] - 2.0 * p_cav);
      for (int i = 1; i + 1 < n; ++i) gauge += ws.p_Pa[i] - p_cav;
      r.film_gauge_N_per_m = gauge * dx;
      r.slope_N_per_m2 = have_sensitivity ? slope : NAN;
      r.reynolds.converged = true;
      r.converged = true;
      ws.warm = true;
      ws.dp_dh_valid = have_sensitivity;  // dp/dh_m of the last step's active set
      return r;
    }
    // Bordered Newton step: δp = δ0 + y δh, with J δ0 = −F and
    // J y = −∂F/∂h_m on the free rows (cavitated rows pinned: δ0 = p_cav − p,
    // y = 0), one elimination for both. Then the load row
    //   Σ w (δ0 + y δh) + W_a' δh = −residual
    // gives δh. While the cavitated set is one or a few blocks, δ0 is the
    // direct complementarity step at fixed h_m (projected_tridiagonal.hpp),
    // which places the blocks' edges at once, and y belongs to the set that
    // step finds; otherwise δ0 is the active-set step for the current set.
    const FilmShiftDerivative minus_dF_dh(g, in, ws);
    const int blocks = it < kProjectedIterations ? FindSplits(ws, n, p_cav) : 0;
    std::vector<double>& step = blocks > 0 ? ws.scratch : ws.b_step;
    for (int i = 1; i + 1 < n; ++i) {
      const bool pinned = blocks == 0 && ws.cavitated[i];
      ws.t_lower[i] = pinned ? 0.0 : ws.lower[i];
      ws.t_upper[i] = pinned ? 0.0 : ws.upper[i];
      ws.t_diag[i] = pinned ? 1.0 : ws.diag[i];
      ws.t_rhs[i] = pinned ? p_cav - ws.p_Pa[i] : -ws.residual[i];
      ws.b_rhs[i] = pinned ? 0.0 : minus_dF_dh(i);
      ws.t_bound[i] = p_cav - ws.p_Pa[i];
    }
    ws.t_lower[1] = 0.0;
    ws.t_upper[n - 2] = 0.0;
    ws.dp_dh[0] = ws.dp_dh[n - 1] = 0.0;
    if (blocks > 0)
      SolveProjectedStep2(ws, n, blocks);
    else
      detail::SolveTridiagonal2(ws.t_lower, ws.t_diag, ws.t_upper, ws.t_rhs, ws.b_rhs, 1, n - 2,
                                ws.b_step, ws.dp_dh);
    double dW0 = 0.0, dWdh = 0.0;
    for (int i = 1; i + 1 < n; ++i) {
      dW0 += step[i];
      dWdh += ws.dp_dh[i];
    }
    dW0 *= dx;
    slope = dWdh * dx + dw_a;
    have_sensitivity = true;
    if (!std::isfinite(slope) || !(slope < 0.0)) break;  // not a decreasing load: fall back
    // δh with the step limited to a factor of 4 in h_m (as the separate
    // iteration) and to the bounds.
    double h_next = h - (residual + dW0) / slope;
    h_next = std::clamp(h_next, 0.25 * h, 4.0 * h);
    h_next = std::clamp(h_next, bal.min_film_m, bal.max_film_m);
    const double dh = h_next - h;
    for (int i = 1; i + 1 < n; ++i) ws.p_Pa[i] += step[i] + ws.dp_dh[i] * dh;
    if (h_next == h && (h == bal.min_film_m || h == bal.max_film_m) && it > 0) break;  // on a bound
    h = h_next;
  }
  // Not converged: the pressures are a usable warm start if finite.
  bool finite = true;
  for (double v : ws.p_Pa) finite = finite && std::isfinite(v);
  ws.warm = finite;
  if (!finite) ws.properties_valid = false;
  return r;
}

}  // namespace ringsim::reynolds
