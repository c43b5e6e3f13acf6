// The split ring (free–free at the gap): rigid-body modes, mode count and
// order, convergence under refinement, an independent Ritz solution of the
// same free–free arc, and interlacing with the closed ring.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "ring_test_util.hpp"
#include "ringsim/ring/static_response.hpp"
#include "tolerance.hpp"

namespace ringsim::ring {
namespace {

using testing::kBore_m;
using testing::SeedSection;

constexpr double kGap_m = 0.15e-3;

RingModes Split(int elements, double gap_m = kGap_m) {
  return ComputeModes(AssembleRing(SeedSection(), SplitRingGeometry(gap_m, kBore_m, elements)));
}

std::vector<double> Flexible(const FamilyModes& f, int count) {
  std::vector<double> out;
  for (int j = 0; j < count; ++j) out.push_back(f.FrequencyHz(f.rigid + j));
  return out;
}

TEST(SplitRing, SixRigidBodyModesThenAscendingFlexibleModes) {
  const RingModes m = Split(72);
  EXPECT_EQ(m.rigid_body_modes(), 6);
  EXPECT_EQ(m.in_plane.rigid, 3);
  EXPECT_EQ(m.out_of_plane.rigid, 3);
  EXPECT_EQ(m.in_plane.size(), 4 * 73);  // (w, w', v, v') at 73 nodes, nothing fixed
  EXPECT_EQ(m.in_plane.flexible(), 4 * 73 - 3);
  EXPECT_LT(m.in_plane.rigid_residual, 1e-6);
  EXPECT_LT(m.out_of_plane.rigid_residual, 1e-6);
  for (const FamilyModes* f : {&m.in_plane, &m.out_of_plane}) {
    EXPECT_EQ(f->FrequencyHz(0), 0.0);
    EXPECT_GT(f->FrequencyHz(f->rigid), 10.0);  // a clear gap above the rigid ones
    for (int j = f->rigid + 1; j < f->size(); ++j) EXPECT_GE(f->omega2(j), f->omega2(j - 1));
  }
  // The gap breaks the closed ring's degenerate pairs: no two of the lowest coincide.
  const auto in = Flexible(m.in_plane, 8);
  for (std::size_t j = 1; j < in.size(); ++j) EXPECT_GT(in[j] / in[j - 1], 1.05);
  std::printf("split ring (72 el): in-plane");
  for (double f : in) std::printf(" %.2f", f);
  std::printf(" Hz\nout-of-plane");
  for (double f : Flexible(m.out_of_plane, 8)) std::printf(" %.2f", f);
  std::printf(" Hz\n");
}

std::vector<double> RitzFrequencies(ModeFamily fam, int basis, int count);

TEST(SplitRing, FrequenciesConvergeUnderRefinement) {
  // Hermite cubics, energy of second derivatives: eigenvalue error O(h⁴) at
  // least (Strang & Fix); observed against the converged Ritz values.
  const RingModes a = Split(12), b = Split(24), c = Split(48);
  for (const ModeFamily fam : {ModeFamily::kInPlane, ModeFamily::kOutOfPlane}) {
    const auto ref = RitzFrequencies(fam, 40, 5);
    const auto fa = Flexible(a.Family(fam), 5), fb = Flexible(b.Family(fam), 5), fc = Flexible(c.Family(fam), 5);
    for (int j = 0; j < 5; ++j) {
      const double ea = fa[j] - ref[j], eb = fb[j] - ref[j], ec = fc[j] - ref[j];
      const double order1 = std::log2(ea / eb), order2 = std::log2(eb / ec);
      std::printf("%s mode %d: errors %.3e %.3e %.3e (12/24/48 el), observed order %.2f, %.2f\n",
                  fam == ModeFamily::kInPlane ? "in-plane" : "out-of-plane", j + 1, ea / ref[j], eb / ref[j],
                  ec / ref[j], order1, order2);
      EXPECT_GT(ec, 0.0);  // conforming FE: from above
      EXPECT_GT(order2, 3.5) << "mode " << j;
      EXPECT_LT(order2, 6.5) << "mode " << j;
    }
  }
  EXPECT_LT(a.in_plane.rigid_residual, 1e-2);
  EXPECT_LT(b.in_plane.rigid_residual, a.in_plane.rigid_residual / 8);  // the rigid modes converge to 0 too
}

// Rayleigh–Ritz of the same free–free arc with a global Legendre basis
// (spectral convergence, no mesh, no assembly): w, v (or u, β) = Σ c_k P_k(x),
// φ = φ_c + (Θ/2) x. Free ends need no constraint on the basis.
struct Legendre {
  std::vector<double> p, d1, d2;  // d/dx
};
Legendre LegendreAt(int count, double x) {
  Legendre l{std::vector<double>(count), std::vector<double>(count), std::vector<double>(count)};
  l.p[0] = 1.0;
  if (count > 1) l.p[1] = x, l.d1[1] = 1.0;
  for (int k = 1; k + 1 < count; ++k) {
    l.p[k + 1] = ((2 * k + 1) * x * l.p[k] - k * l.p[k - 1]) / (k + 1);
    l.d1[k + 1] = l.d1[k - 1] + (2 * k + 1) * l.p[k];
    l.d2[k + 1] = l.d2[k - 1] + (2 * k + 1) * l.d1[k];
  }
  return l;
}

void GaussLegendre(int n, std::vector<double>* x, std::vector<double>* w) {
  x->resize(n);
  w->resize(n);
  for (int i = 0; i < n; ++i) {
    double t = std::cos(M_PI * (i + 0.75) / (n + 0.5));
    for (int it = 0; it < 100; ++it) {
      const Legendre l = LegendreAt(n + 1, t);
      const double dt = l.p[n] / l.d1[n];
      t -= dt;
      if (std::abs(dt) < 1e-15) break;
    }
    const Legendre l = LegendreAt(n + 1, t);
    (*x)[i] = t;
    (*w)[i] = 2.0 / ((1.0 - t * t) * l.d1[n] * l.d1[n]);
  }
}

std::vector<double> RitzFrequencies(ModeFamily fam, int basis, int count) {
  const SectionProperties s = SeedSection();
  const double R = s.radius_m;
  const double theta = 2.0 * M_PI - kGap_m / (0.5 * kBore_m);
  const double j = 2.0 / theta;  // d/dφ = j d/dx
  const int n = 2 * basis;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n), M = Eigen::MatrixXd::Zero(n, n);
  std::vector<double> xs, ws;
  GaussLegendre(3 * basis, &xs, &ws);
  for (std::size_t q = 0; q < xs.size(); ++q) {
    const Legendre l = LegendreAt(basis, xs[q]);
    const double ds = ws[q] / j * R;
    Eigen::VectorXd e1 = Eigen::VectorXd::Zero(n), e2 = e1, nf = e1, ng = e1;
    for (int k = 0; k < basis; ++k) {
      const double P = l.p[k], D1 = j * l.d1[k], D2 = j * j * l.d2[k];
      nf(k) = P;
      ng(basis + k) = P;
      if (fam == ModeFamily::kInPlane) {  // ε = (v' + w)/R, κ = (w'' − v')/R²
        e1(k) = P / R, e1(basis + k) = D1 / R;
        e2(k) = D2 / (R * R), e2(basis + k) = -D1 / (R * R);
      } else {  // κ_b = (β − u''/R)/R, τ = (β' + u'/R)/R
        e1(k) = -D2 / (R * R), e1(basis + k) = P / R;
        e2(k) = D1 / (R * R), e2(basis + k) = D1 / R;
      }
    }
    const double E = s.youngs_modulus_Pa;
    const double k1 = fam == ModeFamily::kInPlane ? E * s.area_m2 : E * s.out_of_plane_inertia_m4;
    const double k2 = fam == ModeFamily::kInPlane ? E * s.in_plane_inertia_m4 : s.shear_modulus_Pa * s.torsion_constant_m4;
    const double m2 = fam == ModeFamily::kInPlane ? s.area_m2 : s.polar_inertia_m4;
    K += ds * (k1 * e1 * e1.transpose() + k2 * e2 * e2.transpose());
    M += ds * s.density_kg_m3 * (s.area_m2 * nf * nf.transpose() + m2 * ng * ng.transpose());
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M);
  std::vector<double> f;
  for (int i = 3; i < 3 + count; ++i) f.push_back(std::sqrt(es.eigenvalues()(i)) / (2 * M_PI));
  return f;
}

TEST(SplitRing, AgreesWithAnIndependentRitzSolutionOfTheFreeFreeArc) {
  const RingModes m = Split(96);
  for (const ModeFamily fam : {ModeFamily::kInPlane, ModeFamily::kOutOfPlane}) {
    const auto ritz = RitzFrequencies(fam, 40, 6);
    const auto fe = Flexible(m.Family(fam), 6);
    for (int j = 0; j < 6; ++j) {
      std::printf("%s mode %d: FE(96) %.6f Hz, Ritz(40 Legendre) %.6f Hz, %+.2e\n",
                  fam == ModeFamily::kInPlane ? "in-plane" : "out-of-plane", j + 1, fe[j], ritz[j], fe[j] / ritz[j] - 1);
      EXPECT_REL_NEAR(fe[j], ritz[j], 1e-5) << "mode " << j;
    }
  }
}

TEST(SplitRing, UniformPressureOpensTheGapByTheClosedForm) {
  // Curved-beam theory of the split ring (unit-load method): a uniform
  // outward load q gives M(ψ) = qR²(1 − cos ψ) from a free end, and the ends
  // move apart along the tangent by δ = ∫ M R(1 − cos ψ)/(EI) R dψ = 3π q R⁴/EI
  // (inextensible) — the piston-ring relation F_t = EI m/(3πR³), q = F_t/R.
  const double q = 270.0;
  DistributedLoad load;
  load.radial_N_m = [q](double) { return q; };
  auto opening = [&](const SectionProperties& s, int elements, double gap_m = kGap_m) {
    const RingFeModel model = AssembleRing(s, SplitRingGeometry(gap_m, kBore_m, elements));
    const StaticResponse r = StaticDeflection(model, ComputeModes(model), load);
    const RingGeometry& g = model.geometry;
    return EvaluateField(g, r.in_plane, g.start_rad()).second -
           EvaluateField(g, r.in_plane, g.start_rad() + g.span_rad()).second;
  };
  const SectionProperties seed = SeedSection();
  const double closed = 3.0 * M_PI * q * std::pow(seed.radius_m, 4) / (seed.youngs_modulus_Pa * seed.in_plane_inertia_m4);
  // With the membrane term ∫N n/(EA) ds, N = qR(1 − cos ψ), n = −cos ψ: the
  // factor 1 + I/(3AR²). A vanishing cut (1e-7 m) isolates it; the real gap
  // adds its O(g) share (the arc's missing load: a net force qRg, balanced
  // by the ring's inertia in the free–free static problem).
  const double stretch = 1.0 + seed.in_plane_inertia_m4 / (3.0 * seed.area_m2 * seed.radius_m * seed.radius_m);
  const double thin_cut = opening(seed, 72, 1e-7);
  const double at72 = opening(seed, 72), at96 = opening(seed, 96);
  std::printf("gap opening under %.0f N/m: 3πqR⁴/EI = %.6e m; FE, 1e-7 m cut: %+.3e (closed form with stretch %+.3e); "
              "0.15 mm gap: %+.3e (72 el), %+.3e (96 el)\n",
              q, closed, thin_cut / closed - 1, stretch - 1, at72 / closed - 1, at96 / closed - 1);
  EXPECT_REL_NEAR(thin_cut, closed * stretch, 2e-5);
  EXPECT_REL_NEAR(at72, closed, 2e-3);
  EXPECT_REL_NEAR(at72, at96, 1e-5);
}

TEST(SplitRing, InterlacesWithTheClosedRing) {
  // Closing a zero-width cut adds 4 constraints per family (the end dofs
  // coincide), so λ_i(split) ≤ λ_i(closed) ≤ λ_{i+4}(split) (Rayleigh).
  const RingModes open = ComputeModes(AssembleRing(SeedSection(), [] {
    RingGeometry g;
    g.gap_rad = 0.0;
    g.elements = 48;
    return g;
  }()));
  const RingModes closed = ComputeModes(AssembleRing(SeedSection(), testing::Closed(48)));
  for (const ModeFamily fam : {ModeFamily::kInPlane, ModeFamily::kOutOfPlane}) {
    const FamilyModes& o = open.Family(fam);
    const FamilyModes& c = closed.Family(fam);
    for (int i = 3; i < 40; ++i) {
      EXPECT_LE(o.omega2(i), c.omega2(i) * (1 + 1e-9)) << i;
      EXPECT_LE(c.omega2(i), o.omega2(i + 4) * (1 + 1e-9)) << i;
    }
  }
}

}  // namespace
}  // namespace ringsim::ring
