// SPEC §7: radial balance per crank step.
#include "ringsim/cycle/radial_balance.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "ringsim/common/input_error.hpp"

#include "reynolds_input.hpp"
#include "ringsim/reynolds/film_balance.hpp"

namespace ringsim::cycle {
namespace {

void FaceAsperity(const void* model, double h_m, double* load, double* slope) {
  static_cast<const ConjunctionModel*>(model)->face_asperity_load().Evaluate(h_m, load, slope);
}

/// Film and h_m in one bordered Newton iteration (reynolds/film_balance.hpp);
/// false when not applicable or not converged (the caller then iterates
/// on h_m with separate Reynolds solves, as before).
bool SolveCombined(const ConjunctionModel& model, const ConjunctionCondition& c,
                   double applied_N_per_m, double h_guess_m, ConjunctionWorkspace& ws,
                   BalanceSummary& s) {
  if (model.two_d()) return false;  // the bordered Newton is 1D (film_balance.hpp)
  const CycleOptions& opt = model.problem().cycle;
  const auto& g = model.grid();
  const int n = g.nodes();
  ws.h_node_m.resize(n);
  ws.h_face_m.resize(n - 1);
  const auto in = detail::ReynoldsInput<reynolds::Reynolds1DInput>(c, ws);
  reynolds::FilmLoadBalance bal;
  bal.s_node_m = model.profile_node_m();
  bal.s_face_m = model.profile_face_m();
  bal.applied_N_per_m = applied_N_per_m;
  bal.min_film_m = opt.min_film_m;
  bal.max_film_m = opt.max_film_m;
  bal.load_tolerance = opt.load_tolerance;
  bal.asperity = &FaceAsperity;
  bal.asperity_context = &model;
  const double h = std::clamp(h_guess_m, opt.min_film_m, opt.max_film_m);
  // Warm start moved along dp/dh_m of the last solve, as SolveConjunctionLoads.
  const double p_cav = model.problem().reynolds.cavitation_pressure_Pa;
  const double dh = h - ws.last_h_min_m;
  if (ws.last_h_min_m > 0.0 && std::abs(dh) <= 0.25 * ws.last_h_min_m)
    reynolds::PredictUniformShift(dh, p_cav, ws.reynolds);
  const auto r = reynolds::SolveReynoldsWithLoad(g, model.oil(), model.problem().reynolds, in,
                                                 ws.h_node_m, ws.h_face_m, h, bal, ws.reynolds);
  if (!r.applicable) return false;
  s.reynolds_solves += r.evaluations;
  ws.last_h_min_m = r.h_min_m;
  if (!r.converged) return false;
  s.converged = true;
  s.h_min_m = r.h_min_m;
  s.relative_residual = r.relative_residual;
  s.iterations = r.evaluations;
  s.loads.film_N_per_m = r.film_N_per_m;
  s.loads.film_gauge_N_per_m = r.film_gauge_N_per_m;
  s.loads.asperity_N_per_m = r.asperity_N_per_m;
  s.loads.slope_N_per_m2 = r.slope_N_per_m2;
  s.loads.reynolds = r.reynolds;
  return true;
}

/// Forgets every warm start of the film solvers (pressures, θ, cavitated
/// sets): the next solve starts cold, from the Swift–Stieber solution.
void ForgetWarmStarts(ConjunctionWorkspace& ws) {
  ws.reynolds.warm = false;
  ws.jfo.warm = false;
  ws.reynolds2d.warm = false;
  ws.jfo2d.warm = false;
  ws.last_h_min_m = 0.0;  // no dp/dh_m prediction from the failed state
}

enum class FilmSolve { kOk, kNonFinite, kNotConverged, kThrew };

/// The film solve at h with the guards of issue 9: a warm start far from
/// the solution (a flow reversal, a jump of the bracket) can cycle the
/// active set or leave a singular step, so before reporting a failure the
/// same h_m is solved again from a cold start. kNonFinite: the pressures
/// overflowed (NaN or infinite loads or residual), which the piezoviscous
/// laws do when the film is far too thin for the load; the caller then
/// moves up the bracket. kThrew: the film solver threw a SolverError (a
/// singular factorisation), its text in *error.
FilmSolve SolveLoadsGuarded(const ConjunctionModel& model, const ConjunctionCondition& c, double h,
                            ConjunctionWorkspace& ws, BalanceSummary& s, std::string* error) {
  auto attempt = [&]() {
    try {
      s.loads = SolveConjunctionLoads(model, c, h, /*want_slope=*/true, ws);
    } catch (const SolverError& e) {
      s.loads = ConjunctionLoads{};
      *error = e.what();
      return FilmSolve::kThrew;
    }
    s.reynolds_solves += s.loads.solves;
    const ConjunctionLoads& l = s.loads;
    if (!std::isfinite(l.film_N_per_m) || !std::isfinite(l.asperity_N_per_m) ||
        !std::isfinite(l.reynolds.change))
      return FilmSolve::kNonFinite;
    return l.reynolds.converged ? FilmSolve::kOk : FilmSolve::kNotConverged;
  };
  if (attempt() == FilmSolve::kOk) return FilmSolve::kOk;
  ForgetWarmStarts(ws);
  ++s.fallbacks;
  return attempt();
}

}  // namespace

BalanceSummary SolveRadialBalance(const ConjunctionModel& model, const ConjunctionCondition& c,
                                  double applied_N_per_m, double h_guess_m,
                                  ConjunctionWorkspace& ws) {
  const CycleOptions& opt = model.problem().cycle;
  BalanceSummary s;
  // A starved inlet's trapped gas (jfo1d.hpp inlet_gas) is carried between
  // the film solves of this balance, so that the load is one function of
  // h_m (a return to an h_m finds the same state), and found afresh at each
  // crank step.
  ws.jfo.ForgetInletGas();
  ws.jfo2d.ForgetInletGas();
  if (SolveCombined(model, c, applied_N_per_m, h_guess_m, ws, s)) return s;
  // The total load W(h) decreases monotonically with h: a residual > 0
  // means the film is too thin. The bracket [lo, hi] always holds the root.
  double lo = opt.min_film_m, hi = opt.max_film_m;
  double h = std::clamp(h_guess_m, lo, hi);
  constexpr int kMaxHalvings = 4;
  int halvings = 0;
  double h_ok = 0.0;  // the last h_m whose film solve converged (0: none yet)
  double last_residual = 0.0;  // relative load residual of the last converged solve (0: none yet)
  for (int it = 1; it <= opt.max_balance_iterations; ++it) {
    std::string error;
    const FilmSolve solved = SolveLoadsGuarded(model, c, h, ws, s, &error);
    s.iterations = it;
    s.h_min_m = h;
    if (solved == FilmSolve::kNonFinite) {
      // Finite pressures were not found at this h_m even from a cold start:
      // the film is too thin for the rheology (exp(αp) overflows long before
      // the load balances). Treat it as "too thin", move up the bracket.
      lo = h;
      s.relative_residual = INFINITY;
      if (hi / lo < 1.0 + 1e-14) break;
      h = std::sqrt(lo * hi);
      continue;
    }
    if ((solved == FilmSolve::kThrew || solved == FilmSolve::kNotConverged) && h_ok > 0.0 &&
        halvings < kMaxHalvings && std::abs(std::log(h / h_ok)) > 1e-3) {
      // Step halving: the step from the last h_m whose film solved led to
      // one where it does not (a front that cycles, a singular step); go
      // back half the way (in ln h_m) and iterate on from there.
      ++halvings;
      ++s.fallbacks;
      h = std::sqrt(h * h_ok);
      continue;
    }
    if (solved == FilmSolve::kThrew) {
      std::ostringstream os;
      os << "film solver failed at h_m = " << h << " m (also from a cold start): " << error
         << "; radial balance iteration " << it << ", relative load residual of the last solve "
         << s.relative_residual;
      s.message = os.str();
      return s;
    }
    if (solved == FilmSolve::kNotConverged) {
      std::ostringstream os;
      os << "Reynolds solver did not converge at h_m = " << h << " m after "
         << s.loads.reynolds.iterations << " iterations (relative change " << s.loads.reynolds.change
         << "; also from a cold start), radial balance iteration " << it;
      s.message = os.str();
      return s;
    }
    h_ok = h;
    const double residual = s.loads.film_N_per_m + s.loads.asperity_N_per_m - applied_N_per_m;
    s.relative_residual = std::abs(residual) / applied_N_per_m;
    if (s.relative_residual <= opt.load_tolerance) {
      s.converged = true;
      return s;
    }
    if (residual > 0.0) lo = h; else hi = h;
    // Newton step in ln h (the load varies like a power of h), limited to a
    // factor of 4 per iteration; outside the bracket, bisect geometrically.
    double next = std::sqrt(lo * hi);
    const double slope = s.loads.slope_N_per_m2;
    // Newton that overshoots the root from side to side without halving the
    // residual: the load has a kink inside the bracket (a node of a starved
    // inlet or a cavity switching between the two films), so dW/dh_m at
    // either end misses it, and each step lands just inside the other end
    // (robustness sweep, docs/reliability.md). Bisect instead.
    const double relative = residual / applied_N_per_m;
    const bool overshoots = relative * last_residual < 0.0 && std::abs(relative) > 0.5 * std::abs(last_residual);
    last_residual = relative;
    if (slope < 0.0 && std::isfinite(slope) && !overshoots) {
      const double step = std::clamp(-residual / (h * slope), -std::log(4.0), std::log(4.0));
      const double newton = h * std::exp(step);
      if (newton > lo && newton < hi) next = newton;
    }
    if (hi / lo < 1.0 + 1e-14) break;
    h = next;
  }
  std::ostringstream os;
  if (s.h_min_m <= opt.min_film_m * (1.0 + 1e-9))
    os << "the applied load " << applied_N_per_m << " N/m exceeds the film and asperity load at the "
       << "smallest film allowed (solver min film " << opt.min_film_m
       << " m): no radial balance exists (in quasi-static mode only asperities carry load at the "
       << "dead centres); ";
  os << "radial balance not converged after " << s.iterations << " iterations: h_m = " << s.h_min_m
     << " m, relative load residual " << s.relative_residual << " (tolerance " << opt.load_tolerance
     << ")";
  s.message = os.str();
  return s;
}

}  // namespace ringsim::cycle
