#pragma once
// The elastic ring as a conjunction sees it (SPEC §6, seed Eqs. 8–10): the
// split ring's kept modes sampled at the film grid's columns, and the modal
// integrator. Immutable after construction; the time-stepping state lives in
// a RingWorkspace the caller owns (DESIGN.md: model + workspace), so a
// coupling loop may call TrialStep many times per crank step and Commit once.
//
// Per crank step (Δt = Δθ/(6·rpm) s), for a cycle that couples the film:
//   ws.Start(ring, loads at θ_0)                      // once, first step
//   repeat until the film and the ring agree:
//     ring.TrialStep(loads at θ_{n+1}, &ws)           // ζ_{n+1} from ζ_n
//     Δ_k = bore(φ_k) − ws.w(k); β_k = ws.beta(k)     // into h(x, φ_k)
//     re-solve the film → new loads
//   ws.Commit()
// Loads are per unit length of the neutral axis at the columns: radial
// outward q_r = w_e + w_g − w_h − w_a minus its circumferential mean (the
// rigid-ring balance of h_m carries the mean), tangential q_t, axial q_a
// (gas, friction), twisting moment m [N·m/m]; an empty vector is zero.
// ∂w_k/∂q_r,l = Σ_j w_j(φ_k) c_j ℓ_l w_j(φ_l) with c = integrator.compliance()
// for a Newton coupling.
#include <Eigen/Dense>
#include <vector>

#include "ringsim/ring/modal_basis.hpp"
#include "ringsim/ring/modal_integrator.hpp"
#include "ringsim/ring/modes.hpp"
#include "ringsim/ring/ring_model.hpp"
#include "ringsim/ring/structure_spec.hpp"

namespace ringsim::ring {

class ElasticRing;

/// The caller's state: committed (t_n) and trial (t_{n+1}) modal states,
/// and the trial fields at the columns. Sized by ElasticRing::MakeWorkspace.
struct RingWorkspace {
  ModalState committed, trial;
  Eigen::VectorXd force;              ///< Q_{n+1} of the last trial
  Eigen::VectorXd w, v, u, beta;      ///< trial fields at the columns [m, m, m, rad]
  void Commit() { std::swap(committed, trial); }
};

class ElasticRing {
 public:
  /// The split ring of `spec` (elements, kept modes, damping, integrator)
  /// with section `section` and a gap of `gap_at_bore_m` along the bore, in
  /// a bore of diameter `bore_m` and shape `bore`, sampled at `columns_rad`
  /// (from the gap centre), stepping by `dt_s`. Throws
  /// std::invalid_argument for an invalid spec, gap or columns.
  ElasticRing(const SectionProperties& section, const RingStructureSpec& spec, double gap_at_bore_m, double bore_m,
              BoreShape bore, std::vector<double> columns_rad, double dt_s);

  const RingFeModel& model() const { return model_; }
  const RingModes& modes() const { return modes_; }
  const ModalBasis& basis() const { return basis_; }
  const ModalIntegrator& integrator() const { return integrator_; }
  const BoreShape& bore() const { return bore_; }

  RingWorkspace MakeWorkspace() const;
  /// Puts the ring at rest in static equilibrium under the loads
  /// (ζ = Q/ω², ζ̇ = 0, ζ̈ = 0) as the committed state, fields at the columns.
  void Start(const Eigen::VectorXd& q_r, const Eigen::VectorXd& q_t, const Eigen::VectorXd& q_a,
             const Eigen::VectorXd& m_t, RingWorkspace* ws) const;
  /// One step from ws->committed under the loads at t + Δt into ws->trial,
  /// and the trial fields at the columns. No allocation.
  void TrialStep(const Eigen::VectorXd& q_r, const Eigen::VectorXd& q_t, const Eigen::VectorXd& q_a,
                 const Eigen::VectorXd& m_t, RingWorkspace* ws) const;

 private:
  RingFeModel model_;
  RingModes modes_;
  ModalBasis basis_;
  ModalIntegrator integrator_;
  BoreShape bore_;
};

}  // namespace ringsim::ring
