#pragma once
// The ring–liner conjunction at one instant (SPEC §5): film assembly for a
// rigid ring h = h_m + s(x) (1D) or h = h_m + s(x) + Δ(φ) (2D, SPEC §3),
// Reynolds with cavitation, Greenwood–Tripp asperity load, viscous +
// boundary friction, oil flow. In 2D every load and output is the mean per
// unit circumferential length over the ring's columns (the gap sector
// carries no ring), so the radial balance and the cycle are the same code.
#include <memory>
#include <span>
#include <vector>

#include "ringsim/contact/contact.hpp"
#include "ringsim/contact/face_asperity_load.hpp"
#include "ringsim/cycle/problem.hpp"
#include "ringsim/film/profile.hpp"
#include "ringsim/lubricant/lubricant.hpp"
#include "ringsim/reynolds/jfo1d.hpp"
#include "ringsim/reynolds/reynolds1d.hpp"
#include "ringsim/reynolds/jfo2d.hpp"
#include "ringsim/reynolds/reynolds2d.hpp"

namespace ringsim::cycle {

/// Everything about the conjunction that is fixed for a problem: grid,
/// rheology, asperity model and the face profile sampled at nodes and faces.
class ConjunctionModel {
 public:
  explicit ConjunctionModel(const Problem& problem);

  const Problem& problem() const { return problem_; }
  const reynolds::Grid1D& grid() const { return grid_; }
  const lubricant::Lubricant& oil() const { return oil_; }
  const contact::AsperityModel& asperity() const { return asperity_; }
  /// The asperity load integrated over the face (trapezoid rule on the
  /// nodes) as a function of h_m, and its slope.
  const contact::FaceAsperityLoad& face_asperity_load() const { return face_asperity_; }
  const std::vector<double>& profile_node_m() const { return s_node_; }
  const std::vector<double>& profile_face_m() const { return s_face_; }
  double circumference_m() const { return circumference_; }  ///< π D [m]
  double face_width_m() const { return problem_.ring.face_width_m; }

  bool two_d() const { return problem_.film.dimension == FilmDimension::k2D; }
  /// 2D: the (x, φ) grid (its x-grid equals grid()) with the ring gap.
  const reynolds::Grid2D& grid2d() const { return grid2d_; }
  /// 2D: film offset of each column, Δ(φ_j) − min over the ring's columns
  /// [m] (≥ 0, so h_m stays the minimum film, as in 1D).
  const std::vector<double>& column_offset_m() const { return column_offset_; }
  /// 2D: the columns outside the gap sector.
  const std::vector<int>& ring_columns() const { return ring_columns_; }
  const reynolds::Reynolds2DOptions& reynolds2d_options() const { return options2d_; }
  /// Film nodes of one solve: nodes (1D) or nx·n_phi (2D).
  int film_nodes() const { return two_d() ? grid2d_.size() : grid_.nodes(); }

