#pragma once
// What a cycle simulation returns (SPEC §7): one row per crank angle, the
// per-stroke extrema of the seed's Tables 4–6, cycle integrals and a run
// summary. Forces are totals around the circumference (per-length × π D).
#include <array>
#include <string>
#include <vector>

namespace ringsim::cycle {

struct CrankStepResult {
  double crank_deg = 0.0;
  double piston_position_m = 0.0;    ///< z from TDC [m]
  double piston_velocity_m_s = 0.0;  ///< U_p, + toward BDC [m/s]
  double cylinder_Pa = 0.0;          ///< p_c [Pa]
  double below_ring_Pa = 0.0;        ///< p_l [Pa]
  double liner_temperature_K = 0.0;
  double viscosity_Pa_s = 0.0;       ///< effective viscosity at the minimum film [Pa·s]
  double h_min_m = 0.0;              ///< minimum film h_m [m]
  double lambda = 0.0;               ///< (h_m − δ)/σ, Stribeck film ratio [-]; < 0 with interference
  /// Mean-plane interference δ of the asperities where film and asperities
  /// at the smallest film allowed could not carry the load (radial_balance.hpp) [m]; 0 otherwise.
  double asperity_interference_m = 0.0;
  double applied_load_N = 0.0;       ///< (w_e + w_g)·πD: tension + gas behind the ring [N]
  double hydrodynamic_load_N = 0.0;  ///< ∫ p dA, absolute film pressure [N]
  double asperity_load_N = 0.0;      ///< W_a [N]
  double friction_viscous_N = 0.0;   ///< f_v on the ring, + toward BDC [N]
  double friction_boundary_N = 0.0;  ///< f_b on the ring, + toward BDC [N]
  double friction_N = 0.0;           ///< f = f_v + f_b, opposes U_p [N]
  double power_W = 0.0;              ///< P = |f U_p| [W]
  double oil_flow_kg_s = 0.0;        ///< ṁ through the conjunction, + toward the crankcase [kg/s]
  double p_max_Pa = 0.0;
  double x_rupture_m = 0.0;
  double x_reformation_m = 0.0;
  double cavitated_fraction = 0.0;
  double trailing_film_fraction = 1.0;  ///< θ of the oil leaving at the trailing edge [-]
  double oil_film_left_m = 0.0;      ///< film the ring leaves on the liner, ½ θ h at the trailing edge [m]
  double supply_film_m = 0.0;        ///< starved inlet: supply film ahead of the ring this step [m]; 0 flooded
  double oil_net_inflow_kg_s = 0.0;  ///< net oil into the conjunction (combustion side − crankcase side) [kg/s]
  double oil_content_kg = 0.0;       ///< oil in the conjunction Σ ρθh dx · πD [kg]
  double twist_rad = 0.0;            ///< β; 0 for the rigid ring
  /// Elastic ring with twist: the groove flank's axial force per unit
  /// neutral-axis length, > 0 onto the lower flank (toward the crankcase)
  /// [N/m], the extreme |m_f| of its twisting moment over the ring [N·m/m]
  /// and the fraction of the ring that pivots on the flank's edge [-]
  /// (cycle/groove_flank.hpp); 0 otherwise.
  double flank_axial_force_N_per_m = 0.0;
  double flank_moment_max_abs_N = 0.0;
  double flank_pivot_fraction = 0.0;
  /// 2D: extrema over the ring's columns of Δ_j = R_b(φ_j) − R_0 − w_j, the
  /// bore deviation less the elastic ring's outward deflection (before the
  /// film's shift to min 0), so delta_max − delta_min is the film's variation
  /// around the ring [m]; 0 in 1D and for a rigid ring in a round bore.
  double delta_min_m = 0.0;
  double delta_max_m = 0.0;
  /// Elastic ring: extrema of its radial (outward) deflection w over the ring's columns [m]; 0 rigid.
  double ring_deflection_min_m = 0.0;
  double ring_deflection_max_m = 0.0;
  /// Elastic ring: film ↔ ring iterations of this step (each a radial
  /// balance, or one film solve for a Swift–Stieber film,
  /// ElasticCoupling::EvaluateOneSolve); 0 rigid.
  int coupling_iterations = 0;
  double balance_residual = 0.0;     ///< relative radial-balance residual [-]
  /// JFO: complementarity violation of an accepted stalled meniscus (0: none) [-]
  double complementarity_violation = 0.0;
  int reynolds_solves = 0;
};

inline constexpr std::array<const char*, 4> kStrokeNames = {"intake", "compression", "power",
                                                             "exhaust"};

struct StrokeSummary {
  std::string name;
  double h_min_m = 0.0;
  double h_max_m = 0.0;
  double power_max_W = 0.0;
  double oil_flow_max_kg_s = 0.0;  ///< max |ṁ| [kg/s]
};

/// The stroke of crank angle θ (SPEC §1): 0 intake [0, 180), 1 compression
/// [180, 360), 2 power [360, 540), 3 exhaust [540, 720); firing TDC opens
/// the power stroke. Angles outside [0, 720) are taken modulo 720°.
int StrokeOf(double crank_deg);

/// The per-stroke extrema of the seed's Tables 4–6 (SPEC §7) over `steps`:
/// min and max of h_m, max P, max |ṁ|. A stroke with no step keeps h_min
/// +∞, h_max −∞ and zeros.
std::array<StrokeSummary, 4> SummariseStrokes(const std::vector<CrankStepResult>& steps);

enum class CycleTermination { kPeriodic, kNotPeriodic, kQuasiStatic };

struct CycleSummary {
  CycleTermination termination = CycleTermination::kPeriodic;
  std::string message;
  int cycles_to_periodic = 0;        ///< cycles run until |h_m(720°) − h_m(0°)| ≤ tolerance
  double periodic_error_m = 0.0;     ///< that difference in the reported cycle [m]
  double cycle_mean_power_W = 0.0;
  double energy_per_cycle_J = 0.0;   ///< ∮ P dt [J]
  double fmep_Pa = 0.0;              ///< ring FMEP = energy per cycle / V_d [Pa]
  double max_balance_residual = 0.0;
  /// Oil balance of the conjunction over the reported cycle (SPEC §5):
  /// |Σ Δt ṁ_net − (M_end − M_start)| / Σ Δt |ṁ_net|, ṁ_net the net inflow
  /// and M the content. Discretely ~solver tolerance with JFO; Swift–Stieber
  /// does not conserve mass in cavitated zones.
  double oil_balance_error = 0.0;
  double oil_net_per_cycle_kg = 0.0;  ///< Σ Δt ṁ_net over the cycle [kg]; → 0 when periodic
  double oil_exchanged_per_cycle_kg = 0.0;  ///< Σ Δt |ṁ_net| [kg], the scale of the two above
  double mean_oil_film_left_m = 0.0;  ///< cycle mean of oil_film_left_m [m]
  double mean_reynolds_solves = 0.0; ///< per crank step, over all cycles run
  /// Elastic ring: film ↔ ring iterations per crank step, over all cycles run; 0 rigid.
  double mean_coupling_iterations = 0.0;
  int max_coupling_iterations = 0;   ///< the most of one crank step (elastic ring)
  /// Reported-cycle steps whose JFO solve accepted a stalled meniscus
  /// (Reynolds1DSummary::complementarity_violation > 0) and the largest
  /// such violation [-]; 0 when every step met the complementarity exactly.
  int stalled_meniscus_steps = 0;
  double max_complementarity_violation = 0.0;
  long total_reynolds_solves = 0;
  double wall_time_s = 0.0;
  /// Physically implausible features of a finite result (cycle/plausibility.hpp);
  /// warnings, not errors: the CLI prints them on stderr and summary.json lists them.
  std::vector<std::string> warnings;
};

/// 2D film around the circumference (empty in 1D), for maps over (θ, φ).
struct CircumferentialResult {
  std::vector<double> phi_rad;  ///< column angles from the gap centre [rad]
  std::vector<char> gap_column;  ///< 1: in the gap sector (no ring)
  /// Per crank step (as CycleResult::steps), per column: minimum film [m]
  /// and film load ∫ p dx (absolute pressure) [N/m].
  std::vector<std::vector<double>> h_min_m, film_load_N_per_m;
};

struct CycleResult {
  std::vector<CrankStepResult> steps;  ///< the periodic cycle, 0 ≤ θ < 720°
  CircumferentialResult circumferential;
  /// supply = "liner": the oil film on the liner at the end of the reported
  /// cycle, per cell along the ring travel (z below the ring's TDC
  /// position) [m]; empty otherwise.
  std::vector<double> liner_z_m, liner_film_m;
  std::array<StrokeSummary, 4> strokes;
  CycleSummary summary;
  /// The elastic ring had out-of-plane modes (twist and the groove flank):
  /// cycle.csv adds the flank's columns.
  bool out_of_plane = false;
};

}  // namespace ringsim::cycle
