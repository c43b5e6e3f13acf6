// The axisymmetric quadrilateral element (docs/theory.md, Eqs. S1–S5).
#include "element.hpp"

#include <cassert>
#include <cmath>

namespace ringsim::section::detail {

Matrix4 ElasticityMatrix(double E, double nu) {
  // Eq. S2: σ = D ε with Lamé constants λ = Eν/((1+ν)(1−2ν)), μ = E/(2(1+ν)).
  const double lambda = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
  const double mu = E / (2.0 * (1.0 + nu));
  Matrix4 D = Matrix4::Zero();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) D(a, b) = lambda + (a == b ? 2.0 * mu : 0.0);
  D(3, 3) = mu;
  return D;
}

namespace {
constexpr std::array<std::array<double, 2>, 8> kNatural = {
    {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {0, -1}, {1, 0}, {0, 1}, {-1, 0}}};
}

std::array<double, 2> NaturalNode(ElementType, int k) { return kNatural[k]; }

Shape EvaluateShape(ElementType type, double xi, double eta) {
  Shape s;
  if (type == ElementType::kQuad4) {
    s.n = 4;
    for (int k = 0; k < 4; ++k) {
      const double a = kNatural[k][0], b = kNatural[k][1];
      s.N[k] = 0.25 * (1 + a * xi) * (1 + b * eta);
      s.dxi[k] = 0.25 * a * (1 + b * eta);
      s.deta[k] = 0.25 * b * (1 + a * xi);
    }
    return s;
  }
  s.n = 8;
  // Serendipity Q8 (Zienkiewicz & Taylor, Vol. 1, §8.7).
  for (int k = 0; k < 4; ++k) {
    const double a = kNatural[k][0], b = kNatural[k][1];
    s.N[k] = 0.25 * (1 + a * xi) * (1 + b * eta) * (a * xi + b * eta - 1);
    s.dxi[k] = 0.25 * a * (1 + b * eta) * (2 * a * xi + b * eta);
    s.deta[k] = 0.25 * b * (1 + a * xi) * (a * xi + 2 * b * eta);
  }
  for (int k = 4; k < 8; ++k) {
    const double a = kNatural[k][0], b = kNatural[k][1];
    if (a == 0) {  // mid-side on η = b
      s.N[k] = 0.5 * (1 - xi * xi) * (1 + b * eta);
      s.dxi[k] = -xi * (1 + b * eta);
      s.deta[k] = 0.5 * b * (1 - xi * xi);
    } else {  // mid-side on ξ = a
      s.N[k] = 0.5 * (1 + a * xi) * (1 - eta * eta);
      s.dxi[k] = 0.5 * a * (1 - eta * eta);
      s.deta[k] = -eta * (1 + a * xi);
    }
  }
  return s;
}

BPoint EvaluateB(ElementType type, const std::array<Node, 8>& x, double xi, double eta) {
  const Shape s = EvaluateShape(type, xi, eta);
  BPoint p;
  double j11 = 0, j12 = 0, j21 = 0, j22 = 0;  // J = ∂(r,z)/∂(ξ,η)
  for (int k = 0; k < s.n; ++k) {
    p.r += s.N[k] * x[k].r;
    p.z += s.N[k] * x[k].z;
    j11 += s.dxi[k] * x[k].r;
    j12 += s.dxi[k] * x[k].z;
    j21 += s.deta[k] * x[k].r;
    j22 += s.deta[k] * x[k].z;
  }
  p.det_j = j11 * j22 - j12 * j21;
  if (!(p.det_j > 0.0)) return p;
  const double inv = 1.0 / p.det_j;
  for (int k = 0; k < s.n; ++k) {
    const double dr = inv * (j22 * s.dxi[k] - j12 * s.deta[k]);
    const double dz = inv * (-j21 * s.dxi[k] + j11 * s.deta[k]);
    // Eq. S3: ε_rr = ∂u/∂r, ε_zz = ∂w/∂z, ε_θθ = u/r, γ_rz = ∂u/∂z + ∂w/∂r.
    p.B(0, 2 * k) = dr;
    p.B(1, 2 * k + 1) = dz;
    p.B(2, 2 * k) = s.N[k] / p.r;
    p.B(3, 2 * k) = dz;
    p.B(3, 2 * k + 1) = dr;
  }
  return p;
}

