// Consistent stiffness and mass of the thin curved-beam element (Hermite
// cubics in φ for both fields of a family). The integrands are polynomials of
// degree ≤ 6 in φ, so 4-point Gauss integrates them exactly.
#include "curved_beam_element.hpp"

namespace ringsim::ring::detail {
namespace {

constexpr double kG4x[4] = {0.0694318442029737, 0.3300094782075719, 0.6699905217924281, 0.9305681557970263};
constexpr double kG4w[4] = {0.1739274225687269, 0.3260725774312731, 0.3260725774312731, 0.1739274225687269};
constexpr double kG6x[6] = {0.0337652428984240, 0.1693953067668677, 0.3806904069584015,
                            0.6193095930415985, 0.8306046932331323, 0.9662347571015760};
constexpr double kG6w[6] = {0.0856622461895852, 0.1803807865240693, 0.2339569672863455,
                            0.2339569672863455, 0.1803807865240693, 0.0856622461895852};

using Row = Eigen::Matrix<double, 1, 8>;

// Row vector over the 8 element dofs: a·(field f) + b·(field g) pieces.
Row Combine(const Eigen::Vector4d& f_part, const Eigen::Vector4d& g_part) {
  Row r = Row::Zero();
  for (int i = 0; i < 4; ++i) {
    r(kFieldF[i]) = f_part(i);
    r(kFieldG[i]) = g_part(i);
  }
  return r;
}

template <class Strains>
ElementMatrices Integrate(double radius_m, double length_rad, Strains&& strains) {
  ElementMatrices m;
  m.stiffness.setZero();
  m.mass.setZero();
  const GaussRule rule = Gauss4();
  for (int q = 0; q < rule.size; ++q) {
    const Hermite h = HermiteAt(rule.x[q] * length_rad, length_rad);
    const double ds = rule.w[q] * length_rad * radius_m;  // arc length R dφ
    strains(h, ds, &m);
  }
  return m;
}

}  // namespace

GaussRule Gauss4() { return {4, kG4x, kG4w}; }
GaussRule Gauss6() { return {6, kG6x, kG6w}; }

Hermite HermiteAt(double s, double L) {
  const double x = s / L;
  const double x2 = x * x, x3 = x2 * x;
  Hermite h;
  h.n << 1.0 - 3.0 * x2 + 2.0 * x3, L * (x - 2.0 * x2 + x3), 3.0 * x2 - 2.0 * x3, L * (x3 - x2);
  h.d1 << (6.0 * x2 - 6.0 * x) / L, 1.0 - 4.0 * x + 3.0 * x2, (6.0 * x - 6.0 * x2) / L, 3.0 * x2 - 2.0 * x;
  h.d2 << (12.0 * x - 6.0) / (L * L), (6.0 * x - 4.0) / L, (6.0 - 12.0 * x) / (L * L), (6.0 * x - 2.0) / L;
  return h;
}

ElementMatrices InPlaneElement(const SectionProperties& s, double L) {
  const double R = s.radius_m;
  const double EA = s.youngs_modulus_Pa * s.area_m2;
  const double EI = s.youngs_modulus_Pa * s.in_plane_inertia_m4;
  const double rhoA = s.density_kg_m3 * s.area_m2;
  return Integrate(R, L, [&](const Hermite& h, double ds, ElementMatrices* m) {
    const Row strain = Combine(h.n / R, h.d1 / R);                  // (v' + w)/R
    const Row curvature = Combine(h.d2 / (R * R), -h.d1 / (R * R));  // (w'' − v')/R²
    m->stiffness += ds * (EA * strain.transpose() * strain + EI * curvature.transpose() * curvature);
    const Row nw = Combine(h.n, Eigen::Vector4d::Zero());
    const Row nv = Combine(Eigen::Vector4d::Zero(), h.n);
    m->mass += ds * rhoA * (nw.transpose() * nw + nv.transpose() * nv);
  });
}

ElementMatrices OutOfPlaneElement(const SectionProperties& s, double L) {
  const double R = s.radius_m;
  const double EI = s.youngs_modulus_Pa * s.out_of_plane_inertia_m4;
  const double GJ = s.shear_modulus_Pa * s.torsion_constant_m4;
  const double rhoA = s.density_kg_m3 * s.area_m2;
  const double rhoIp = s.density_kg_m3 * s.polar_inertia_m4;
  return Integrate(R, L, [&](const Hermite& h, double ds, ElementMatrices* m) {
    const Row bending = Combine(-h.d2 / (R * R), h.n / R);   // (β − u''/R)/R
    const Row twist = Combine(h.d1 / (R * R), h.d1 / R);     // (β' + u'/R)/R
    m->stiffness += ds * (EI * bending.transpose() * bending + GJ * twist.transpose() * twist);
    const Row nu = Combine(h.n, Eigen::Vector4d::Zero());
    const Row nb = Combine(Eigen::Vector4d::Zero(), h.n);
    m->mass += ds * (rhoA * nu.transpose() * nu + rhoIp * nb.transpose() * nb);
  });
}

}  // namespace ringsim::ring::detail
