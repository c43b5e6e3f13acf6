// SPEC §5: one conjunction solve — film, Reynolds, asperities, friction, flow.
#include "ringsim/cycle/conjunction.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "conjunction2d.hpp"
#include "reynolds_input.hpp"

namespace ringsim::cycle {

ConjunctionModel::ConjunctionModel(const Problem& problem)
    : problem_(problem),
      grid_(problem.ring.face_width_m, problem.reynolds.nodes),
      oil_(problem.oil),
      asperity_(problem.contact),
      circumference_(std::numbers::pi * problem.engine.bore_m) {
  const film::FaceProfile profile(problem.ring.profile, problem.ring.face_width_m);
  s_node_.resize(grid_.x_m.size());
  s_face_.resize(grid_.x_face_m.size());
  for (size_t i = 0; i < s_node_.size(); ++i) s_node_[i] = profile.Height_m(grid_.x_m[i]);
  for (size_t f = 0; f < s_face_.size(); ++f) s_face_[f] = profile.Height_m(grid_.x_face_m[f]);
  // h_m is the minimum film: measure the profile from its lowest sampled point.
  const double s_min = *std::min_element(s_node_.begin(), s_node_.end());
  for (double& s : s_node_) s -= s_min;
  for (double& s : s_face_) s = std::max(0.0, s - s_min);
  std::vector<double> weights(s_node_.size(), grid_.dx_m);  // trapezoid rule
  weights.front() = weights.back() = 0.5 * grid_.dx_m;
  face_asperity_ = contact::FaceAsperityLoad(asperity_, s_node_, std::move(weights));
  if (two_d()) Setup2D();
}

void ConjunctionModel::Setup2D() {
  // SPEC §3 and §6: φ from the gap centre; the gap sector is open to the
  // gas (seed Eq. 35); the rigid ring is round, so the film reference Δ(φ)
  // is the bore deviation, shifted to zero at the ring's tightest column.
  reynolds::RingGap gap;
  gap.width_m = problem_.ring.gap_width_m;
  grid2d_ = reynolds::Grid2D(problem_.ring.face_width_m, problem_.reynolds.nodes, 0.5 * problem_.engine.bore_m,
                             problem_.film.phi_nodes, gap);
  const int nphi = grid2d_.nphi();
  column_offset_.resize(nphi);
  ring_columns_.clear();
  for (int j = 0; j < nphi; ++j) {
    column_offset_[j] = problem_.bore.Deviation_m(grid2d_.phi_rad[j]);
    if (!grid2d_.gap_column[j]) ring_columns_.push_back(j);
  }
  double lowest = INFINITY;
  for (int j : ring_columns_) lowest = std::min(lowest, column_offset_[j]);
  for (double& d : column_offset_) d = std::max(0.0, d - lowest);
  const auto& r = problem_.reynolds;
  options2d_.method = r.method == reynolds::Method::kSor ? reynolds::Method2D::kSor : reynolds::Method2D::kActiveSet;
  options2d_.cavitation_pressure_Pa = r.cavitation_pressure_Pa;
  options2d_.tolerance = r.tolerance;
  options2d_.max_iterations = r.max_iterations;
  options2d_.linear_solver = problem_.film.linear_solver;
  options2d_.sor_relaxation = r.sor_relaxation;
  options2d_.sor_tolerance = r.sor_tolerance;
  options2d_.sor_max_sweeps = r.sor_max_sweeps;
}

namespace {
reynolds::Reynolds1DInput MakeInput(const ConjunctionCondition& c, const ConjunctionWorkspace& ws) {
  return detail::ReynoldsInput<reynolds::Reynolds1DInput>(c, ws);
}

/// Trapezoid rule on the uniform node grid.
template <class F>
double Integrate(int n, double dx, F&& f) {
  double sum = 0.5 * (f(0) + f(n - 1));
  for (int i = 1; i + 1 < n; ++i) sum += f(i);
  return sum * dx;
}
}  // namespace

ConjunctionLoads SolveConjunctionLoads(const ConjunctionModel& model, const ConjunctionCondition& c,
                                       double h_min_m, bool want_slope, ConjunctionWorkspace& ws) {
  if (model.two_d()) return SolveConjunctionLoads2D(model, c, h_min_m, want_slope, ws);
  const auto& g = model.grid();
  const int n = g.nodes();
  ws.h_node_m.resize(n);
  ws.h_face_m.resize(n - 1);
  for (int i = 0; i < n; ++i) ws.h_node_m[i] = h_min_m + model.profile_node_m()[i];
  for (int f = 0; f + 1 < n; ++f) ws.h_face_m[f] = h_min_m + model.profile_face_m()[f];
  const auto in = MakeInput(c, ws);
  const double p_cav = model.problem().reynolds.cavitation_pressure_Pa;
  // Warm start moved along dp/dh_m of the last solve (when it computed the
  // slope): the radial balance changes h_m by small steps, and so does the
  // extrapolated guess of the next crank step. Not across big jumps (a
  // bisection), where a linear prediction says little.
  const double dh = h_min_m - ws.last_h_min_m;
  const bool predict = ws.last_h_min_m > 0.0 && std::abs(dh) <= 0.25 * ws.last_h_min_m;
  ws.last_h_min_m = h_min_m;
  ConjunctionLoads loads;
  if (model.problem().reynolds.cavitation == reynolds::Cavitation::kJfo) {
    // SPEC §5 mass-conserving cavitation: θ carried in ws.jfo.
    // SPEC §8 starved inlet: the liner's layer h_s moves at U, the gap's
    // Couette flux is (U/2) θ h, so the oil enters with θ = 2 h_s / h.
    double inlet_fraction = 1.0;
    // At a dead centre (U = 0) nothing is entrained: there is no inlet to
    // starve, and pinning the leading edge's cavity at a gas pressure above
    // p_cav (boost, blow-by) leaves JFO no consistent set (robustness sweep,
    // docs/reliability.md). The film there is the squeeze film, flooded.
    if (c.supply_film_m > 0.0 && std::abs(c.sliding_m_s) > kDeadCentreSpeed_m_s) {
      const int in_face = c.sliding_m_s < 0.0 ? n - 2 : 0;
      inlet_fraction = std::min(1.0, 2.0 * c.supply_film_m / ws.h_face_m[in_face]);
    }
    const reynolds::Jfo1DInput jin{in, inlet_fraction};
    if (predict) reynolds::JfoPredictUniformShift(dh, p_cav, ws.reynolds, ws.jfo);
    loads.reynolds = reynolds::SolveJfo1D(g, model.oil(), model.problem().reynolds, jin, ws.reynolds, ws.jfo);
    const auto& p = ws.reynolds.p_Pa;
    loads.film_N_per_m = Integrate(n, g.dx_m, [&](int i) { return p[i]; });
    loads.film_gauge_N_per_m = Integrate(n, g.dx_m, [&](int i) { return p[i] - p_cav; });
    double asperity_slope;
    model.face_asperity_load().Evaluate(h_min_m - ws.asperity_interference_m, &loads.asperity_N_per_m,
                                        &asperity_slope);
    if (want_slope)
      loads.slope_N_per_m2 = reynolds::JfoLoadSensitivity(g, jin, ws.reynolds, ws.jfo) + asperity_slope;
    return loads;
  }
  if (predict) reynolds::PredictUniformShift(dh, p_cav, ws.reynolds);
  loads.reynolds = reynolds::SolveReynolds1D(g, model.oil(), model.problem().reynolds, in, ws.reynolds);
  const auto& p = ws.reynolds.p_Pa;
  loads.film_N_per_m = Integrate(n, g.dx_m, [&](int i) { return p[i]; });
  loads.film_gauge_N_per_m = Integrate(n, g.dx_m, [&](int i) { return p[i] - p_cav; });
  double asperity_slope;
  model.face_asperity_load().Evaluate(h_min_m - ws.asperity_interference_m, &loads.asperity_N_per_m,
                                      &asperity_slope);
  if (want_slope)
    loads.slope_N_per_m2 = reynolds::LoadSensitivity(g, in, ws.reynolds) + asperity_slope;
  return loads;
}

double AsperityLoad_N_per_m(const ConjunctionModel& model, const ConjunctionCondition& c, double h_min_m,
                            double interference_m, double* slope_N_per_m2) {
  if (model.two_d()) return AsperityLoad2D(model, c, h_min_m, interference_m, slope_N_per_m2, nullptr);
  double load;
  model.face_asperity_load().Evaluate(h_min_m - interference_m, &load, slope_N_per_m2);
  return load;
}

ConjunctionOutputs EvaluateConjunctionOutputs(const ConjunctionModel& model,
                                              const ConjunctionCondition& c,
                                              ConjunctionWorkspace& ws) {
  if (model.two_d()) return EvaluateConjunctionOutputs2D(model, c, ws);
  return EvaluateSliceOutputs(model, c, ws);
}

ConjunctionOutputs EvaluateSliceOutputs(const ConjunctionModel& model, const ConjunctionCondition& c,
                                        ConjunctionWorkspace& ws) {
  const auto& g = model.grid();
  const int n = g.nodes();
  const double dx = g.dx_m;
  const auto& rs = ws.reynolds;
  const auto& p = rs.p_Pa;
  const auto& h = ws.h_node_m;
  const auto& asp = model.asperity();
  const double U = c.sliding_m_s;
  const double p_cav = model.problem().reynolds.cavitation_pressure_Pa;
  ConjunctionOutputs out;

  // Flow direction: oil is entrained from the upstream edge (SPEC §1, u = U/2).
  const int dir = U < 0.0 ? -1 : 1;
  const int first = dir > 0 ? 0 : n - 1;
  const int last = dir > 0 ? n - 1 : 0;

  // Viscous friction, SPEC §5: signed wall shear on the ring face
  // τ = η U/h − (h/2) ∂p/∂x over the lubricated area (1 − A_e/A). In a
  // Swift–Stieber cavitated zone the film is striated: the Couette part acts
  // on the fraction θ = h_r/h carried on from the rupture point (the steady
  // mass-conserving fraction), and ∂p/∂x = 0 makes the Poiseuille part
  // vanish by itself. h_r is the film at the rupture point x_r located inside
  // its cell (the Reynolds exit p − p_cav ≈ c (x_r − x)², so √(p − p_cav) is
  // linear in x), not at the last full-film node: x_r moves continuously
  // with the film, so friction has no jump when a node changes state (the
  // calibration differentiates it).
  auto& theta = ws.film_fraction;
  const bool jfo = model.problem().reynolds.cavitation == reynolds::Cavitation::kJfo;
  if (jfo) theta = ws.jfo.theta;  // SPEC §5: Couette on the transported θ
  else theta.assign(n, 1.0);
  double h_r = h[first];
  for (int i = first; !jfo; i += dir) {
    if (rs.cavitated[i]) {
      const int a = i - dir;  // upstream neighbour
      if (i != first && !rs.cavitated[a]) {
        const int b = a - dir;
        const double s_a = std::sqrt(std::max(0.0, p[a] - p_cav));
        const double s_b =
            b >= 0 && b < n && !rs.cavitated[b] ? std::sqrt(std::max(0.0, p[b] - p_cav)) : 0.0;
        const double frac = s_a == 0.0 ? 0.0 : (s_b > s_a ? std::min(1.0, s_a / (s_b - s_a)) : 1.0);
        h_r = h[a] + frac * (h[i] - h[a]);
      }
      theta[i] = std::min(1.0, h_r / h[i]);
    }
    if (i == last) break;
  }
  auto dpdx = [&](int i) {
    if (i == 0) return (p[1] - p[0]) / dx;
    if (i == n - 1) return (p[n - 1] - p[n - 2]) / dx;
    return (p[i + 1] - p[i - 1]) / (2.0 * dx);
  };
  // Real contact area per node, only where the film is thin enough for it
  // to matter (as for the asperity load; beyond, A_e/A < 1e-18), read from
  // the face's table of ln(A_e/A) (face_asperity_load.hpp).
  auto& area = ws.area_fraction;
  area.assign(n, 0.0);
  const double h_contact = asp.negligible_contact_film_m();
  const auto& face_contact = model.face_asperity_load();
  const double interference = ws.asperity_interference_m;  // asperities see h − δ
  for (int i = 0; i < n; ++i)
    if (h[i] - interference < h_contact) area[i] = face_contact.AreaFraction(h[i] - interference);
  out.friction_viscous_N_per_m = Integrate(n, dx, [&](int i) {
    const double couette = rs.eta_Pa_s[i] * U / h[i] * theta[i];
    const double poiseuille = -0.5 * h[i] * dpdx(i);
    return (1.0 - area[i]) * (couette + poiseuille);
  });
  // Boundary friction (Eq. 25) acts along the sliding direction of the liner
  // and reverses at the dead centres; |U| below kRestSpeed_m_s (roundoff of
  // the kinematics at exactly 0° and 180°) counts as rest.
  constexpr double kRestSpeed_m_s = 1e-9;
  const double sign = U > kRestSpeed_m_s ? 1.0 : (U < -kRestSpeed_m_s ? -1.0 : 0.0);
  // ∫ τ0 A_e/A dx from the areas above; ∫ ς W_a/A dx is ς times the face's
  // asperity load at h_m, tabulated (face_asperity_load.hpp) — summing the
  // pressure node by node here cost as much as a film evaluation. h_m is
  // the film at the lowest node of the profile (s = 0 there).
  const int i_min = static_cast<int>(std::min_element(h.begin(), h.end()) - h.begin());
  double asperity_load, asperity_slope;
  if (ws.tilted_profile) {
    // A twisted 2D column (SPEC §3): its film is not h_m + s(x), so the
    // face's table does not apply; the same trapezoid sum, node by node.
    asperity_load = Integrate(n, dx, [&](int i) {
      return h[i] - interference < h_contact ? asp.Pressure_Pa(h[i] - interference) : 0.0;
    });
  } else {
    model.face_asperity_load().Evaluate(h[i_min] - interference, &asperity_load, &asperity_slope);
  }
  const double tau0 = asp.spec().enabled ? asp.spec().eyring_stress_Pa : 0.0;
  out.friction_boundary_N_per_m =
      sign * (tau0 * Integrate(n, dx, [&](int i) { return area[i]; }) +
              asp.spec().boundary_shear_coefficient * asperity_load);

  // Oil flow through the conjunction, at the face next to the minimum film.
  const int face = std::min(i_min, n - 2);
  out.mass_flow_kg_per_m_s = reynolds::FaceMassFlux(g, rs, face);
  out.viscosity_at_min_film_Pa_s = rs.eta_Pa_s[i_min];

  const int i_peak = static_cast<int>(std::max_element(p.begin() + 1, p.end() - 1) - p.begin());
  out.p_max_Pa = std::max({p[i_peak], p.front(), p.back()});
  int cav_count = 0;
  for (int i = 1; i + 1 < n; ++i) cav_count += rs.cavitated[i];
  out.cavitated_fraction = cav_count * dx / model.face_width_m();
  const auto cb = reynolds::FindCavitationBoundaries(g, MakeInput(c, ws), rs);
  out.x_rupture_m = cb.x_rupture_m;
  out.x_reformation_m = cb.x_reformation_m;

  // The oil left behind (SPEC §8, the supply of the next pass): the layer
  // that moves on with the liner at U and carries the Couette flux
  // u θ h = (U/2) θ h of the trailing-edge face, so ½ θ h there. At a
  // cavitated exit (∂p/∂x = 0) this is the whole outflow over ρ|U|; the
  // pressure-driven part of a full-film exit is in the oil flow ṁ instead.
  out.trailing_film_fraction = theta[last];
  const int out_face = dir > 0 ? n - 2 : 0;
  out.oil_film_left_m = 0.5 * theta[last] * ws.h_face_m[out_face];
  out.oil_net_inflow_kg_per_m_s = reynolds::FaceMassFlux(g, rs, 0) - reynolds::FaceMassFlux(g, rs, n - 2);
  double content = 0.0;
  for (int i = 1; i + 1 < n; ++i) content += rs.rho_kg_m3[i] * (jfo ? theta[i] : 1.0) * h[i];
  out.oil_content_kg_per_m = content * dx;
  return out;
}

void OilContentPerNode(const ConjunctionModel& model, const ConjunctionWorkspace& ws,
                       std::vector<double>& rho_h) {
  const bool jfo = model.problem().reynolds.cavitation == reynolds::Cavitation::kJfo;
  const auto& rho = model.two_d() ? ws.reynolds2d.rho_kg_m3 : ws.reynolds.rho_kg_m3;
  const auto& theta = model.two_d() ? ws.jfo2d.theta : ws.jfo.theta;
  const int n = model.film_nodes();
  rho_h.resize(n);
  for (int i = 0; i < n; ++i) rho_h[i] = rho[i] * ws.h_node_m[i] * (jfo ? theta[i] : 1.0);
}

void RestingOilContent(const ConjunctionModel& model, double h_min_m, double rho, std::vector<double>& rho_h) {
  const int nx = model.grid().nodes();
  const int columns = model.two_d() ? model.grid2d().nphi() : 1;
  rho_h.resize(static_cast<std::size_t>(nx) * columns);
  for (int j = 0; j < columns; ++j) {
    const double offset = model.two_d() ? model.column_offset_m()[j] : 0.0;
    for (int i = 0; i < nx; ++i) rho_h[j * nx + i] = rho * (h_min_m + offset + model.profile_node_m()[i]);
  }
}

double TotalOilContent_kg(const ConjunctionModel& model, const std::vector<double>& rho_h) {
  const int nx = model.grid().nodes();
  auto column = [&](int j) {
    double sum = 0.0;
    for (int i = 1; i + 1 < nx; ++i) sum += rho_h[j * nx + i];
    return sum * model.grid().dx_m;
  };
  if (!model.two_d()) return column(0) * model.circumference_m();
  // Mean over the ring's columns per unit length, as every 2D output.
  double sum = 0.0;
  for (int j : model.ring_columns()) sum += column(j);
  return sum / model.ring_columns().size() * model.circumference_m();
}

}  // namespace ringsim::cycle