 private:
  void Setup2D();
  Problem problem_;
  reynolds::Grid1D grid_;
  reynolds::Grid2D grid2d_;
  std::vector<double> column_offset_;
  std::vector<int> ring_columns_;
  reynolds::Reynolds2DOptions options2d_;
  lubricant::Lubricant oil_;
  contact::AsperityModel asperity_;
  std::vector<double> s_node_, s_face_;
  double circumference_;
  contact::FaceAsperityLoad face_asperity_;
};

/// The operating condition of one solve (everything but h_m).
struct ConjunctionCondition {
  double sliding_m_s = 0.0;        ///< U, liner velocity relative to the ring (= −U_p) [m/s]
  double p_combustion_Pa = 0.0;    ///< p_c on the combustion-side edge [Pa]
  double p_crankcase_Pa = 0.0;     ///< p_l on the crankcase-side edge [Pa]
  double temperature_K = 313.15;   ///< liner (= oil) temperature [K]
  double dt_s = 0.0;               ///< time step of the implicit squeeze term; 0 = steady
  /// Oil content per node at the previous step (dt_s > 0) [kg/m²]: ρh for
  /// Swift–Stieber, ρθh (θ transported) for JFO.
  std::span<const double> rho_h_old_kg_m2;
  /// Starved inlet (JFO): the oil film on the liner ahead of the ring [m];
  /// 0 = flooded. The simulator passes solver.supply_film_um when
  /// inlet = "starved" (a film tracked along the liner can replace it).
  double supply_film_m = 0.0;
  /// 2D: the film offset Δ_j of each column for this solve [m] (size n_phi,
  /// ≥ 0 on the ring's columns), replacing the model's rigid-ring bore
  /// offsets; the elastic ring gives Δ(φ, t) = bore − ring deflection
  /// (SPEC §3, §6). Empty: ConjunctionModel::column_offset_m().
  std::span<const double> column_offset_m;
  /// 2D: the ring's twist β_j of each column [rad] (size n_phi), tilting the
  /// face: s_j(x) = s(x) cos β_j + x sin β_j, re-zeroed to min 0 over the
  /// face (SPEC §3; the elastic ring's out-of-plane modes). Empty: no twist.
  std::span<const double> column_twist_rad;
};

/// Loads per unit circumferential length at one h_m.
struct ConjunctionLoads {
  double film_N_per_m = 0.0;       ///< ∫ p dx, absolute film pressure [N/m]
  double film_gauge_N_per_m = 0.0; ///< ∫ (p − p_cav) dx [N/m]
  double asperity_N_per_m = 0.0;   ///< ∫ W_a/A dx [N/m]
  double slope_N_per_m2 = 0.0;     ///< d(film + asperity)/dh_m [N/m per m] (if requested)
  int solves = 1;                  ///< Reynolds solves spent (2D: 2 with the slope)
  reynolds::Reynolds1DSummary reynolds;
};

/// Everything else SPEC §7 reports, evaluated once at the converged h_m.
struct ConjunctionOutputs {
  double friction_viscous_N_per_m = 0.0;   ///< ∫ (1 − A_e/A) τ dx, signed along +x [N/m]
  double friction_boundary_N_per_m = 0.0;  ///< ∫ (τ0 A_e/A + ς W_a/A) dx, along the sliding [N/m]
  double mass_flow_kg_per_m_s = 0.0;       ///< ρ(u h − h³/(12η) ∂x p) at the minimum film, +x [kg/(m·s)]
  double p_max_Pa = 0.0;                   ///< peak film pressure [Pa]
  double x_rupture_m = 0.0;     ///< film rupture (Reynolds exit); trailing edge if none [m]
  double x_reformation_m = 0.0; ///< end of the cavitated zone; trailing edge if none [m]
  double cavitated_fraction = 0.0;  ///< cavitated share of the face width [-]
  double viscosity_at_min_film_Pa_s = 0.0;
  /// Film fraction θ of the oil leaving at the trailing edge (downstream in
  /// the direction of the sliding) [-]. JFO: the transported θ; Swift–Stieber:
  /// its steady estimate h_r/h (1 without rupture).
  double trailing_film_fraction = 1.0;
  /// Oil film the ring leaves on the liner: ½ θ h at the trailing-edge
  /// face, the layer moving on with the liner at U that carries the Couette
  /// flux (U/2) θ h (the whole outflow at a cavitated exit) [m].
  double oil_film_left_m = 0.0;
  /// Mass balance of the interior control volumes, per unit circumferential
  /// length: net inflow (through the combustion-side face minus through the
  /// crankcase-side face, +x flux convention) [kg/(m·s)] and the content
  /// Σ Δx ρθh (θ = 1 for Swift–Stieber) [kg/m].
  double oil_net_inflow_kg_per_m_s = 0.0;
  double oil_content_kg_per_m = 0.0;
};

struct ConjunctionWorkspace {
  std::vector<double> h_node_m, h_face_m;
  std::vector<double> film_fraction;  ///< θ per node used for the Couette shear [-]
  std::vector<double> area_fraction;  ///< A_e/A per node [-]
  double last_h_min_m = 0.0;          ///< h_m of the last solve (0: none)
  /// Mean-plane interference δ ≥ 0 [m]: the asperities see the separation
  /// h − δ where the film is h (Greenwood–Tripp at λ = (h − δ)/σ, which may
  /// be negative). 0 except when the radial balance found the load beyond
  /// what film and asperities carry at the smallest film allowed
  /// (radial_balance.hpp); set by it, read by every load and output below.
  double asperity_interference_m = 0.0;
  reynolds::Reynolds1DWorkspace reynolds;
  reynolds::Jfo1DWorkspace jfo;       ///< θ and solver state when cavitation = jfo
  // 2D: h_node_m / h_face_m hold the (x, φ) film (Grid2D::Index order,
  // x-faces j·(nx−1)+i); the solver state and a column scratch.
  reynolds::Reynolds2DWorkspace reynolds2d;
  reynolds::Jfo2DWorkspace jfo2d;           ///< 2D JFO: θ per node and solver state
  std::vector<double> inlet_fraction;       ///< 2D starved inlet: θ entering each column [-]
  std::vector<double> column_load_N_per_m;  ///< 2D: ∫ p dx per column, absolute [N/m]
  std::vector<double> column_asperity_N_per_m;  ///< 2D: asperity load per column [N/m]
  std::vector<double> column_min_film_m;    ///< 2D: minimum film of each column [m]
  /// 2D bordered iteration (radial_balance.cpp): the film above h_m, Δ_j + s(x; β_j) [m].
  std::vector<double> base_node_m, base_face_m;
  /// 2D with twist: the film of this slice is not h_m + s(x) (a tilted
  /// column), so its asperity load is summed node by node instead of read
  /// from the face's table (EvaluateSliceOutputs).
  bool tilted_profile = false;
  std::unique_ptr<ConjunctionWorkspace> column;  ///< 2D: one column as a 1D conjunction
};

/// Solves Reynolds at film h_m and integrates the loads.
ConjunctionLoads SolveConjunctionLoads(const ConjunctionModel& model, const ConjunctionCondition& c,
                                       double h_min_m, bool want_slope, ConjunctionWorkspace& ws);

/// The asperity load alone [N/m] at film h_m with the mean-plane
/// interference δ (2D: the mean over the ring's columns), and its slope
/// d/dh_m in *slope_N_per_m2: no film solve.
double AsperityLoad_N_per_m(const ConjunctionModel& model, const ConjunctionCondition& c, double h_min_m,
                            double interference_m, double* slope_N_per_m2);

/// Friction, flow and cavitation positions of the last SolveConjunctionLoads.
/// 2D: the means over the ring's columns (friction, flow, film left, …),
/// the maximum pressure anywhere, and the cavitation positions of the
/// column with the minimum film.
ConjunctionOutputs EvaluateConjunctionOutputs(const ConjunctionModel& model,
                                              const ConjunctionCondition& c,
                                              ConjunctionWorkspace& ws);

/// Oil content per film node of the last solve, ρh (Swift–Stieber) or ρθh
/// (JFO) [kg/m²]: the squeeze history of the next crank step.
void OilContentPerNode(const ConjunctionModel& model, const ConjunctionWorkspace& ws,
                       std::vector<double>& rho_h_kg_m2);

/// The same for a film at rest of uniform clearance h_m and density ρ.
void RestingOilContent(const ConjunctionModel& model, double h_min_m, double rho_kg_m3,
                       std::vector<double>& rho_h_kg_m2);

/// Oil in the conjunction around the whole ring, Σ over interior nodes of
/// (content × cell area) [kg].
double TotalOilContent_kg(const ConjunctionModel& model, const std::vector<double>& rho_h_kg_m2);

}  // namespace ringsim::cycle
