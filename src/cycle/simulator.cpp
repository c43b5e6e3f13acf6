// SPEC §7: the cycle loop.
#include "ringsim/cycle/simulator.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>

#include "conjunction2d.hpp"
#include "ringsim/common/input_error.hpp"
#include "ringsim/cycle/conjunction.hpp"
#include "ringsim/cycle/elastic_coupling.hpp"
#include "ringsim/cycle/liner_film.hpp"
#include "ringsim/cycle/plausibility.hpp"
#include "ringsim/cycle/radial_balance.hpp"
#include "ringsim/engine/engine.hpp"

namespace ringsim::cycle {

CrankTrace CylinderPressureTrace(const Problem& problem) {
  const auto& cp = problem.cylinder_pressure;
  switch (cp.source) {
    case CylinderPressureSource::kTrace:
      return cp.trace;
    case CylinderPressureSource::kConstant:
      return CrankTrace({0.0, 720.0}, {cp.constant_Pa, cp.constant_Pa});
    case CylinderPressureSource::kWiebe:
    default:
      return engine::WiebePressureTrace(problem.engine, cp.wiebe);
  }
}

double LinerTemperature_K(const Problem& problem, double z_m) {
  const double s = std::clamp(z_m / problem.engine.stroke_m, 0.0, 1.0);
  return problem.liner.temperature_tdc_K + s * (problem.liner.temperature_bdc_K - problem.liner.temperature_tdc_K);
}

namespace {

struct StepState {
  double h_min_m;
  double h_before_m;  ///< h_m one step earlier (0 = none), for extrapolation
  std::vector<double> rho_h_kg_m2;  ///< ρh per node at this step (squeeze history)
  double h_before2_m = 0.0;  ///< h_m two steps earlier (0 = none)
};

/// The converged h_m and pressures of the last three crank steps, newest
/// first, from which the next step's starting point is extrapolated.
/// h_m and p(x) are smooth in time, so a quadratic in the step index leaves
/// a starting residual of order Δθ³: the combined Newton iteration
/// (film_balance.hpp) then mostly converges after one step, two film
/// evaluations, where the last step's pressures moved along dp/dh_m alone
/// left a residual of order Δθ (the speed, gas pressures and squeeze
/// history change too) and needed three or four.
class StepHistory {
 public:
  explicit StepHistory(int nodes) {
    for (auto& p : p_) p.assign(nodes, 0.0);
    for (auto& t : theta_) t.assign(nodes, 0.0);
  }
  /// theta_or_empty: JFO's film fraction per node, or empty (Swift–Stieber).
  void Push(double h_min_m, const std::vector<double>& p_Pa, const std::vector<double>& theta_or_empty) {
    if (p_Pa.size() != p_[0].size()) {  // no 1D film solved: nothing to extrapolate
      count_ = 0;
      return;
    }
    std::rotate(p_.rbegin(), p_.rbegin() + 1, p_.rend());  // oldest becomes newest, no allocation
    std::copy(p_Pa.begin(), p_Pa.end(), p_[0].begin());
    std::rotate(theta_.rbegin(), theta_.rbegin() + 1, theta_.rend());
    const bool theta = theta_or_empty.size() == p_Pa.size();
    if (theta) std::copy(theta_or_empty.begin(), theta_or_empty.end(), theta_[0].begin());
    h_ = {h_min_m, h_[0], h_[1]};
    count_ = std::min(count_ + 1, 3);
    theta_count_ = theta ? std::min(theta_count_ + 1, 3) : 0;
  }
  /// The extrapolated h_m alone (JFO where ExtrapolateJfo does not apply:
  /// its p–θ field then follows through the solver's uniform-shift
  /// predictor); 0 as Extrapolate.
  double ExtrapolateFilm() const {
    if (count_ < 2) return 0.0;
    const double h = count_ == 3 ? 3.0 * h_[0] - 3.0 * h_[1] + h_[2] : 2.0 * h_[0] - h_[1];
    return h >= 0.5 * h_[0] && h <= 2.0 * h_[0] ? h : 0.0;
  }
  /// Writes the extrapolated interior pressures (≥ p_cav) into p_Pa and
  /// returns the extrapolated h_m they belong to; 0 when there is not
  /// enough history or the extrapolation leaves [h/2, 2h] of the last step
  /// (then the caller keeps its usual guess).
  double Extrapolate(double p_cav_Pa, std::vector<double>& p_Pa) const {
    if (count_ < 2 || p_Pa.size() != p_[0].size()) return 0.0;
    // Lagrange weights at step k+1 from steps k, k−1(, k−2).
    const bool quadratic = count_ == 3;
    const double w0 = quadratic ? 3.0 : 2.0, w1 = quadratic ? -3.0 : -1.0, w2 = quadratic ? 1.0 : 0.0;
    const double h = w0 * h_[0] + w1 * h_[1] + w2 * h_[2];
    if (!(h >= 0.5 * h_[0] && h <= 2.0 * h_[0])) return 0.0;
    const int n = static_cast<int>(p_Pa.size());
    for (int i = 1; i + 1 < n; ++i)
      p_Pa[i] = std::max(p_cav_Pa, w0 * p_[0][i] + w1 * p_[1][i] + w2 * p_[2][i]);
    return h;
  }
  /// JFO's mixed unknown extrapolated as Extrapolate does p: on the nodes
  /// full in `full` (the last step's set) p (≥ p_cav), on the cavitated
  /// ones θ (within [0, 1]); the set itself is kept (the solver switches
  /// what the new step needs). Returns the h_m they belong to, 0 as
  /// Extrapolate (then nothing is written).
  double ExtrapolateJfo(double p_cav_Pa, const std::vector<char>& full, std::vector<double>& p_Pa,
                        std::vector<double>& theta) const {
    if (count_ < 2 || theta_count_ < count_ || p_Pa.size() != p_[0].size() ||
        theta.size() != p_Pa.size() || full.size() != p_Pa.size())
      return 0.0;
    const bool quadratic = count_ == 3;
    const double w0 = quadratic ? 3.0 : 2.0, w1 = quadratic ? -3.0 : -1.0, w2 = quadratic ? 1.0 : 0.0;
    const double h = w0 * h_[0] + w1 * h_[1] + w2 * h_[2];
    if (!(h >= 0.5 * h_[0] && h <= 2.0 * h_[0])) return 0.0;
    const int n = static_cast<int>(p_Pa.size());
    for (int i = 1; i + 1 < n; ++i) {
      if (full[i])
        p_Pa[i] = std::max(p_cav_Pa, w0 * p_[0][i] + w1 * p_[1][i] + w2 * p_[2][i]);
      else
        theta[i] = std::clamp(w0 * theta_[0][i] + w1 * theta_[1][i] + w2 * theta_[2][i], 0.0, 1.0);
    }
    return h;
  }

