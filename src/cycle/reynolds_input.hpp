#pragma once
// Private to the cycle module: a conjunction's film and operating condition
// as the input of a Reynolds solver, 1D or 2D (one place for the SPEC §1
// frame: the ring at rest, the liner sliding at U, entrainment u = U/2).
#include <cmath>

#include "ringsim/cycle/conjunction.hpp"
#include "conjunction2d.hpp"

namespace ringsim::cycle::detail {

/// Reynolds1DInput or Reynolds2DInput from the film in ws (nodes, and the
/// x-faces in h_face_m) and the condition c.
template <class Input>
Input ReynoldsInput(const ConjunctionCondition& c, const ConjunctionWorkspace& ws) {
  Input in;
  in.h_node_m = ws.h_node_m;
  if constexpr (requires { in.h_xface_m; }) in.h_xface_m = ws.h_face_m;
  else in.h_face_m = ws.h_face_m;
  in.sliding_m_s = c.sliding_m_s;
  // SPEC §1: ring at rest, u = U/2. The kinematics leave |U| ~ 1e-15 m/s at
  // exactly 0° and 180°; that roundoff is rest (kDeadCentreSpeed_m_s, as the
  // starved inlet takes it). In JFO without squeeze (quasi-static mode) a
  // roundoff Couette flux would be the only θ transport, its rows
  // (∂R/∂θ ~ u ρh) swamped by the roundoff of the pressure-driven fluxes,
  // and the set never settled (robustness sweep, docs/reliability.md).
  in.entrainment_m_s = std::abs(c.sliding_m_s) <= kDeadCentreSpeed_m_s ? 0.0 : 0.5 * c.sliding_m_s;
  in.p_combustion_Pa = c.p_combustion_Pa;
  in.p_crankcase_Pa = c.p_crankcase_Pa;
  in.temperature_K = c.temperature_K;
  in.dt_s = c.dt_s;
  in.rho_h_old_kg_m2 = c.rho_h_old_kg_m2;
  return in;
}

}  // namespace ringsim::cycle::detail