void GaussRule(int n, const double** points, const double** weights) {
  static const double p2[] = {-0.57735026918962576, 0.57735026918962576};
  static const double w2[] = {1.0, 1.0};
  static const double p3[] = {-0.77459666924148338, 0.0, 0.77459666924148338};
  static const double w3[] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  static const double p4[] = {-0.86113631159405258, -0.33998104358485626, 0.33998104358485626,
                              0.86113631159405258};
  static const double w4[] = {0.34785484513745386, 0.65214515486254614, 0.65214515486254614,
                              0.34785484513745386};
  assert(n >= 2 && n <= 4);
  *points = n == 2 ? p2 : n == 3 ? p3 : p4;
  *weights = n == 2 ? w2 : n == 3 ? w3 : w4;
}

bool ElementStiffness(ElementType type, const std::array<Node, 8>& x, const Matrix4& D,
                      Eigen::Matrix<double, 16, 16>* K) {
  const int ng = type == ElementType::kQuad8 ? 3 : 2;
  const double *gp, *gw;
  GaussRule(ng, &gp, &gw);
  const int npe = NodesPerElement(type);
  // Isotropic D (Eq. S2): c11 = λ + 2μ, c12 = λ, μ. The 2 × 2 block of the
  // node pair (a, b) of Bᵀ D B written out, B's zeros skipped (Eq. S4).
  const double c11 = D(0, 0), c12 = D(0, 1), mu = D(3, 3);
  K->setZero();
  for (int ga = 0; ga < ng; ++ga)
    for (int gb = 0; gb < ng; ++gb) {
      const Shape s = EvaluateShape(type, gp[ga], gp[gb]);
      double r = 0, j11 = 0, j12 = 0, j21 = 0, j22 = 0;
      for (int k = 0; k < npe; ++k) {
        r += s.N[k] * x[k].r;
        j11 += s.dxi[k] * x[k].r;
        j12 += s.dxi[k] * x[k].z;
        j21 += s.deta[k] * x[k].r;
        j22 += s.deta[k] * x[k].z;
      }
      const double det = j11 * j22 - j12 * j21;
      if (!(det > 0.0) || !(r > 0.0)) return false;
      const double inv = 1.0 / det, w = gw[ga] * gw[gb] * det * r;
      double dr[8], dz[8], nr[8];
      for (int k = 0; k < npe; ++k) {
        dr[k] = inv * (j22 * s.dxi[k] - j12 * s.deta[k]);
        dz[k] = inv * (-j21 * s.dxi[k] + j11 * s.deta[k]);
        nr[k] = s.N[k] / r;
      }
      for (int b = 0; b < npe; ++b) {
        // D B_b for the u and w columns of node b.
        const double u0 = c11 * dr[b] + c12 * nr[b], u1 = c12 * (dr[b] + nr[b]), u2 = c12 * dr[b] + c11 * nr[b];
        const double u3 = mu * dz[b];
        const double w0 = c12 * dz[b], w1 = c11 * dz[b], w3 = mu * dr[b];
        for (int a = b; a < npe; ++a) {
          (*K)(2 * a, 2 * b) += w * (dr[a] * u0 + nr[a] * u2 + dz[a] * u3);
          (*K)(2 * a + 1, 2 * b) += w * (dz[a] * u1 + dr[a] * u3);
          (*K)(2 * a, 2 * b + 1) += w * (dr[a] * w0 + nr[a] * w0 + dz[a] * w3);
          (*K)(2 * a + 1, 2 * b + 1) += w * (dz[a] * w1 + dr[a] * w3);
        }
      }
    }
  for (int b = 0; b < npe; ++b)
    for (int a = b + 1; a < npe; ++a)
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) (*K)(2 * b + j, 2 * a + i) = (*K)(2 * a + i, 2 * b + j);
  return true;
}

}  // namespace ringsim::section::detail
