#pragma once
// The piston groove's flank reaction on the ring out of plane (SPEC §6,
// Eq. 4: "gas, inertia, friction and groove reaction"; docs/theory.md,
// "Groove flank"). The ring's net axial load presses it onto one flank of
// its groove (lower, toward the crankcase, when > 0); the flank reacts that
// load (the ring does not move axially in the groove: no lift, no transit
// between the flanks) and, through its contact pressure, restrains the
// ring's twist β. The flank contact is a Winkler layer of stiffness k_n
// [Pa/m] over the contact width w_c, centred under the section's centroid:
// a flat ring face tilted by β on it carries the moment −k_β β,
// k_β = k_n w_c³/12, up to the most a contact of width w_c can hold, the
// whole force at its edge, |F| w_c/2; beyond, the ring pivots on the
// flank's edge (an elastic–perfectly-plastic rotational restraint):
//   m_f = clamp(−k_β β, −|F| w_c/2, +|F| w_c/2).
// Piecewise linear, so the twist Newton with −dm_f/dβ (k_β or 0) is an
// active-set iteration that ends in a few updates. All loads here are per
// unit length of the neutral axis (the centroid's circle, radius R).
#include <Eigen/Dense>

#include "ringsim/ring/structure_spec.hpp"

namespace ringsim::cycle {

/// The flank contact of a problem with its defaults resolved (SI).
struct GrooveFlank {
  bool enabled = false;             ///< [ring.structure] groove = "flanks"
  double contact_width_m = 0.0;     ///< w_c [m]
  double stiffness_Pa_per_m = 0.0;  ///< Winkler k_n [Pa/m]
  /// k_β = k_n w_c³/12 [N·m/m per rad]: the full contact's resistance to twist.
  double rotational_stiffness_N() const;
};

/// The flank of `spec` for a ring of radial width a [m]: w_c = a and
/// k_n = kDefaultGrooveModulus_Pa / w_c where the spec gives 0.
GrooveFlank MakeGrooveFlank(const ring::RingStructureSpec& spec, double radial_width_m);

/// The net axial force on the ring per unit neutral-axis length toward the
/// crankcase (+x, onto the lower flank) [N/m]:
///   F = (p_c − p_l) a + f − ρ A ẍ_p,
/// p_c on the top flank and p_l on the bottom one over the radial width a
/// (the flank annulus has area a per unit centroid length; the gas is taken
/// to reach the rough flank contact), f the face friction along +x (per
/// neutral-axis length), ρA = ρ a b the ring's mass per length and ẍ_p the
/// piston's acceleration toward the crankcase (engine::PistonAcceleration_m_s2,
/// d²z/dt², z toward BDC): in the piston's frame the ring feels −ρA ẍ_p,
/// toward the combustion side around the dead centres' TDC (ẍ_p > 0 there).
double FlankAxialForce_N_per_m(double p_c_Pa, double p_l_Pa, double radial_width_m, double friction_N_per_m,
                               double mass_per_length_kg_m, double piston_acceleration_m_s2);

/// The flank's twisting moment on a ring at twist β under axial force F.
struct FlankMoment {
  double moment_N = 0.0;     ///< m_f along +β per unit length [N·m/m]
  double stiffness_N = 0.0;  ///< −dm_f/dβ ≥ 0 [N·m/m per rad]
  bool pivoting = false;     ///< |k_β β| > |F| w_c/2: the ring pivots on the flank's edge
};
/// m_f(β; F) of the flank (header comment); 0 when !flank.enabled
/// or F = 0 (the ring between the flanks: no restraint).
FlankMoment FlankReaction(const GrooveFlank& flank, double axial_force_N_per_m, double beta_rad);

/// The twist Newton's linear solve: d with (I + B diag(c) Bᵀ diag(ℓ k)) d = r
/// by Woodbury (an n_out × n_out solve); B the kept out-of-plane modes' β
/// at the ring's columns (n × n_out), c their step compliance, ℓ the
/// columns' lengths and k ≥ 0 the twist stiffness per column (the film's;
/// the free ring's update in ElasticCoupling::Step).
Eigen::VectorXd TwistNewtonStep(const Eigen::MatrixXd& B, const Eigen::VectorXd& c, const Eigen::VectorXd& length,
                                const Eigen::VectorXd& k, const Eigen::VectorXd& r);

/// The twist of one update of the coupling's iteration with the flank
/// exact and the film linearised about the twist in use, β₀ (ring columns
/// only): the ring's step answer is affine in the moments,
///   β'(m) = β'₀ + B diag(c) Bᵀ diag(ℓ) (m − m₀),
/// the film's moment m_film₀ − k (β − β₀), the flank's m_f(β); their fixed
/// point β = β'(m(β)) is, with β = a + B z, the minimiser of the convex
///   E(z) = ½ zᵀ diag(c)⁻¹ z + Σ ℓ_j [½ k_j (β_j − β₀_j)² − m_film₀_j β_j + φ(β_j)],
/// φ the flank's potential (m_f = −φ′: ½ k_β β² seated, linear in |β| pivoting,
/// a Huber function). Newton on E with an Armijo line search (the flank's
/// k_β ≈ 10³ × the ring's and its pivot make a plain Newton on the fixed
/// point jump across the seated band and back). `answer`: β'₀; `moment`:
/// m₀ (film, friction and flank) that gave it; `film_moment`: m_film₀;
/// `film_stiffness`: k ≥ 0. Modes with c ≤ 0 are left out.
Eigen::VectorXd SolveLinearisedTwist(const Eigen::MatrixXd& B, const Eigen::VectorXd& c, const Eigen::VectorXd& length,
                                     const Eigen::VectorXd& answer, const Eigen::VectorXd& beta,
                                     const Eigen::VectorXd& moment, const Eigen::VectorXd& film_moment,
                                     const Eigen::VectorXd& film_stiffness, const GrooveFlank& flank,
                                     double axial_force_N_per_m);

struct FlankTwist {
  Eigen::VectorXd beta_rad;    ///< β per column [rad]
  Eigen::VectorXd moment_N;    ///< the flank's m_f per column [N·m/m]
  int iterations = 0;          ///< Newton updates
  double change_rad = 0.0;     ///< max |β' − β| of the last state [rad]
  bool converged = false;
};
/// The static twist of a ring on its flank under applied moments m_a per
/// column (no film): β = B diag(c) Bᵀ diag(ℓ) (m_a + m_f(β)), c = 1/ω² of the
/// kept out-of-plane modes, by Newton (TwistNewtonStep) until max |β' − β|
/// ≤ tolerance, each update a SolveLinearisedTwist (exact here: no film).
/// The ring-and-flank part of the coupling's twist iteration
/// (ElasticCoupling::Step) without the film; tests check it in closed form.
FlankTwist SolveTwistOnFlank(const Eigen::MatrixXd& B, const Eigen::VectorXd& compliance,
                             const Eigen::VectorXd& length, const Eigen::VectorXd& applied_N,
                             double axial_force_N_per_m, const GrooveFlank& flank, double tolerance_rad,
                             int max_iterations);

}  // namespace ringsim::cycle
