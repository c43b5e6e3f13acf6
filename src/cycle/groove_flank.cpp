// SPEC §6 (Eq. 4, the groove reaction): the flank's axial force and its
// Winkler restraint of the twist (docs/theory.md, "Groove flank").
#include "ringsim/cycle/groove_flank.hpp"

#include <algorithm>
#include <cmath>

namespace ringsim::cycle {

double GrooveFlank::rotational_stiffness_N() const {
  return stiffness_Pa_per_m * contact_width_m * contact_width_m * contact_width_m / 12.0;
}

GrooveFlank MakeGrooveFlank(const ring::RingStructureSpec& spec, double radial_width_m) {
  GrooveFlank f;
  f.enabled = spec.groove == ring::GrooveModel::kFlanks;
  f.contact_width_m = spec.flank_contact_width_m > 0.0 ? spec.flank_contact_width_m : radial_width_m;
  // A contact layer as deep as it is wide in the piston's aluminium: the
  // flank closes by about p w_c / E under a contact pressure p.
  f.stiffness_Pa_per_m = spec.flank_stiffness_Pa_per_m > 0.0 ? spec.flank_stiffness_Pa_per_m
                                                             : ring::kDefaultGrooveModulus_Pa / f.contact_width_m;
  return f;
}

double FlankAxialForce_N_per_m(double p_c, double p_l, double a, double friction, double mass_per_length,
                               double acceleration) {
  // d'Alembert in the piston's frame: −m ẍ_p along +x (toward the crankcase).
  return (p_c - p_l) * a + friction - mass_per_length * acceleration;
}

FlankMoment FlankReaction(const GrooveFlank& flank, double axial_force, double beta) {
  FlankMoment r;
  const double F = std::abs(axial_force);
  if (!flank.enabled || !(F > 0.0)) return r;
  const double k_beta = flank.rotational_stiffness_N();
  const double capacity = 0.5 * F * flank.contact_width_m;  // the whole force at the flank's edge
  const double elastic = -k_beta * beta;
  if (std::abs(elastic) <= capacity) {
    r.moment_N = elastic;
    r.stiffness_N = k_beta;
    return r;
  }
  r.moment_N = std::copysign(capacity, elastic);
  r.pivoting = true;
  return r;
}

Eigen::VectorXd TwistNewtonStep(const Eigen::MatrixXd& B, const Eigen::VectorXd& c, const Eigen::VectorXd& length,
                                const Eigen::VectorXd& k, const Eigen::VectorXd& r) {
  // (I + B A)⁻¹ = I − B (I + A B)⁻¹ A with A = diag(c) Bᵀ diag(ℓ k).
  Eigen::VectorXd d = r;
  const int n_out = static_cast<int>(B.cols());
  if (n_out == 0 || !(k.sum() > 0.0)) return d;
  const Eigen::MatrixXd A = c.asDiagonal() * B.transpose() * length.cwiseProduct(k).asDiagonal();
  const Eigen::MatrixXd small = Eigen::MatrixXd::Identity(n_out, n_out) + A * B;
  d -= B * small.partialPivLu().solve(A * r);
  return d;
}

namespace {

/// The flank's potential φ(β) with m_f = −φ′(β) (a Huber function).
double FlankPotential(const GrooveFlank& flank, double axial_force, double beta) {
  const double F = std::abs(axial_force);
  if (!flank.enabled || !(F > 0.0)) return 0.0;
  const double k = flank.rotational_stiffness_N(), capacity = 0.5 * F * flank.contact_width_m;
  const double edge = capacity / k, b = std::abs(beta);
  return b <= edge ? 0.5 * k * b * b : capacity * (b - 0.5 * edge);
}

}  // namespace

Eigen::VectorXd SolveLinearisedTwist(const Eigen::MatrixXd& B, const Eigen::VectorXd& c, const Eigen::VectorXd& length,
                                     const Eigen::VectorXd& answer, const Eigen::VectorXd& beta0,
                                     const Eigen::VectorXd& moment, const Eigen::VectorXd& film_moment,
                                     const Eigen::VectorXd& k, const GrooveFlank& flank, double axial_force) {
  const Eigen::Index n = B.rows(), q = B.cols();
  Eigen::VectorXd inv_c(q), mask(q);
  for (Eigen::Index i = 0; i < q; ++i) {
    mask(i) = c(i) > 0.0 ? 1.0 : 0.0;
    inv_c(i) = c(i) > 0.0 ? 1.0 / c(i) : 0.0;
  }
  // β = a + B z; z = diag(c) Bᵀ ℓ m₀ gives back the ring's answer β'₀.
  Eigen::VectorXd z = c.cwiseProduct(mask).cwiseProduct(B.transpose() * length.cwiseProduct(moment));
  const Eigen::VectorXd a = answer - B * z;
  auto energy = [&](const Eigen::VectorXd& zz, Eigen::VectorXd* grad, Eigen::MatrixXd* hess) {
    const Eigen::VectorXd beta = a + B * zz;
    double e = 0.5 * zz.dot(inv_c.cwiseProduct(zz));
    Eigen::VectorXd m(n), kk(n);
    for (Eigen::Index j = 0; j < n; ++j) {
      const double d = beta(j) - beta0(j);
      e += length(j) * (0.5 * k(j) * d * d - film_moment(j) * beta(j) + FlankPotential(flank, axial_force, beta(j)));
      const FlankMoment f = FlankReaction(flank, axial_force, beta(j));
      m(j) = film_moment(j) - k(j) * d + f.moment_N;
      kk(j) = k(j) + f.stiffness_N;
    }
    if (grad) *grad = (inv_c.cwiseProduct(zz) - B.transpose() * length.cwiseProduct(m)).cwiseProduct(mask);
    if (hess) {
      *hess = B.transpose() * length.cwiseProduct(kk).asDiagonal() * B;
      for (Eigen::Index i = 0; i < q; ++i) {
        if (mask(i) > 0.0) {
          (*hess)(i, i) += inv_c(i);
        } else {  // a mode left out: z_i stays
          hess->row(i).setZero();
          hess->col(i).setZero();
          (*hess)(i, i) = 1.0;
        }
      }
    }
    return e;
  };
  Eigen::VectorXd g, trial_g;
  Eigen::MatrixXd h;
  double e = energy(z, &g, &h);
  for (int it = 0; it < 100; ++it) {
    const Eigen::VectorXd dz = -h.ldlt().solve(g);
    const double slope = g.dot(dz);
    if (!(slope < 0.0) || (B * dz).cwiseAbs().maxCoeff() <= 1e-15 * (1.0 + (a + B * z).cwiseAbs().maxCoeff()))
      break;
    // Armijo backtracking: E is convex and C¹ (Huber), piecewise quadratic.
    double s = 1.0;
    Eigen::VectorXd trial;
    double e_trial = e;
    for (int back = 0; back < 40; ++back, s *= 0.5) {
      trial = z + s * dz;
      e_trial = energy(trial, nullptr, nullptr);
      if (e_trial <= e + 1e-4 * s * slope) break;
    }
    if (!(e_trial < e)) break;  // no decrease at roundoff: the minimum
    z = trial;
    e = energy(z, &g, &h);
  }
  return a + B * z;
}

FlankTwist SolveTwistOnFlank(const Eigen::MatrixXd& B, const Eigen::VectorXd& c, const Eigen::VectorXd& length,
                             const Eigen::VectorXd& applied, double axial_force, const GrooveFlank& flank,
                             double tolerance, int max_iterations) {
  const Eigen::Index n = B.rows();
  FlankTwist t;
  t.beta_rad.setZero(n);
  t.moment_N.setZero(n);
  Eigen::VectorXd m(n);
  for (int it = 0;; ++it) {
    for (Eigen::Index j = 0; j < n; ++j) t.moment_N(j) = FlankReaction(flank, axial_force, t.beta_rad(j)).moment_N;
    m = applied + t.moment_N;
    const Eigen::VectorXd answer = B * (c.asDiagonal() * (B.transpose() * length.cwiseProduct(m)));
    const Eigen::VectorXd r = answer - t.beta_rad;
    t.change_rad = r.cwiseAbs().maxCoeff();
    t.iterations = it;
    if (t.change_rad <= tolerance) {
      t.converged = true;
      return t;
    }
    if (it >= max_iterations) return t;
    t.beta_rad = SolveLinearisedTwist(B, c, length, answer, t.beta_rad, m, applied, Eigen::VectorXd::Zero(n), flank,
                                      axial_force);
  }
}

}  // namespace ringsim::cycle
