// SPEC §5: node properties and finite-volume assembly of the 1D Reynolds
// equation (seed Eq. 18 without side leakage).
#include "assembly.hpp"

#include <cmath>

namespace ringsim::reynolds::detail {

bool PressureDependent(const lubricant::Lubricant& oil) {
  const auto& s = oil.spec();
  return s.viscosity_model != lubricant::ViscosityModel::kIsoviscous ||
         s.density_model != lubricant::DensityModel::kConstant;
}

void UpdateThinning(const lubricant::Lubricant& oil, const Reynolds1DInput& in,
                    Reynolds1DWorkspace& ws) {
  const int n = static_cast<int>(ws.p_Pa.size());
  const double rate = std::abs(in.sliding_m_s);
  for (int i = 0; i < n; ++i)
    ws.thinning[i] = oil.spec().shear_thinning ? oil.ShearThinned_Pa_s(1.0, rate / in.h_node_m[i]) : 1.0;
}

void BeginProperties(const lubricant::Lubricant& oil, const lubricant::IsothermalOil& iso,
                     Reynolds1DWorkspace& ws) {
  ws.properties_valid = ws.properties_valid && !oil.spec().shear_thinning && ws.properties_oil == iso;
  ws.properties_oil = iso;
}

void UpdateProperties(const lubricant::IsothermalOil& oil, Reynolds1DWorkspace& ws) {
  const int n = static_cast<int>(ws.p_Pa.size());
  const bool reuse = ws.properties_valid;
  const bool constant = oil.PressureIndependent();
  double mu1_const = 0.0, dlneta_const = 0.0, rho_const = 0.0, drho_const = 0.0;
  if (constant) {
    oil.Viscosity(0.0, &mu1_const, &dlneta_const);
    oil.Density(0.0, &rho_const, &drho_const);
  }
  for (int i = 0; i < n; ++i) {
    const double p = ws.p_Pa[i];
    if (reuse && p == ws.p_properties_Pa[i]) continue;  // exactly the same inputs
    ws.p_properties_Pa[i] = p;
    double mu1 = mu1_const, rho = rho_const, drho = drho_const;
    ws.dlneta_dp[i] = dlneta_const;
    if (!constant) {
      oil.Viscosity(p, &mu1, &ws.dlneta_dp[i]);
      oil.Density(p, &rho, &drho);
    }
    const double eta = mu1 * ws.thinning[i];
    const double inv_eta = 1.0 / eta;
    ws.eta_Pa_s[i] = eta;
    ws.rho_kg_m3[i] = rho;
    ws.drho_dp[i] = drho;
    // ρ/η and d(ρ/η)/dp = (ρ' − ρ d ln η/dp)/η, once per node rather than
    // per face and row of the assembly.
    ws.rho_over_eta[i] = rho * inv_eta;
    ws.d_rho_over_eta_dp[i] = (drho - rho * ws.dlneta_dp[i]) * inv_eta;
  }
  ws.properties_valid = true;
}

void UniformProperties(const lubricant::IsothermalOil& oil, double p_Pa, Reynolds1DWorkspace& ws) {
  const int n = static_cast<int>(ws.p_Pa.size());
  double mu1, dlneta, rho, drho;
  oil.Viscosity(p_Pa, &mu1, &dlneta);
  oil.Density(p_Pa, &rho, &drho);
  for (int i = 0; i < n; ++i) {  // as UpdateProperties at p_Pa, bit for bit
    ws.p_properties_Pa[i] = p_Pa;
    const double eta = mu1 * ws.thinning[i];
    const double inv_eta = 1.0 / eta;
    ws.eta_Pa_s[i] = eta;
    ws.dlneta_dp[i] = dlneta;
    ws.rho_kg_m3[i] = rho;
    ws.drho_dp[i] = drho;
    ws.rho_over_eta[i] = rho * inv_eta;
    ws.d_rho_over_eta_dp[i] = (drho - rho * dlneta) * inv_eta;
  }
  ws.properties_valid = true;
}

namespace {

/// The rows of Assemble with its two options fixed at compile time and the
/// arrays as restrict pointers: no branch and no possible aliasing in the
/// loop, which the compiler then vectorises.
template <bool kJacobian, bool kSqueeze>
void AssembleRows(int n, double inv_dx, double u, double squeeze_factor, const double* __restrict p,
                  const double* __restrict rho, const double* __restrict dm,
                  const double* __restrict drho, const double* __restrict k,
                  const double* __restrict couette, const double* __restrict half_cube,
                  const double* __restrict h_face, const double* __restrict h_node,
                  const double* __restrict rho_h_old, double* __restrict lower_out,
                  double* __restrict diag_out, double* __restrict upper_out,
                  double* __restrict a_diag_out, double* __restrict rhs_out,
                  double* __restrict residual_out) {
  for (int i = 1; i + 1 < n; ++i) {
    const double km = k[i - 1], kp = k[i];
    double lower = -km * inv_dx, upper = -kp * inv_dx, diag = (km + kp) * inv_dx;
    a_diag_out[i] = diag;
    double b = -(couette[i] - couette[i - 1]);
    if constexpr (kSqueeze) b -= squeeze_factor * (rho[i] * h_node[i] - rho_h_old[i]);
    rhs_out[i] = b;
    residual_out[i] = diag * p[i] + lower * p[i - 1] + upper * p[i + 1] - b;
    if constexpr (kJacobian) {
      // d(ρ/η)/dp_j: the face conductances depend on both neighbours, the
      // Couette fluxes through ρ, the squeeze term through ρ_i — all within
      // the tridiagonal pattern.
      const double hm = h_face[i - 1], hp = h_face[i];
      const double cm = half_cube[i - 1], cp = half_cube[i];  // ½ h³/12
      const double gm = (p[i] - p[i - 1]) * inv_dx, gp = (p[i] - p[i + 1]) * inv_dx;
      lower += dm[i - 1] * cm * gm - 0.5 * u * drho[i - 1] * hm;
      upper += dm[i + 1] * cp * gp + 0.5 * u * drho[i + 1] * hp;
      diag += dm[i] * (cm * gm + cp * gp) + 0.5 * u * drho[i] * (hp - hm);
      if constexpr (kSqueeze) diag += squeeze_factor * drho[i] * h_node[i];
    }
    lower_out[i] = lower;
    upper_out[i] = upper;
    diag_out[i] = diag;
  }
}

}  // namespace

void Assemble(const Grid1D& g, const Reynolds1DInput& in, Reynolds1DWorkspace& ws, bool jacobian) {
  const int n = g.nodes();
  const double dx = g.dx_m;
  const double inv_dx = 1.0 / dx;
  const double u = in.entrainment_m_s;
  const double* rho = ws.rho_kg_m3.data();
  const double* m = ws.rho_over_eta.data();
  for (int f = 0; f + 1 < n; ++f) {
    const double h = in.h_face_m[f];
    const double h3 = h * h * h;
    ws.k_face[f] = 0.5 * (m[f] + m[f + 1]) * (h3 / 12.0);
    ws.couette_face[f] = u * 0.5 * (rho[f] + rho[f + 1]) * h;
    ws.half_cube_face[f] = h3 / 24.0;
  }
  const bool squeeze = in.dt_s > 0.0;
  const double squeeze_factor = squeeze ? dx / in.dt_s : 0.0;
  auto rows = [&](auto kernel) {
    kernel(n, inv_dx, u, squeeze_factor, ws.p_Pa.data(), rho, ws.d_rho_over_eta_dp.data(),
           ws.drho_dp.data(), ws.k_face.data(), ws.couette_face.data(), ws.half_cube_face.data(),
           in.h_face_m.data(), in.h_node_m.data(), squeeze ? in.rho_h_old_kg_m2.data() : nullptr,
           ws.lower.data(), ws.diag.data(), ws.upper.data(), ws.a_diag.data(), ws.rhs.data(),
           ws.residual.data());
  };
  if (jacobian)
    squeeze ? rows(AssembleRows<true, true>) : rows(AssembleRows<true, false>);
  else
    squeeze ? rows(AssembleRows<false, true>) : rows(AssembleRows<false, false>);
}

}  // namespace ringsim::reynolds::detail
