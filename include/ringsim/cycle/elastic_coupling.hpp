#pragma once
// The elastic ring coupled to the 2D film at one crank step (SPEC §3, §6,
// seed Eq. 1; docs/theory.md, "Elastic ring in the cycle"). The film is
//   h(x, φ_j) = h_m + s(x) + Δ_j,  Δ_j = R_b(φ_j) − R_0 − w_j − min over the ring's columns,
// w_j the ring's radial (outward) deflection at column j. The ring is loaded
// by the net radial load per column q_j = w_e + w_g − (W_h + W_a)_j minus its
// mean over the ring (the mean is balanced by h_m, the rigid-body part). Per
// step: radial balance at the current Δ → column loads → ring trial step →
// Δ' = bore − w; Δ is updated by a Newton step on Δ − Δ'(Δ) whose Jacobian
// takes the film stiffness of each column (its load change under a uniform
// shift of h_m) as diagonal and the ring's step compliance exactly, until no
// column's Δ moves more than [ring.structure] coupling_tolerance_nm. Where
// that Newton stalls (the film's coupling between columns matters: thin
// films near firing TDC), GMRES preconditioned by it finds the exact Newton
// step from a few probed balances (Jacobian-free Newton–Krylov). With a
// Swift–Stieber film the diagonal Newton's evaluations solve the film once
// and move h_m with Δ (EvaluateOneSolve) instead of balancing h_m first.
#include <span>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "ringsim/cycle/conjunction.hpp"
#include "ringsim/cycle/groove_flank.hpp"
#include "ringsim/cycle/radial_balance.hpp"
#include "ringsim/ring/elastic_ring.hpp"

namespace ringsim::cycle {

/// cycle::BoreSpec (orders n with a_n, b_n) → ring::BoreShape (a_n, b_n at
/// index n − 2), plus a measured table's orders 2..8 (its Fourier
/// coefficients; the film's Δ(φ) takes the table itself). Throws
/// ringsim::InputError for an order below 2.
ring::BoreShape RingBoreShape(const BoreSpec& bore);

/// The oil at rest before the first step under an elastic ring that starts
/// conformed to the bore (Δ = 0, the first Step's start): ρ (h_m + s(x)) on
/// every column [kg/m²] (RestingOilContent takes the rigid ring's Δ).
void ElasticRestingOilContent(const ConjunctionModel& model, double h_min_m, double rho_kg_m3,
                              std::vector<double>& rho_h_kg_m2);

struct CouplingSummary {
  bool converged = false;
  int iterations = 0;         ///< film ↔ ring iterations spent (radial balances or one-solve evaluations)
  int reynolds_solves = 0;    ///< conjunction solves of all of them
  double change_m = 0.0;      ///< max |Δ_j change| of the last iteration [m]
  BalanceSummary balance;     ///< the radial balance at the accepted Δ
  /// Extrema over the ring's columns of R_b − R_0 − w (before the shift to
  /// min 0) at the accepted step [m].
  double delta_min_m = 0.0, delta_max_m = 0.0;
  double deflection_min_m = 0.0, deflection_max_m = 0.0;  ///< of w over the ring's columns [m]
  /// Twist (out_of_plane_modes > 0): the ℓ-weighted mean of β_j over the
  /// ring's columns, and its extreme |β_j| [rad]; 0 without twist.
  double twist_mean_rad = 0.0, twist_max_abs_rad = 0.0;
  int twist_iterations = 0;   ///< twist updates (outer iterations) of the step [-]
  double twist_change_rad = 0.0;  ///< max |β'_j − β_j| of the accepted state [rad]
  /// Groove flank (twist only; cycle/groove_flank.hpp): the net axial force
  /// per unit neutral-axis length, > 0 onto the lower flank [N/m] (uniform
  /// around the ring), the extreme |m_f,j| of the flank's twisting moment
  /// [N·m/m] and the ℓ-weighted fraction of the ring that pivots on the
  /// flank's edge (m_f at its capacity) [-]; 0 with groove = "none" (the
  /// force still reported).
  double flank_axial_force_N_per_m = 0.0;
  double flank_moment_max_abs_N = 0.0;
  double flank_pivot_fraction = 0.0;
  std::string message;        ///< why it stopped, when not converged
};

/// The ring of a problem with model = "elastic" and a 2D film; it keeps the
/// ring's time-stepping state between crank steps. Throws InputError for a
/// 1D film.
class ElasticCoupling {
 public:
  /// `model` must outlive this object; `dt_s` is the crank step's time [s].
  ElasticCoupling(const ConjunctionModel& model, double dt_s);

