// SPEC §7: radial balance per crank step.
#include "ringsim/cycle/radial_balance.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "ringsim/common/input_error.hpp"

#include "conjunction2d.hpp"
#include "reynolds_input.hpp"
#include "ringsim/reynolds/film_balance.hpp"
#include "ringsim/reynolds/options.hpp"

namespace ringsim::cycle {
namespace {

void FaceAsperity(const void* model, double h_m, double* load, double* slope) {
  static_cast<const ConjunctionModel*>(model)->face_asperity_load().Evaluate(h_m, load, slope);
}

/// The balance of a converged bordered iteration.
void RecordCombined(const reynolds::FilmLoadResult& r, BalanceSummary& s) {
  s.converged = true;
  s.h_min_m = r.h_min_m;
  s.relative_residual = r.relative_residual;
  s.iterations = r.evaluations;
  s.loads.film_N_per_m = r.film_N_per_m;
  s.loads.film_gauge_N_per_m = r.film_gauge_N_per_m;
  s.loads.asperity_N_per_m = r.asperity_N_per_m;
  s.loads.slope_N_per_m2 = r.slope_N_per_m2;
  s.loads.reynolds = r.reynolds;
}

/// Film and h_m in one bordered Newton iteration (reynolds/film_balance.hpp);
/// false when not applicable or not converged (the caller then iterates
/// on h_m with separate Reynolds solves, as before).
bool SolveCombined(const ConjunctionModel& model, const ConjunctionCondition& c,
                   double applied_N_per_m, double h_guess_m, ConjunctionWorkspace& ws,
                   BalanceSummary& s) {
  if (model.two_d()) {
    // 2D: JFO only (conjunction2d.hpp SolveFilmWithLoad2D).
    const reynolds::FilmLoadResult r = SolveFilmWithLoad2D(model, c, applied_N_per_m, h_guess_m, ws);
    if (!r.applicable) return false;
    s.reynolds_solves += r.evaluations;
    if (!r.converged) return false;
    RecordCombined(r, s);
    return true;
  }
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
  const bool predict = ws.last_h_min_m > 0.0 && std::abs(dh) <= 0.25 * ws.last_h_min_m;
  reynolds::FilmLoadResult r;
  if (model.problem().reynolds.cavitation == reynolds::Cavitation::kJfo) {
    // JFO, flooded inlet only: a starved inlet's film fraction 2h_s/h
    // depends on h_m (SolveConjunctionLoads), which the bordered Newton
    // iteration does not carry.
    const bool flooded = !(c.supply_film_m > 0.0) || std::abs(c.sliding_m_s) <= kDeadCentreSpeed_m_s;
    if (!flooded || !ws.jfo.warm) return false;
    if (predict) reynolds::JfoPredictUniformShift(dh, p_cav, ws.reynolds, ws.jfo);
    r = reynolds::SolveJfo1DWithLoad(g, model.oil(), model.problem().reynolds, reynolds::Jfo1DInput{in, 1.0},
                                     ws.h_node_m, ws.h_face_m, h, bal, ws.reynolds, ws.jfo);
    if (!r.applicable) return false;
    s.reynolds_solves += r.evaluations;
    // Given up: the workspace is as on entry (predicted), so the separate
    // iteration goes on as without this attempt (its predictor is spent).
    if (!r.converged) return false;
    ws.last_h_min_m = r.h_min_m;
  } else {
    if (predict) reynolds::PredictUniformShift(dh, p_cav, ws.reynolds);
    r = reynolds::SolveReynoldsWithLoad(g, model.oil(), model.problem().reynolds, in, ws.h_node_m,
                                        ws.h_face_m, h, bal, ws.reynolds);
    if (!r.applicable) return false;
    s.reynolds_solves += r.evaluations;
    ws.last_h_min_m = r.h_min_m;
    if (!r.converged) return false;
  }
  RecordCombined(r, s);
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

/// Deepest mean-plane interference the balance may use, as a film ratio:
/// at λ = −3 all but 0.13 % of the asperities touch (F_0(−3) = 0.9987), and
/// Greenwood–Tripp's sparse-contact picture has nothing left to describe.
constexpr double kMostNegativeLambda = -3.0;

/// The balance's bracket between a diverged film (lo) and a converged one
/// that carries too little (hi) counts as the rheology's limit once it is
/// this narrow (relative): the film solver's divergence is decided by its
/// iterates, so the limit is only sharp to about this much.
constexpr double kRheologyLimitWidth = 1e-3;

/// The fallback of SolveRadialBalance when the load exceeds what film and
/// asperities carry at the smallest film allowed, h_floor: the film stays at h_floor and the asperities' mean planes come closer by
/// δ, so they carry W_a(h_floor − δ) (Greenwood–Tripp at λ < 0; docs/theory.md,
/// "Mean-plane interference"). W_a grows monotonically with δ, so δ follows
/// from the asperity load alone by safeguarded Newton, without film solves;
/// one film solve at the end leaves the workspace consistent for the outputs.
/// False when a film solve fails or even λ = −3 falls short (s.message then
/// says by how much; the caller adds the rest of the report).
bool SolveWithInterference(const ConjunctionModel& model, const ConjunctionCondition& c,
                           double applied_N_per_m, double h_floor_m, ConjunctionWorkspace& ws,
                           BalanceSummary& s) {
  const CycleOptions& opt = model.problem().cycle;
  const double sigma = model.asperity().sigma_m();
  if (!model.asperity().spec().enabled || !(sigma > 0.0)) return false;
  ws.asperity_interference_m = 0.0;
  std::string error;
  if (SolveLoadsGuarded(model, c, h_floor_m, ws, s, &error) != FilmSolve::kOk) return false;
  ++s.iterations;
  const double carried_by_film = s.loads.film_N_per_m;
  const double target = applied_N_per_m - carried_by_film;  // what the asperities must carry
  double slope = 0.0;
  auto asperity = [&](double delta) { return AsperityLoad_N_per_m(model, c, h_floor_m, delta, &slope); };
  double lo = 0.0, hi = h_floor_m - kMostNegativeLambda * sigma;  // δ bracket
  if (!(asperity(hi) >= target)) {
    std::ostringstream os;
    os << "the asperities carry " << asperity(hi) << " N/m at the deepest mean-plane interference "
       << "allowed (lambda = " << kMostNegativeLambda << "), short of the " << target
       << " N/m the film leaves (applied load " << applied_N_per_m << " N/m); ";
    s.message = os.str();
    return false;
  }
  double delta = 0.5 * (lo + hi);
  for (int it = 1; it <= opt.max_balance_iterations; ++it) {
    const double residual = asperity(delta) - target;  // grows with δ
    if (std::abs(residual) <= 0.1 * opt.load_tolerance * applied_N_per_m) break;
    if (residual > 0.0) hi = delta; else lo = delta;
    const double d_residual = -slope;  // dW_a/dδ = −dW_a/dh
    double next = 0.5 * (lo + hi);
    if (d_residual > 0.0 && std::isfinite(d_residual)) {
      const double newton = delta - residual / d_residual;
      if (newton > lo && newton < hi) next = newton;
    }
    if (hi - lo <= 1e-15 * hi) break;
    delta = next;
  }
  ws.asperity_interference_m = delta;
  if (SolveLoadsGuarded(model, c, h_floor_m, ws, s, &error) != FilmSolve::kOk) {
    ws.asperity_interference_m = 0.0;
    return false;
  }
  ++s.iterations;
  const double residual = s.loads.film_N_per_m + s.loads.asperity_N_per_m - applied_N_per_m;
  s.relative_residual = std::abs(residual) / applied_N_per_m;
  s.h_min_m = h_floor_m;
  s.interference_m = delta;
  s.converged = s.relative_residual <= opt.load_tolerance;
  if (!s.converged) ws.asperity_interference_m = 0.0;
  return s.converged;
}

}  // namespace

BalanceSummary SolveRadialBalance(const ConjunctionModel& model, const ConjunctionCondition& c,
                                  double applied_N_per_m, double h_guess_m,
                                  ConjunctionWorkspace& ws) {
  const CycleOptions& opt = model.problem().cycle;
  BalanceSummary s;
  ws.asperity_interference_m = 0.0;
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
  double residual_ok = 0.0;  // its load residual (< 0: the film carries too little)
  double last_residual = 0.0;  // relative load residual of the last converged solve (0: none yet)
  // The bracket's ends by what set them: lo by a film whose pressure
  // diverged (kNonFinite), hi by a converged film that carries too little.
  bool lo_diverged = false;
  double h_thin_ok = 0.0, film_thin_ok = 0.0, asperity_thin_ok = 0.0;  // hi's converged solve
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
      lo_diverged = true;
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
    residual_ok = residual;
    s.relative_residual = std::abs(residual) / applied_N_per_m;
    if (s.relative_residual <= opt.load_tolerance) {
      s.converged = true;
      return s;
    }
    if (residual > 0.0) {
      lo = h;
      lo_diverged = false;
    } else {
      hi = h;
      h_thin_ok = h;
      film_thin_ok = s.loads.film_N_per_m;
      asperity_thin_ok = s.loads.asperity_N_per_m;
    }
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
  // The load exceeds what film and asperities carry at the smallest film
  // allowed: the asperities' mean planes interfere.
  const bool at_floor = h_ok > 0.0 && residual_ok < 0.0 && h_ok <= opt.min_film_m * (1.0 + 1e-6);
  if (at_floor) {
    const int iterations = s.iterations;
    if (SolveWithInterference(model, c, applied_N_per_m, opt.min_film_m, ws, s)) return s;
    s.iterations = std::max(s.iterations, iterations);
  }
  // The load exceeds what film and asperities carry at the thinnest film
  // whose pressures stay finite: below h_thin_ok the piezoviscous pressure
  // runs away (the film solver's divergence guard, p > 10 GPa) while the
  // load there stays finite and short of the applied one (the 2D elastic
  // ring at firing TDC on 200 × 180 nodes, docs/theory.md "Mean-plane
  // interference"). The film stays at that thinnest film and the
  // asperities' mean planes interfere, as at the floor.
  const bool at_rheology_limit = !at_floor && lo_diverged && h_thin_ok > 0.0 && hi == h_thin_ok &&
                                 hi / lo <= 1.0 + kRheologyLimitWidth;
  std::ostringstream limit;
  if (at_rheology_limit) {
    const int iterations = s.iterations;
    const std::string before = s.message;
    if (SolveWithInterference(model, c, applied_N_per_m, h_thin_ok, ws, s)) return s;
    s.iterations = std::max(s.iterations, iterations);
    limit << s.message << "the film pressure diverges (piezoviscous run-away, peak above "
          << reynolds::kDivergedPressure_Pa << " Pa) at h_m below " << h_thin_ok << " m, where film ("
          << film_thin_ok << " N/m) and asperities (" << asperity_thin_ok << " N/m) carry less than the applied "
          << applied_N_per_m << " N/m, and the mean-plane interference there did not balance it; ";
    s.message = before;
    s.h_min_m = h_thin_ok;
    s.relative_residual = std::abs(film_thin_ok + asperity_thin_ok - applied_N_per_m) / applied_N_per_m;
  }
  std::ostringstream os;
  os << limit.str();
  if (s.h_min_m <= opt.min_film_m * (1.0 + 1e-6) || at_floor)
    os << s.message << "the applied load " << applied_N_per_m << " N/m exceeds the film and asperity load at the "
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
