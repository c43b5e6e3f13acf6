#pragma once
// Shared by the 1D Reynolds tests: an isoviscous, incompressible oil and a
// film h(x) sampled on a grid at nodes and faces, as solver input.
#include <vector>

#include "ringsim/lubricant/lubricant.hpp"
#include "ringsim/reynolds/grid.hpp"
#include "ringsim/reynolds/reynolds1d.hpp"

namespace ringsim::reynolds::testing {

inline lubricant::Lubricant IsoviscousOil(double eta_Pa_s, double rho_kg_m3) {
  lubricant::OilSpec s;
  s.viscosity_model = lubricant::ViscosityModel::kIsoviscous;
  s.isoviscous_Pa_s = eta_Pa_s;
  s.density_model = lubricant::DensityModel::kConstant;
  s.density_kg_m3 = rho_kg_m3;
  return lubricant::Lubricant(s);
}

/// A film h(x) on a grid, with its face values.
struct Film {
  Grid1D grid;
  std::vector<double> node, face;
  template <class F>
  Film(double width, int nodes, F&& h) : grid(width, nodes) {
    for (double x : grid.x_m) node.push_back(h(x));
    for (double x : grid.x_face_m) face.push_back(h(x));
  }
  /// Steady input at entrainment u (sliding 2u), both edges at p_edges.
  Reynolds1DInput Input(double u, double p_edges) const {
    Reynolds1DInput in;
    in.h_node_m = node;
    in.h_face_m = face;
    in.entrainment_m_s = u;
    in.sliding_m_s = 2.0 * u;
    in.p_combustion_Pa = in.p_crankcase_Pa = p_edges;
    return in;
  }
};

}  // namespace ringsim::reynolds::testing
