#pragma once
// Static deflection of the free ring under distributed loads (SPEC §6):
// K x = f solved in the flexible modes, x = Σ_flex φ_j (φ_jᵀ f)/ω_j². The
// rigid-body part of f (a net force or moment, which would accelerate a free
// ring) is left out; for a self-equilibrated load this is the exact FE
// solution with the rigid-body motion fixed to zero (mass-orthogonal).
// Closed ring, q_r = q_n cos nφ: w_n = q_n R⁴/(EI (n²−1)²) (inextensible).
#include <Eigen/Dense>

#include "ringsim/ring/modes.hpp"
#include "ringsim/ring/ring_model.hpp"

namespace ringsim::ring {

/// Loads per unit length of the neutral axis; empty functions are zero.
struct DistributedLoad {
  LoadFunction radial_N_m;      ///< q_r, outward positive [N/m]
  LoadFunction tangential_N_m;  ///< q_t, along +φ [N/m]
  LoadFunction axial_N_m;       ///< q_a, along +u [N/m]
  LoadFunction twisting_Nm_m;   ///< m about the tangent, along +β [N·m/m]
};

struct StaticResponse {
  Eigen::VectorXd in_plane;      ///< nodal (w, w', v, v')
  Eigen::VectorXd out_of_plane;  ///< nodal (u, u', β, β')
};

StaticResponse StaticDeflection(const RingFeModel& model, const RingModes& modes, const DistributedLoad& load);

}  // namespace ringsim::ring