  /// Couples film and ring for condition `c` (its column_offset_m is
  /// replaced) and applied load w_e + w_g [N/m]. The first call puts the
  /// ring in static equilibrium under its loads; later calls take one
  /// time step from the last committed state. Leaves `ws` at the film of the
  /// accepted Δ (offsets()).
  CouplingSummary Step(ConjunctionCondition c, double applied_N_per_m, double h_guess_m, ConjunctionWorkspace& ws);
  /// Accepts the last Step as the state at this crank angle.
  void Commit();
  /// The friction force on the ring per unit face length along +x [N/m]
  /// of the last accepted step: its lever (half the radial width, face to
  /// centroid) adds a twisting moment to the next steps (lagged one step).
  void SetFriction(double friction_N_per_m) { friction_N_per_m_ = friction_N_per_m; }
  /// The piston's acceleration d²z/dt² (toward the crankcase) at the next
  /// Step [m/s²]: the ring's inertia in the axial force on the groove flank.
  void SetPistonAcceleration(double acceleration_m_s2) { acceleration_m_s2_ = acceleration_m_s2; }
  /// β_j of the last Step [rad] (empty without out-of-plane modes).
  std::span<const double> twists() const { return beta_; }
  /// The twisting moment per unit neutral-axis length at every column of
  /// the film in `ws` (condition `c`, film offsets and twists as composed
  /// there) and the lagged friction: into m [N·m/m] (zero in the gap).
  void TwistMoments(const ConjunctionWorkspace& ws, Eigen::VectorXd& m) const;

  /// Δ_j of the last Step (≥ 0, min 0 over the ring's columns) [m].
  std::span<const double> offsets() const { return offset_; }
  const ring::ElasticRing& ring() const { return ring_; }

 private:
  /// The in-plane coupling at the twist in c.column_twist_rad. When it
  /// fails with one-solve evaluations it runs again from the Δ it started
  /// at with the radial balance at every evaluation, and when that fails
  /// with full steps allowed (trusted relaxation), once more with
  /// coupling_relaxation throughout.
  CouplingSummary StepInPlane(ConjunctionCondition c, double applied_N_per_m, double h_guess_m,
                              ConjunctionWorkspace& ws);
  /// One attempt; `trust`: the relaxation may go to the full step;
  /// `one_solve`: the diagonal Newton evaluates with one film solve
  /// (EvaluateOneSolve), else with the radial balance.
  CouplingSummary StepInPlaneOnce(ConjunctionCondition c, double applied_N_per_m, double h_guess_m,
                                  ConjunctionWorkspace& ws, bool trust, bool one_solve);
  void NetLoads(const ConjunctionWorkspace& ws);
  void Deflect();
  /// Radial balance at Δ (offsets()), the ring's answer and the mismatch
  /// into `s`; false (s.message set) when the balance fails. With
  /// `one_solve`, one film solve instead where EvaluateOneSolve applies
  /// (s.balance.converged then tells whether the load is balanced).
  bool Evaluate(ConjunctionCondition& c, double applied_N_per_m, double& h_m, ConjunctionWorkspace& ws,
                CouplingSummary& s, bool one_solve = false);
  /// Δ = bore − W ζ on every column, shifted to min 0 over the ring.
  void OffsetFromModes(const Eigen::VectorXd& zeta);
  /// The ζ whose W ζ (plus a constant) fits bore − Δ on the ring's columns.
  Eigen::VectorXd ModesFromOffset() const;
  /// The Newton step from Δ (offsets()) into direction_, from base_offset_;
  /// with the film's load R above the applied one [N/m] (a one-solve
  /// evaluation) also h_m's step to balance it.
  void NewtonDirection(const std::vector<double>& stiffness, double h_min_m, double load_residual_N_per_m = 0.0);
  /// The film at Δ (offsets()) and h_m solved once, without the radial
  /// balance's iteration on h_m: its load residual is left to the coupling's
  /// Newton step (NewtonDirection), which moves Δ and h_m together. False
  /// (nothing recorded but the solves) when the solve fails or leaves a
  /// residual above kOneSolveResidual, or h_m is at the balance's bounds:
  /// the caller then runs the radial balance.
  bool EvaluateOneSolve(const ConjunctionCondition& c, double applied_N_per_m, double& h_m, ConjunctionWorkspace& ws,
                        CouplingSummary& s);
  /// The step's compliance of in-plane entry j (static: 1/ω², 0 for a rigid-body mode).
  double ModalCompliance(int j) const;
  /// The Newton step with the film's Jacobian exact in its action (GMRES
  /// on probed radial balances, preconditioned by DiagonalNewtonSolve), as
  /// NewtonDirection from the evaluated state in `ws` (left at a probe's
  /// film); false when a probe's balance fails before any product.
  bool KrylovDirection(ConjunctionCondition& c, double applied_N_per_m, const std::vector<double>& stiffness,
                       double h_min_m, ConjunctionWorkspace& ws, CouplingSummary& s);
  /// The diagonal-film Newton's linear solve: δ with (I + W A) δ = residual
  /// on the ring's columns (k: their film stiffness).
  Eigen::VectorXd DiagonalNewtonSolve(const Eigen::VectorXd& k, const Eigen::VectorXd& residual) const;
  /// δ (ring's columns) → direction_, dh_direction_, relative_move_ and
  /// base_offset_ = Δ, within the trust region.
  void SetDirection(const Eigen::VectorXd& delta, const Eigen::VectorXd& k, double h_min_m, double dh_load_m = 0.0);
  /// The ring's columns' stiffness k and mismatch Δ' − Δ.
  void RingColumns(const std::vector<double>& stiffness, Eigen::VectorXd& k, Eigen::VectorXd& mismatch) const;
  /// Δ = base_offset_ + fraction · direction_, shifted to min 0; returns
  /// the change of h_m the linearised balance predicts for it (the start of
  /// the next radial balance) [m].
  double StepAlong(double fraction);