 private:
  std::array<std::vector<double>, 3> p_, theta_;
  std::array<double, 3> h_{};
  int count_ = 0, theta_count_ = 0;
};

}  // namespace

CycleResult SimulateCycle(const Problem& problem, const RunOptions& run) {
  const auto t0 = std::chrono::steady_clock::now();
  const ConjunctionModel model(problem);
  const engine::GasPressures gas(CylinderPressureTrace(problem), problem.below_ring);
  const auto& geo = problem.engine;
  const auto& opt = problem.cycle;
  const double omega = geo.omega_rad_s();
  const int steps = static_cast<int>(std::lround(720.0 / opt.crank_step_deg));
  const double dtheta_deg = 720.0 / steps;
  const double dt = dtheta_deg * std::numbers::pi / 180.0 / omega;
  const double b = problem.ring.face_width_m;
  const double circ = model.circumference_m();
  // SPEC §2: w_e = p_e b = 2 F_t / D per unit circumferential length.
  const double w_elastic =
      engine::ElasticPressure_Pa(problem.ring.tangential_tension_N, geo.bore_m, b) * b;

  ConjunctionWorkspace ws;
  // SPEC §6: the elastic ring's Δ(φ, t), coupled to the film at every step.
  std::unique_ptr<ElasticCoupling> elastic;
  if (problem.ring.structure.model == ring::RingModel::kElastic) elastic = std::make_unique<ElasticCoupling>(model, dt);
  // The cycle starts from a film of `initial_film_m` at rest before 0°, so
  // that even the first step has a squeeze history (a smooth ring at a dead
  // centre has no quasi-static balance).
  StepState prev{opt.initial_film_m, 0.0, {}};
  {
    const double T0 = LinerTemperature_K(problem, 0.0);
    const double rho0 = model.oil().Density_kg_m3(T0, problem.reynolds.cavitation_pressure_Pa);
    RestingOilContent(model, opt.initial_film_m, rho0, prev.rho_h_kg_m2);
    // The elastic ring starts round in its round stress-free shape, i.e.
    // following the bore (Δ = 0, ElasticCoupling), and its resting film with it.
    if (problem.ring.structure.model == ring::RingModel::kElastic)
      ElasticRestingOilContent(model, opt.initial_film_m, rho0, prev.rho_h_kg_m2);
  }
  const bool jfo = problem.reynolds.cavitation == reynolds::Cavitation::kJfo;
  // SOR stops on a relative change, so its results depend on the start:
  // it keeps the plain warm start (and JFO its own θ history). The 2D film
  // keeps its own warm start too (StepHistory holds one slice).
  const bool extrapolate = !jfo && problem.reynolds.method == reynolds::Method::kLcp && !model.two_d();
  // JFO in 1D: h_m with p–θ (ExtrapolateJfo) where the bordered iteration
  // applies (rigid ring, flooded inlet); otherwise h_m alone, the p–θ field
  // following it through the solver's uniform-shift predictor.
  // In 2D (rigid ring, flooded: the bordered iteration of
  // SolveFilmWithLoad2D) the whole (x, φ) field, as the 1D slice.
  const bool extrapolate_film = jfo;
  const bool two_d = model.two_d();
  StepHistory history(two_d ? model.grid2d().size() : model.grid().nodes());
  double content_start = TotalOilContent_kg(model, prev.rho_h_kg_m2);  // before the current cycle
  double reported_start = 0.0;    // ... of the reported cycle
  // SPEC §8: with supply = "liner" a starved ring's supply is the film it
  // left on the liner on its previous pass (cells of b/8 along the travel;
  // supply_film_um where it has not passed yet).
  const bool track_liner = problem.reynolds.inlet == reynolds::Inlet::kStarved &&
                           problem.reynolds.supply == reynolds::Supply::kLiner;
  LinerFilm liner;
  if (track_liner)
    liner = LinerFilm(-b, geo.stroke_m + b, static_cast<int>(std::ceil((geo.stroke_m + 2.0 * b) / (b / 8.0))),
                      problem.reynolds.supply_film_m);
  CycleResult result;
  result.out_of_plane = elastic && problem.ring.structure.out_of_plane_modes > 0;
  std::vector<CrankStepResult> rows(steps);
  CircumferentialResult around;
  if (model.two_d()) {
    around.phi_rad = model.grid2d().phi_rad;
    around.gap_column = model.grid2d().gap_column;
    around.h_min_m.resize(steps);
    around.film_load_N_per_m.resize(steps);
  }
  const int max_cycles = opt.squeeze ? opt.max_cycles : 1;
  double h_start_previous = NAN;
  long solves = 0, step_count = 0, couplings = 0;
  int most_couplings = 0;
  int cycle = 0;
  bool periodic = false;
  double periodic_error = NAN;

  for (cycle = 1; cycle <= max_cycles + 1 && !periodic; ++cycle) {
    for (int k = 0; k < steps; ++k) {
      const double theta_deg = k * dtheta_deg;
      const double theta = theta_deg * std::numbers::pi / 180.0;
      const double z = engine::PistonPosition_m(geo, theta);
      const double up = engine::PistonVelocity_m_s(geo, theta);
      const engine::GasState gs = gas.At(theta_deg);

      ConjunctionCondition c;
      c.sliding_m_s = -up;  // SPEC §1: liner slides at −U_p in the ring frame
      c.p_combustion_Pa = gs.cylinder_Pa;
      c.p_crankcase_Pa = gs.below_ring_Pa;
      c.temperature_K = LinerTemperature_K(problem, z);
      if (problem.reynolds.inlet == reynolds::Inlet::kStarved) c.supply_film_m = problem.reynolds.supply_film_m;
      // The bands the leading and trailing edges sweep in this step (x = −b/2
      // is the combustion side, so the top edge is at z − b/2).
      const double z_before = engine::PistonPosition_m(geo, theta - dtheta_deg * std::numbers::pi / 180.0);
      const double lead = up > 0.0 ? 0.5 * b : -0.5 * b;
      if (track_liner)  // at least 1 nm: a zero supply would read as "flooded"
        c.supply_film_m = std::max(1e-9, liner.Mean(z_before + lead, z + lead, problem.reynolds.supply_film_m));
      if (opt.squeeze) {
        c.dt_s = dt;
        c.rho_h_old_kg_m2 = prev.rho_h_kg_m2;
      }
      const double applied = w_elastic + gs.cylinder_Pa * b;  // w_e + w_g, w_g = p_c b
      // Start from the film extrapolated in ln h_m from the last two steps.
      double guess = prev.h_min_m;
      if (prev.h_before_m > 0.0)
        guess = prev.h_min_m * std::clamp(prev.h_min_m / prev.h_before_m, 0.5, 2.0);
      // The elastic ring: a quadratic in ln h_m from three steps (its
      // coupling balances h_m along with Δ, ElasticCoupling::
      // EvaluateOneSolve, and starts a third-order error from the root
      // instead of second: about one film solve less per crank step).
      if (elastic && prev.h_before2_m > 0.0) {
        const double r1 = prev.h_min_m / prev.h_before_m, r2 = prev.h_before_m / prev.h_before2_m;
        guess = prev.h_min_m * std::clamp(r1 * r1 / r2, 0.5, 2.0);  // ln h: 2(ln h0 − ln h1) − (ln h1 − ln h2)
      }
      // LCP with Swift–Stieber: start from h_m and p extrapolated together
      // (StepHistory). The pressures then belong to that h_m, which tells
      // the solver's dp/dh_m predictor there is nothing to shift.
      if (extrapolate_film) {
        // With the bordered JFO iteration (flooded inlet) p–θ is extrapolated
        // with h_m, as the LCP pressures above; the separate iteration takes
        // h_m alone.
        const bool flooded = !(c.supply_film_m > 0.0) || std::abs(c.sliding_m_s) <= kDeadCentreSpeed_m_s;
        const double p_cav = problem.reynolds.cavitation_pressure_Pa;
        double h_x = 0.0;
        if (flooded && !elastic && !two_d && ws.jfo.warm)
          h_x = history.ExtrapolateJfo(p_cav, ws.jfo.full, ws.reynolds.p_Pa, ws.jfo.theta);
        else if (flooded && !elastic && two_d && ws.jfo2d.warm && ws.reynolds2d.warm)
          h_x = history.ExtrapolateJfo(p_cav, ws.jfo2d.full, ws.reynolds2d.p_Pa, ws.jfo2d.theta);
        if (h_x > 0.0) guess = ws.last_h_min_m = h_x;
        else if (!two_d) {  // 2D keeps the ln h_m extrapolation above
          const double h_f = history.ExtrapolateFilm();
          if (h_f > 0.0) guess = h_f;
        }
      }
      if (extrapolate && ws.reynolds.warm) {
        const double h_x = history.Extrapolate(problem.reynolds.cavitation_pressure_Pa, ws.reynolds.p_Pa);
        if (h_x > 0.0) guess = ws.last_h_min_m = h_x;
      }
      BalanceSummary bal;
      CouplingSummary coupled;
      // Every solver error names the crank angle (issue 9): one thrown from
      // deep inside a solve (a singular factorisation) gets it here.
      auto where = [&] {
        std::ostringstream os;
        os << "crank angle " << theta_deg << " deg (cycle " << cycle << "): ";
        return os.str();
      };
      try {
        if (elastic) {
          elastic->SetPistonAcceleration(engine::PistonAcceleration_m_s2(geo, theta));  // the flank's inertia load
          coupled = elastic->Step(c, applied, guess, ws);
          c.column_offset_m = elastic->offsets();  // the outputs see the accepted film
          c.column_twist_rad = elastic->twists();  // and its twist (empty without out-of-plane modes)
          bal = coupled.balance;
          solves += coupled.reynolds_solves;
          couplings += coupled.iterations;
          most_couplings = std::max(most_couplings, coupled.iterations);
          if (!coupled.converged) bal.message = coupled.message;
          bal.converged = bal.converged && coupled.converged;
        } else {
          bal = SolveRadialBalance(model, c, applied, guess, ws);
          solves += bal.reynolds_solves;
        }
      } catch (const SolverError& e) {
        throw SolverError(where() + e.what());
      }
      ++step_count;
      if (!bal.converged) {
        std::ostringstream os;
        os << "crank angle " << theta_deg << " deg (cycle " << cycle << "): " << bal.message;
        throw SolverError(os.str());
      }
      // Periodicity, SPEC §7: compare h_m(0°) of this cycle with the last one's.
      if (k == 0 && cycle > 1) {
        periodic_error = std::abs(bal.h_min_m - h_start_previous);
        if (periodic_error <= opt.periodic_tolerance_m) {
          periodic = true;
          break;
        }
      }
      if (k == 0) h_start_previous = bal.h_min_m;
      if (cycle > max_cycles) break;  // the extra cycle only measures periodicity
      if (k == 0 && cycle > 1) content_start = rows[steps - 1].oil_content_kg;

      ConjunctionOutputs out;
      try {
        out = EvaluateConjunctionOutputs(model, c, ws);
      } catch (const SolverError& e) {
        throw SolverError(where() + "outputs of the balanced film: " + e.what());
      }
      if (track_liner) liner.Deposit(z_before - lead, z - lead, out.oil_film_left_m);
      CrankStepResult& row = rows[k];
      row.crank_deg = theta_deg;
      row.piston_position_m = z;
      row.piston_velocity_m_s = up;
      row.cylinder_Pa = gs.cylinder_Pa;
      row.below_ring_Pa = gs.below_ring_Pa;
      row.liner_temperature_K = c.temperature_K;
      row.viscosity_Pa_s = out.viscosity_at_min_film_Pa_s;
      row.h_min_m = bal.h_min_m;
      row.asperity_interference_m = bal.interference_m;
      row.lambda = model.asperity().sigma_m() > 0.0
                       ? (bal.h_min_m - bal.interference_m) / model.asperity().sigma_m()
                       : 0.0;
      row.applied_load_N = applied * circ;
      row.hydrodynamic_load_N = bal.loads.film_N_per_m * circ;
      row.asperity_load_N = bal.loads.asperity_N_per_m * circ;
      row.friction_viscous_N = out.friction_viscous_N_per_m * circ;
      row.friction_boundary_N = out.friction_boundary_N_per_m * circ;
      row.friction_N = row.friction_viscous_N + row.friction_boundary_N;
      row.power_W = std::abs(row.friction_N * up);
      row.oil_flow_kg_s = out.mass_flow_kg_per_m_s * circ;
      row.p_max_Pa = out.p_max_Pa;
      row.x_rupture_m = out.x_rupture_m;
      row.x_reformation_m = out.x_reformation_m;
      row.cavitated_fraction = out.cavitated_fraction;
      row.trailing_film_fraction = out.trailing_film_fraction;
      row.oil_film_left_m = out.oil_film_left_m;
      row.supply_film_m = c.supply_film_m;
      row.oil_net_inflow_kg_s = out.oil_net_inflow_kg_per_m_s * circ;
      row.oil_content_kg = out.oil_content_kg_per_m * circ;
      row.balance_residual = bal.relative_residual;
      row.complementarity_violation = bal.loads.reynolds.complementarity_violation;
      row.reynolds_solves = elastic ? coupled.reynolds_solves : bal.reynolds_solves;
      if (elastic) {
        row.coupling_iterations = coupled.iterations;
        row.delta_min_m = coupled.delta_min_m;
        row.delta_max_m = coupled.delta_max_m;
        row.ring_deflection_min_m = coupled.deflection_min_m;
        row.ring_deflection_max_m = coupled.deflection_max_m;
        // SPEC §7 β: the ℓ-weighted mean twist over the ring's columns (0
        // without out-of-plane modes); the friction's moment enters the
        // next step (ElasticCoupling::SetFriction).
        row.twist_rad = coupled.twist_mean_rad;
        row.flank_axial_force_N_per_m = coupled.flank_axial_force_N_per_m;
        row.flank_moment_max_abs_N = coupled.flank_moment_max_abs_N;
        row.flank_pivot_fraction = coupled.flank_pivot_fraction;
        elastic->SetFriction(out.friction_viscous_N_per_m + out.friction_boundary_N_per_m);
        elastic->Commit();
      } else if (model.two_d()) {  // the rigid ring: Δ is the bore deviation
        row.delta_min_m = INFINITY;
        row.delta_max_m = -INFINITY;
        for (int j : model.ring_columns()) {
          const double d = problem.bore.Deviation_m(model.grid2d().phi_rad[j]);
          row.delta_min_m = std::min(row.delta_min_m, d);
          row.delta_max_m = std::max(row.delta_max_m, d);
        }
      }
      if (model.two_d()) {
        around.h_min_m[k] = ws.column_min_film_m;
        around.film_load_N_per_m[k] = ws.column_load_N_per_m;
      }

      prev.h_before2_m = prev.h_before_m;
      prev.h_before_m = prev.h_min_m;
      prev.h_min_m = bal.h_min_m;
      if (extrapolate || extrapolate_film) {
        static const std::vector<double> kNoTheta;
        const std::vector<double>& theta = !extrapolate_film ? kNoTheta : two_d ? ws.jfo2d.theta : ws.jfo.theta;
        history.Push(bal.h_min_m, two_d ? ws.reynolds2d.p_Pa : ws.reynolds.p_Pa, theta);
      }
      // Squeeze history: the oil content ρh, or ρθh with the film fraction
      // transported by JFO (SPEC §5), which makes reformation mass-conserving.
      OilContentPerNode(model, ws, prev.rho_h_kg_m2);
      if (run.progress && (k % std::max(1, steps / 20) == 0))
        run.progress(cycle, static_cast<double>(k) / steps);
    }
    if (!periodic && cycle <= max_cycles) {
      result.steps = rows;
      result.circumferential = around;
      if (track_liner) {
        result.liner_z_m = liner.cell_centre_m();
        result.liner_film_m = liner.film_m();
      }
      reported_start = content_start;
    }
  }

  CycleSummary& sum = result.summary;
  if (!opt.squeeze) {
    sum.termination = CycleTermination::kQuasiStatic;
    sum.cycles_to_periodic = 1;
    sum.periodic_error_m = 0.0;
    sum.message = "quasi-static: each crank angle is independent, one cycle is periodic";
  } else if (periodic) {
    sum.termination = CycleTermination::kPeriodic;
    sum.cycles_to_periodic = cycle - 2;  // the cycle whose end matched its start
    sum.periodic_error_m = periodic_error;
    std::ostringstream os;
    os << "periodic after " << sum.cycles_to_periodic << " cycles (|h_m(720) - h_m(0)| = "
       << periodic_error << " m)";
    sum.message = os.str();
  } else {
    sum.termination = CycleTermination::kNotPeriodic;
    sum.cycles_to_periodic = max_cycles;
    sum.periodic_error_m = periodic_error;
    std::ostringstream os;
    os << "not periodic after " << max_cycles << " cycles: |h_m(720) - h_m(0)| = " << periodic_error
       << " m > tolerance " << opt.periodic_tolerance_m << " m";
    sum.message = os.str();
  }
  double energy = 0.0;
  for (const auto& row : result.steps) {
    energy += row.power_W * dt;
    sum.max_balance_residual = std::max(sum.max_balance_residual, row.balance_residual);
    if (row.complementarity_violation > 0.0) ++sum.stalled_meniscus_steps;
    sum.max_complementarity_violation = std::max(sum.max_complementarity_violation, row.complementarity_violation);
  }
  double net = 0.0, exchanged = 0.0, film_left = 0.0;
  for (const auto& row : result.steps) {
    net += row.oil_net_inflow_kg_s * dt;
    exchanged += std::abs(row.oil_net_inflow_kg_s) * dt;
    film_left += row.oil_film_left_m;
  }
  if (!result.steps.empty()) {
    // Quasi-static steps are steady: no accumulation between them.
    const double accumulated = opt.squeeze ? result.steps.back().oil_content_kg - reported_start : 0.0;
    sum.oil_net_per_cycle_kg = net;
    sum.oil_exchanged_per_cycle_kg = exchanged;
    sum.oil_balance_error = exchanged > 0.0 ? std::abs(net - accumulated) / exchanged : 0.0;
    sum.mean_oil_film_left_m = film_left / static_cast<double>(result.steps.size());
  }
  sum.energy_per_cycle_J = energy;
  sum.cycle_mean_power_W = energy / (steps * dt);
  sum.fmep_Pa = energy / geo.displaced_volume_m3();
  sum.total_reynolds_solves = solves;
  sum.mean_reynolds_solves = step_count > 0 ? static_cast<double>(solves) / step_count : 0.0;
  sum.mean_coupling_iterations = step_count > 0 ? static_cast<double>(couplings) / step_count : 0.0;
  sum.max_coupling_iterations = most_couplings;
  result.strokes = SummariseStrokes(result.steps);
  // Issue 9: never a NaN in a result (SolverError naming the angle and
  // quantity), and a finite but implausible one flagged.
  CheckFiniteResult(result);
  sum.warnings = PlausibilityWarnings(problem, result);
  sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace ringsim::cycle
