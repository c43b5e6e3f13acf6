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
  for (int i = 0; i < n; ++i) {
    const double p = ws.p_Pa[i];
    if (reuse && p == ws.p_properties_Pa[i]) continue;  // exactly the same inputs
    ws.p_properties_Pa[i] = p;
    double mu1, rho, drho;
    oil.Viscosity(p, &mu1, &ws.dlneta_dp[i]);
    oil.Density(p, &rho, &drho);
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
  for (int i = 0; i < n; ++i) {
    const double eta = mu1 * ws.thinning[i];
    ws.p_properties_Pa[i] = NAN;  // matches no pressure: evaluated next time
    ws.eta_Pa_s[i] = eta;
    ws.dlneta_dp[i] = dlneta;
    ws.rho_kg_m3[i] = rho;
    ws.drho_dp[i] = drho;
    ws.rho_over_eta[i] = rho / eta;
    ws.d_rho_over_eta_dp[i] = (drho - rho * dlneta) / eta;
  }
  ws.properties_valid = true;
}

void Assemble(const Grid1D& g, const Reynolds1DInput& in, Reynolds1DWorkspace& ws, bool jacobian) {
  const int n = g.nodes();
  const double dx = g.dx_m;
  const double inv_dx = 1.0 / dx;
  const double u = in.entrainment_m_s;
  const double* rho = ws.rho_kg_m3.data();
  const double* m = ws.rho_over_eta.data();
  for (int f = 0; f + 1 < n; ++f) {
    const double h = in.h_face_m[f];
    ws.k_face[f] = 0.5 * (m[f] + m[f + 1]) * (h * h * h / 12.0);
    ws.couette_face[f] = u * 0.5 * (rho[f] + rho[f + 1]) * h;
  }
  const bool squeeze = in.dt_s > 0.0;
  const double squeeze_factor = squeeze ? dx / in.dt_s : 0.0;
  const double* p = ws.p_Pa.data();
  const double* dm = ws.d_rho_over_eta_dp.data();
  const double* drho = ws.drho_dp.data();
  for (int i = 1; i + 1 < n; ++i) {
    const double km = ws.k_face[i - 1], kp = ws.k_face[i];
    double lower = -km * inv_dx, upper = -kp * inv_dx, diag = (km + kp) * inv_dx;
    ws.a_diag[i] = diag;
    double b = -(ws.couette_face[i] - ws.couette_face[i - 1]);
    if (squeeze) b -= squeeze_factor * (rho[i] * in.h_node_m[i] - in.rho_h_old_kg_m2[i]);
    ws.rhs[i] = b;
    ws.residual[i] = diag * p[i] + lower * p[i - 1] + upper * p[i + 1] - b;
    if (jacobian) {
      // d(ρ/η)/dp_j: the face conductances depend on both neighbours, the
      // Couette fluxes through ρ, the squeeze term through ρ_i — all within
      // the tridiagonal pattern.
      const double hm = in.h_face_m[i - 1], hp = in.h_face_m[i];
      const double cm = hm * hm * hm / 24.0, cp = hp * hp * hp / 24.0;  // ½ h³/12
      const double gm = (p[i] - p[i - 1]) * inv_dx, gp = (p[i] - p[i + 1]) * inv_dx;
      lower += dm[i - 1] * cm * gm - 0.5 * u * drho[i - 1] * hm;
      upper += dm[i + 1] * cp * gp + 0.5 * u * drho[i + 1] * hp;
      diag += dm[i] * (cm * gm + cp * gp) + 0.5 * u * drho[i] * (hp - hm);
      if (squeeze) diag += squeeze_factor * drho[i] * in.h_node_m[i];
    }
    ws.lower[i] = lower;
    ws.upper[i] = upper;
    ws.diag[i] = diag;
  }
}

}  // namespace ringsim::reynolds::detail
