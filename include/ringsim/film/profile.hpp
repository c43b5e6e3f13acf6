#pragma once
// Ring face profile s(x) and film assembly h = h_m + s(x; β) + Δ (SPEC §3).
// x ∈ [−b/2, b/2] across the face, from the combustion side to the crankcase.
#include <string>
#include <vector>

namespace ringsim::film {

enum class ProfileKind {
  kParabolic,   ///< s = δ ((x − x_o)/(b/2))²
  kAsymmetric,  ///< two-sided parabola: δ_top on the combustion side of x_o, δ_bottom on the crankcase side
  kTable,       ///< measured profile s(x), interpolated linearly
  kBernstein,   ///< s = Σ_k c_k B_k,n(ξ) − min, ξ = (x + b/2)/b: a smooth low-dimensional profile
};

struct ProfileSpec {
  ProfileKind kind = ProfileKind::kParabolic;
  double crown_height_m = 10e-6;        ///< δ of the parabolic profile [m]
  double offset_m = 0.0;                ///< x_o, position of the profile minimum [m]
  double crown_height_top_m = 10e-6;    ///< δ at the combustion-side edge (asymmetric) [m]
  double crown_height_bottom_m = 10e-6; ///< δ at the crankcase-side edge (asymmetric) [m]
  std::vector<double> table_x_m;        ///< tabulated x [m], strictly increasing, spanning the face
  std::vector<double> table_s_m;        ///< tabulated s(x) [m], min 0
  /// Bernstein coefficients c_0 … c_n of s over the face [m], n ≥ 1. Any
  /// finite values: the polynomial is shifted so that its minimum over the
  /// face is 0 (as a table is), so c need not be ≥ 0; (δ, −δ, δ) is the
  /// parabolic profile of crown height δ and offset 0.
  std::vector<double> bernstein_m;
  /// Rules given face width b: δ ≥ 0, |x_o| < b/2, table covers [−b/2, b/2],
  /// table values finite and ≥ 0, at least 2 finite Bernstein coefficients.
  bool IsValid(double face_width_m, std::string* why) const;
};

/// Immutable face profile of a ring of face width b.
class FaceProfile {
 public:
  FaceProfile(const ProfileSpec& spec, double face_width_m);
  /// s(x) [m] relative to the profile minimum (not twisted).
  double Height_m(double x_m) const;
  /// s(x; β) = s(x) cos β + x sin β (SPEC §3) [m].
  double TwistedHeight_m(double x_m, double twist_rad) const;
  double face_width_m() const { return b_; }
  const ProfileSpec& spec() const { return spec_; }

 private:
  ProfileSpec spec_;
  double b_;
  std::vector<double> bernstein_weights_;  ///< C(n, k) · (c_k − min), for the O(n) evaluation
};

}  // namespace ringsim::film
