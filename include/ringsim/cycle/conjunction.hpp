#pragma once
// The ring–liner conjunction at one instant (SPEC §5): film assembly for a
// rigid ring h = h_m + s(x), Reynolds with cavitation, Greenwood–Tripp
// asperity load, viscous + boundary friction, oil flow.
#include <span>
#include <vector>

#include "ringsim/contact/contact.hpp"
#include "ringsim/contact/face_asperity_load.hpp"
#include "ringsim/cycle/problem.hpp"
#include "ringsim/film/profile.hpp"
#include "ringsim/lubricant/lubricant.hpp"
#include "ringsim/reynolds/jfo1d.hpp"
#include "ringsim/reynolds/reynolds1d.hpp"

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

 private:
  Problem problem_;
  reynolds::Grid1D grid_;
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
};

/// Loads per unit circumferential length at one h_m.
struct ConjunctionLoads {
  double film_N_per_m = 0.0;       ///< ∫ p dx, absolute film pressure [N/m]
  double film_gauge_N_per_m = 0.0; ///< ∫ (p − p_cav) dx [N/m]
  double asperity_N_per_m = 0.0;   ///< ∫ W_a/A dx [N/m]
  double slope_N_per_m2 = 0.0;     ///< d(film + asperity)/dh_m [N/m per m] (if requested)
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
  reynolds::Reynolds1DWorkspace reynolds;
  reynolds::Jfo1DWorkspace jfo;       ///< θ and solver state when cavitation = jfo
};

/// Solves Reynolds at film h_m and integrates the loads.
ConjunctionLoads SolveConjunctionLoads(const ConjunctionModel& model, const ConjunctionCondition& c,
                                       double h_min_m, bool want_slope, ConjunctionWorkspace& ws);

/// Friction, flow and cavitation positions of the last SolveConjunctionLoads.
ConjunctionOutputs EvaluateConjunctionOutputs(const ConjunctionModel& model,
                                              const ConjunctionCondition& c,
                                              ConjunctionWorkspace& ws);

}  // namespace ringsim::cycle
