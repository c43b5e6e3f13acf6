#pragma once
// Asperity load integrated over the face of a rigid ring (SPEC §5, seed
// Eq. 22 per node): the film is h_m + s_i at the nodes, so the integrated
// load and its slope are functions of h_m alone,
//   W_a(h_m) = Σ_i w_i W_a/A(h_m + s_i),   dW_a/dh_m = Σ_i w_i d(W_a/A)/dh,
// with w_i the quadrature weights. The radial balance needs both at every
// Reynolds solve; summed node by node they cost two Greenwood–Tripp
// evaluations per node, as much as the film solve itself. For the exact
// functions they are therefore tabulated once per face as piecewise
// Chebyshev interpolants of ln W_a and ln(−dW_a/dh_m) in λ_m = h_m/σ
// (sums of Gaussian tails, so their logarithms are smooth, like the ln G_n
// of the functions themselves): relative error ≤ 1e-12, a few nanoseconds
// per call.
#include <vector>

#include "ringsim/contact/contact.hpp"

namespace ringsim::contact {

class FaceAsperityLoad {
 public:
  FaceAsperityLoad() = default;
  /// offsets s_i ≥ 0 [m] and weights w_i [m] per node (same size).
  FaceAsperityLoad(const AsperityModel& model, std::vector<double> offsets_m,
                   std::vector<double> weights_m);

  /// W_a [N/m] and dW_a/dh_m [N/m per m] at the minimum film h_m.
  void Evaluate(double h_min_m, double* load_N_per_m, double* slope_N_per_m2) const;
  /// The node-by-node sums the table reproduces, over the nodes whose film
  /// is below `cutoff_m` (the table uses 12σ; beyond it nothing counts).
  void Sum(double h_min_m, double cutoff_m, double* load_N_per_m, double* slope_N_per_m2) const;
  bool tabulated() const { return !log_load_.empty(); }

  /// Real-to-nominal contact area A_e/A at one node's film h [-], the
  /// model's AreaFraction: for the exact functions read from a table of
  /// ln(A_e/A) in λ = h/σ ∈ [0, 8] (relative error ≤ 1e-12, a few times
  /// cheaper than F_2 itself, which the friction needs at every node of
  /// every crank step); elsewhere, and for the seed polynomials, evaluated.
  double AreaFraction(double h_m) const;
  bool area_tabulated() const { return !log_area_.empty(); }

 private:
  AsperityModel model_{ContactSpec{}};
  std::vector<double> offsets_m_, weights_m_;
  std::vector<double> log_load_, log_slope_;  ///< Chebyshev coefficients in λ_m
  std::vector<double> log_area_;              ///< Chebyshev coefficients of ln(A_e/A) in λ
};

}  // namespace ringsim::contact