  const ConjunctionModel& model_;
  ring::ElasticRing ring_;
  ring::RingWorkspace rws_;
  bool started_ = false;       ///< a state has been committed
  /// The film is Swift–Stieber by active set: the diagonal Newton may
  /// evaluate with one film solve (EvaluateOneSolve).
  bool one_solve_ = false;
  bool one_solve_evaluated_ = false;  ///< the last Evaluate took one film solve
  /// Accepted Δ of the last two committed steps [m]; the next StepInPlane
  /// starts from their linear extrapolation when extrapolate_ is set.
  std::vector<double> committed_offset_, previous_offset_;
  int committed_steps_ = 0;
  bool extrapolate_ = false;
  double face_to_axis_;        ///< (D/2)/R: load per face length → per neutral-axis length
  std::vector<int> ring_cols_;
  std::vector<double> bore_m_;     ///< R_b − R_0 at every column [m]
  std::vector<double> offset_;     ///< Δ in use [m]
  std::vector<double> target_;     ///< Δ' = bore − w shifted [m]
  std::vector<double> base_offset_, direction_;  ///< the line search's start and Newton step [m]
  /// Largest |δ_j| / (h_m + Δ_j) of direction_ over the ring's columns [-].
  double relative_move_ = 0.0;
  double dh_direction_ = 0.0;  ///< δh_m = −Σkδ/Σk of the linearised balance for direction_ [m]
  double dh_load_ = 0.0;       ///< δh_m = n R/Σk that balances a one-solve evaluation's load residual R [m]
  Eigen::VectorXd q_r_, empty_;    ///< net radial load per neutral-axis length [N/m]
  Eigen::MatrixXd w_ring_;         ///< in-plane mode shapes w at the ring's columns
  Eigen::VectorXd length_ring_;    ///< ℓ at the ring's columns [m]
  // Twist (SPEC §3, §6): active with out-of-plane modes.
  bool twist_ = false;
  double half_radial_m_ = 0.0;     ///< a/2: lever of the face friction about the centroid [m]
  double friction_N_per_m_ = 0.0;  ///< last accepted step's friction along +x [N/m]
  std::vector<double> beta_;       ///< β_j in use [rad]
  Eigen::VectorXd m_t_;            ///< twisting moment per neutral-axis length, film + friction + flank [N·m/m]
  Eigen::MatrixXd b_ring_;         ///< out-of-plane mode shapes β at the ring's columns
  // Groove flank (SPEC §6, Eq. 4; cycle/groove_flank.hpp), with twist.
  GrooveFlank flank_;
  double mass_per_length_kg_m_ = 0.0;  ///< ρ a b [kg/m]
  double acceleration_m_s2_ = 0.0;     ///< piston d²z/dt² of the step [m/s²]
  double axial_N_per_m_ = 0.0;         ///< F of the step [N/m]
  Eigen::VectorXd m_film_;             ///< the film's and friction's part of m_t_ [N·m/m]
  /// m_t_ = m_film_ + the flank's m_f(β_j) at β in use.
  void AddFlankMoments();
};

}  // namespace ringsim::cycle
