// SPEC §5 in 2D: the rigid ring's film over (x, φ), the ring gap of seed
// Eq. 35, loads and outputs as means per unit circumferential length over
// the ring's columns (the gap sector carries no ring).
#include "conjunction2d.hpp"

#include <algorithm>
#include <cmath>

#include "reynolds_input.hpp"
#include "ringsim/common/input_error.hpp"

namespace ringsim::cycle {
namespace {

/// Δ_j of this solve: the condition's (elastic ring) or the model's (rigid).
std::span<const double> Offsets(const ConjunctionModel& model, const ConjunctionCondition& c) {
  if (c.column_offset_m.empty()) return model.column_offset_m();
  if (static_cast<int>(c.column_offset_m.size()) != model.grid2d().nphi())
    throw SolverError("2D conjunction: column_offset_m needs one value per column (" +
                      std::to_string(model.grid2d().nphi()) + "), got " + std::to_string(c.column_offset_m.size()));
  return c.column_offset_m;
}

/// h(x_i, φ_j) = h_m + Δ_j + s(x_i; β_j) at the nodes and x-faces (SPEC §3).
void ComposeFilm(const ConjunctionModel& model, std::span<const double> offset, std::span<const double> twist,
                 double h_min_m, ConjunctionWorkspace& ws) {
  const auto& g = model.grid2d();
  const int nx = g.nx(), nphi = g.nphi();
  const auto& s_node = model.profile_node_m();
  const auto& s_face = model.profile_face_m();
  ws.h_node_m.resize(static_cast<std::size_t>(nx) * nphi);
  ws.h_face_m.resize(static_cast<std::size_t>(nx - 1) * nphi);
  for (int j = 0; j < nphi; ++j) {
    const double base = h_min_m + offset[j];
    if (!twist.empty() && twist[j] != 0.0) {
      // A tilted column: its profile straight into the film arrays.
      TiltedProfile(model, twist[j], &ws.h_node_m[j * nx], &ws.h_face_m[j * (nx - 1)]);
      for (int i = 0; i < nx; ++i) ws.h_node_m[j * nx + i] += base;
      for (int f = 0; f + 1 < nx; ++f) ws.h_face_m[j * (nx - 1) + f] += base;
      continue;
    }
    for (int i = 0; i < nx; ++i) ws.h_node_m[j * nx + i] = base + s_node[i];
    for (int f = 0; f + 1 < nx; ++f) ws.h_face_m[j * (nx - 1) + f] = base + s_face[f];
  }
}

reynolds::Reynolds2DInput MakeInput(const ConjunctionCondition& c, const ConjunctionWorkspace& ws) {
  return detail::ReynoldsInput<reynolds::Reynolds2DInput>(c, ws);
}

/// Mean film load per unit length over the ring's columns; the load of
/// every column goes to ws.column_load_N_per_m.
double MeanFilmLoad(const ConjunctionModel& model, ConjunctionWorkspace& ws) {
  const auto& g = model.grid2d();
  const int nx = g.nx();
  const auto& p = ws.reynolds2d.p_Pa;
  ws.column_load_N_per_m.assign(g.nphi(), 0.0);
  double sum = 0.0;
  for (int j : model.ring_columns()) {
    double w = 0.5 * (p[j * nx] + p[j * nx + nx - 1]);  // trapezoid rule, as 1D
    for (int i = 1; i + 1 < nx; ++i) w += p[j * nx + i];
    w *= g.x.dx_m;
    ws.column_load_N_per_m[j] = w;
    sum += w;
  }
  return sum / model.ring_columns().size();
}

bool Jfo(const ConjunctionModel& model) {
  return model.problem().reynolds.cavitation == reynolds::Cavitation::kJfo;
}

/// SPEC §8 starved inlet, column by column: the liner's layer h_s moves at U,
/// the gap's Couette flux is (U/2) θ h, so the oil enters with θ = 2 h_s / h
/// at each column's inlet face (as 1D). Empty when flooded.
void InletFractions(const ConjunctionModel& model, const ConjunctionCondition& c, ConjunctionWorkspace& ws) {
  ws.inlet_fraction.clear();
  // U = 0: nothing entrained, no inlet to starve (as the 1D slice, conjunction.cpp).
  if (!(c.supply_film_m > 0.0) || std::abs(c.sliding_m_s) <= kDeadCentreSpeed_m_s) return;
  const auto& g = model.grid2d();
  const int nx = g.nx();
  const int in_face = c.sliding_m_s < 0.0 ? nx - 2 : 0;
  ws.inlet_fraction.resize(g.nphi());
  for (int j = 0; j < g.nphi(); ++j)
    ws.inlet_fraction[j] = std::min(1.0, 2.0 * c.supply_film_m / ws.h_face_m[j * (nx - 1) + in_face]);
}

reynolds::Reynolds1DSummary Solve(const ConjunctionModel& model, const ConjunctionCondition& c,
                                  ConjunctionWorkspace& ws) {
  const auto in = MakeInput(c, ws);
  reynolds::Reynolds2DSummary s;
  if (Jfo(model)) {
    // SPEC §5 mass-conserving cavitation in 2D: θ carried in ws.jfo2d.
    InletFractions(model, c, ws);
    const reynolds::Jfo2DInput jin{in, ws.inlet_fraction};
    s = reynolds::SolveJfo2D(model.grid2d(), model.oil(), model.reynolds2d_options(), jin, ws.reynolds2d, ws.jfo2d);
  } else {
    s = reynolds::SolveReynolds2D(model.grid2d(), model.oil(), model.reynolds2d_options(), in, ws.reynolds2d);
  }
  reynolds::Reynolds1DSummary r;
  r.converged = s.converged;
  r.iterations = s.iterations;
  r.change = model.reynolds2d_options().method == reynolds::Method2D::kSor ? s.change : s.residual;
  r.active_nodes = s.active_nodes;
  if (Jfo(model)) r.complementarity_violation = ws.jfo2d.complementarity_violation;  // a stalled meniscus
  return r;
}

/// d(mean film load per unit length)/dh_m of the last converged solve: the
/// solvers' dW_total/dh_m (one extra linear solve with the final Jacobian)
/// over the ring's columns' length (the gap columns' pressure is fixed).
double FilmSlope(const ConjunctionModel& model, const ConjunctionCondition& c, ConjunctionWorkspace& ws) {
  const auto& g = model.grid2d();
  const auto in = MakeInput(c, ws);
  const double dW_total =
      Jfo(model) ? reynolds::Jfo2DLoadSensitivity(g, reynolds::Jfo2DInput{in, ws.inlet_fraction}, ws.reynolds2d, ws.jfo2d)
                 : reynolds::LoadSensitivity2D(g, model.reynolds2d_options(), in, ws.reynolds2d);
  return dW_total / (g.dy_m * static_cast<double>(model.ring_columns().size()));
}

}  // namespace

std::span<const double> Twists(const ConjunctionModel& model, const ConjunctionCondition& c) {
  if (c.column_twist_rad.empty()) return {};
  if (static_cast<int>(c.column_twist_rad.size()) != model.grid2d().nphi())
    throw SolverError("2D conjunction: column_twist_rad needs one value per column (" +
                      std::to_string(model.grid2d().nphi()) + "), got " + std::to_string(c.column_twist_rad.size()));
  return c.column_twist_rad;
}

void TiltedProfile(const ConjunctionModel& model, double beta, double* node, double* face) {
  // SPEC §3: s(x; β) = s(x) cos β + x sin β, x from the face centre toward
  // the crankcase; re-zeroed at its lowest node as the untilted profile is.
  const auto& g = model.grid();
  const auto& s_node = model.profile_node_m();
  const auto& s_face = model.profile_face_m();
  const int nx = g.nodes();
  const double cb = std::cos(beta), sb = std::sin(beta);
  double lowest = INFINITY;
  for (int i = 0; i < nx; ++i) {
    node[i] = s_node[i] * cb + g.x_m[i] * sb;
    lowest = std::min(lowest, node[i]);
  }
  for (int i = 0; i < nx; ++i) node[i] -= lowest;
  if (face)
    for (int f = 0; f + 1 < nx; ++f) face[f] = std::max(0.0, s_face[f] * cb + g.x_face_m[f] * sb - lowest);
}

ConjunctionLoads SolveConjunctionLoads2D(const ConjunctionModel& model, const ConjunctionCondition& c,
                                         double h_min_m, bool want_slope, ConjunctionWorkspace& ws) {
  const double p_cav = model.problem().reynolds.cavitation_pressure_Pa;
  const std::span<const double> offset = Offsets(model, c);
  const std::span<const double> twist = Twists(model, c);
  ConjunctionLoads loads;
  double film_slope = 0.0;
  const bool sor = model.reynolds2d_options().method == reynolds::Method2D::kSor;
  if (want_slope && sor) {
    // The SOR baseline has no final Jacobian: dW/dh_m by a forward
    // difference, the perturbed film solved first so that the workspace
    // ends with the solution at h_m (the outputs and the next warm start
    // read it). Relative step 1e-5, well above the solver's resolution.
    const double dh = 1e-5 * h_min_m;
    ComposeFilm(model, offset, twist, h_min_m + dh, ws);
    const auto r = Solve(model, c, ws);
    loads.solves = 2;
    ComposeFilm(model, offset, twist, h_min_m, ws);
    if (r.converged) {
      const double w_plus = MeanFilmLoad(model, ws);
      loads.reynolds = Solve(model, c, ws);
      film_slope = (w_plus - MeanFilmLoad(model, ws)) / dh;
    } else {
      loads.reynolds = Solve(model, c, ws);
    }
  } else {
    ComposeFilm(model, offset, twist, h_min_m, ws);
    loads.reynolds = Solve(model, c, ws);
    if (want_slope && loads.reynolds.converged) film_slope = FilmSlope(model, c, ws);
  }
  ws.last_h_min_m = h_min_m;
  loads.film_N_per_m = MeanFilmLoad(model, ws);
  loads.film_gauge_N_per_m = loads.film_N_per_m - p_cav * model.face_width_m();
  double asperity_slope = 0.0;
  loads.asperity_N_per_m =
      AsperityLoad2D(model, c, h_min_m, ws.asperity_interference_m, &asperity_slope, &ws.column_asperity_N_per_m);
  if (want_slope) loads.slope_N_per_m2 = film_slope + asperity_slope;
  return loads;
}

namespace {

struct AsperityContext {
  const ConjunctionModel* model;
  const ConjunctionCondition* condition;
};

void MeanAsperityLoad(const void* context, double h_m, double* load, double* slope) {
  const auto* a = static_cast<const AsperityContext*>(context);
  *load = AsperityLoad2D(*a->model, *a->condition, h_m, 0.0, slope, nullptr);
}

}  // namespace

reynolds::FilmLoadResult SolveFilmWithLoad2D(const ConjunctionModel& model, const ConjunctionCondition& c,
                                             double applied_N_per_m, double h_guess_m, ConjunctionWorkspace& ws) {
  reynolds::FilmLoadResult r;
  const bool flooded = !(c.supply_film_m > 0.0) || std::abs(c.sliding_m_s) <= kDeadCentreSpeed_m_s;
  if (!Jfo(model) || !flooded || !ws.jfo2d.warm || !ws.reynolds2d.warm) {
    r.applicable = false;
    return r;
  }
  const CycleOptions& opt = model.problem().cycle;
  const std::span<const double> offset = Offsets(model, c);
  const std::span<const double> twist = Twists(model, c);
  ComposeFilm(model, offset, twist, 0.0, ws);  // the base film: h_m = 0
  ws.base_node_m = ws.h_node_m;
  ws.base_face_m = ws.h_face_m;
  reynolds::FilmLoadBalance bal;
  bal.s_node_m = ws.base_node_m;
  bal.s_face_m = ws.base_face_m;
  bal.applied_N_per_m = applied_N_per_m;
  bal.min_film_m = opt.min_film_m;
  bal.max_film_m = opt.max_film_m;
  bal.load_tolerance = opt.load_tolerance;
  const AsperityContext context{&model, &c};
  bal.asperity = &MeanAsperityLoad;
  bal.asperity_context = &context;
  ws.inlet_fraction.clear();
  const double h = std::clamp(h_guess_m, opt.min_film_m, opt.max_film_m);
  // Warm start moved along d(p, θ)/dh_m of the last solve, as SolveConjunctionLoads.
  const double dh = h - ws.last_h_min_m;
  if (ws.last_h_min_m > 0.0 && std::abs(dh) <= 0.25 * ws.last_h_min_m)
    reynolds::Jfo2DPredictUniformShift(dh, ws.reynolds2d, ws.jfo2d);
  const auto in = MakeInput(c, ws);
  r = reynolds::SolveJfo2DWithLoad(model.grid2d(), model.oil(), model.reynolds2d_options(), in, ws.h_node_m,
                                   ws.h_face_m, h, bal, ws.reynolds2d, ws.jfo2d);
  if (!r.converged) {
    ComposeFilm(model, offset, twist, h, ws);  // the film of the entry state
    return r;
  }
  ws.last_h_min_m = r.h_min_m;
  r.film_N_per_m = MeanFilmLoad(model, ws);  // also the per-column loads for the outputs
  r.film_gauge_N_per_m = r.film_N_per_m - model.problem().reynolds.cavitation_pressure_Pa * model.face_width_m();
  double asperity_slope;
  r.asperity_N_per_m = AsperityLoad2D(model, c, r.h_min_m, 0.0, &asperity_slope, &ws.column_asperity_N_per_m);
  return r;
}

double AsperityLoad2D(const ConjunctionModel& model, const ConjunctionCondition& c, double h_min_m,
                      double interference_m, double* slope_N_per_m2, std::vector<double>* column_N_per_m,
                      std::vector<double>* column_slope_N_per_m2) {
  const std::span<const double> offset = Offsets(model, c);
  const std::span<const double> twist = Twists(model, c);
  double asperity = 0.0, asperity_slope = 0.0;
  if (column_N_per_m) column_N_per_m->assign(model.grid2d().nphi(), 0.0);
  if (column_slope_N_per_m2) column_slope_N_per_m2->assign(model.grid2d().nphi(), 0.0);
  const auto& asp = model.asperity();
  const auto& x = model.grid();
  const int nx = x.nodes();
  const double cutoff = asp.negligible_contact_film_m();
  thread_local std::vector<double> tilted;
  for (int j : model.ring_columns()) {
    double a = 0.0, da = 0.0;
    const double base = h_min_m + offset[j] - interference_m;
    if (!twist.empty() && twist[j] != 0.0) {
      // The face's table is for the untilted profile: a tilted column is
      // summed node by node (trapezoid rule, as the table's nodes).
      if (base < cutoff) {
        tilted.resize(nx);
        TiltedProfile(model, twist[j], tilted.data(), nullptr);
        for (int i = 0; i < nx; ++i) {
          const double h = base + tilted[i];
          if (h >= cutoff) continue;
          const double w = (i == 0 || i == nx - 1) ? 0.5 * x.dx_m : x.dx_m;
          a += w * asp.Pressure_Pa(h);
          da += w * asp.PressureDerivative_Pa_m(h);
        }
      }
    } else {
      model.face_asperity_load().Evaluate(base, &a, &da);
    }
    if (column_N_per_m) (*column_N_per_m)[j] = a;
    if (column_slope_N_per_m2) (*column_slope_N_per_m2)[j] = da;
    asperity += a;
    asperity_slope += da;
  }
  const double columns = static_cast<double>(model.ring_columns().size());
  *slope_N_per_m2 = asperity_slope / columns;
  return asperity / columns;
}

bool ColumnStiffness2D(const ConjunctionModel& model, const ConjunctionCondition& c, double h_min_m,
                       const ConjunctionWorkspace& ws, std::vector<double>& k) {
  if (Jfo(model) || model.reynolds2d_options().method != reynolds::Method2D::kActiveSet || !ws.reynolds2d.warm)
    return false;
  thread_local std::vector<double> film, asperity;
  if (!reynolds::ColumnLoadSensitivity2D(model.grid2d(), ws.reynolds2d, film)) return false;
  double slope;
  AsperityLoad2D(model, c, h_min_m, ws.asperity_interference_m, &slope, nullptr, &asperity);
  k.assign(film.size(), 0.0);
  for (int j : model.ring_columns()) k[j] = std::max(0.0, -(film[j] + asperity[j]));
  return true;
}

ConjunctionOutputs EvaluateConjunctionOutputs2D(const ConjunctionModel& model, const ConjunctionCondition& c,
                                                ConjunctionWorkspace& ws) {
  const auto& g = model.grid2d();
  const int nx = g.nx();
  if (!ws.column) ws.column = std::make_unique<ConjunctionWorkspace>();
  ConjunctionWorkspace& col = *ws.column;
  const double h_min = ws.last_h_min_m;
  const std::span<const double> offset = Offsets(model, c);
  const std::span<const double> twist = Twists(model, c);
  ws.column_min_film_m.resize(g.nphi());
  for (int j = 0; j < g.nphi(); ++j) ws.column_min_film_m[j] = h_min + offset[j];
  // The column of the minimum film reports the cavitation positions.
  int j_min = model.ring_columns().front();
  for (int j : model.ring_columns())
    if (offset[j] < offset[j_min]) j_min = j;

  const bool jfo = Jfo(model);
  ConjunctionOutputs out;
  out.friction_viscous_N_per_m = out.friction_boundary_N_per_m = out.mass_flow_kg_per_m_s = 0.0;
  out.trailing_film_fraction = out.oil_film_left_m = 0.0;
  out.p_max_Pa = *std::max_element(ws.reynolds2d.p_Pa.begin(), ws.reynolds2d.p_Pa.end());
  col.asperity_interference_m = ws.asperity_interference_m;
  for (int j : model.ring_columns()) {
    col.h_node_m.assign(ws.h_node_m.begin() + j * nx, ws.h_node_m.begin() + (j + 1) * nx);
    col.h_face_m.assign(ws.h_face_m.begin() + j * (nx - 1), ws.h_face_m.begin() + (j + 1) * (nx - 1));
    reynolds::ExtractColumn(g, ws.reynolds2d, j, col.reynolds);
    col.tilted_profile = !twist.empty() && twist[j] != 0.0;
    if (jfo)  // the Couette shear acts on the transported θ (SPEC §5)
      col.jfo.theta.assign(ws.jfo2d.theta.begin() + j * nx, ws.jfo2d.theta.begin() + (j + 1) * nx);
    const ConjunctionOutputs o = EvaluateSliceOutputs(model, c, col);
    out.friction_viscous_N_per_m += o.friction_viscous_N_per_m;
    out.friction_boundary_N_per_m += o.friction_boundary_N_per_m;
    out.mass_flow_kg_per_m_s += o.mass_flow_kg_per_m_s;
    out.cavitated_fraction += o.cavitated_fraction;
    out.trailing_film_fraction += o.trailing_film_fraction;
    out.oil_film_left_m += o.oil_film_left_m;
    // Net x-inflow of the ring's columns; their exchange with each other
    // cancels in the sum, the small leak into the gap sector is not counted.
    out.oil_net_inflow_kg_per_m_s += o.oil_net_inflow_kg_per_m_s;
    out.oil_content_kg_per_m += o.oil_content_kg_per_m;
    if (j == j_min) {
      out.x_rupture_m = o.x_rupture_m;
      out.x_reformation_m = o.x_reformation_m;
      out.viscosity_at_min_film_Pa_s = o.viscosity_at_min_film_Pa_s;
    }
  }
  const double columns = static_cast<double>(model.ring_columns().size());
  for (double* v : {&out.friction_viscous_N_per_m, &out.friction_boundary_N_per_m, &out.mass_flow_kg_per_m_s,
                    &out.cavitated_fraction, &out.trailing_film_fraction, &out.oil_film_left_m,
                    &out.oil_net_inflow_kg_per_m_s, &out.oil_content_kg_per_m})
    *v /= columns;
  if (jfo) {
    // The oil balance of the whole film, with the pressure-driven leak into
    // the gap sector, so that the cycle's balance closes (SPEC §5).
    const auto mb = reynolds::ComputeJfo2DMassBalance(g, reynolds::Jfo2DInput{MakeInput(c, ws), ws.inlet_fraction},
                                                      ws.reynolds2d, ws.jfo2d);
    const double length = g.dy_m * columns;  // the ring's columns
    out.oil_net_inflow_kg_per_m_s = (mb.inflow_kg_s - mb.outflow_kg_s - mb.gap_exchange_kg_s) / length;
    out.oil_content_kg_per_m = mb.content_kg / length;
  }
  return out;
}

}  // namespace ringsim::cycle
