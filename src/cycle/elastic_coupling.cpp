// SPEC §3, §6 (seed Eq. 1): the elastic ring and the 2D film at one crank
// step, iterated to agreement (docs/theory.md, "Elastic ring in the cycle").
#include "ringsim/cycle/elastic_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "conjunction2d.hpp"
#include "coupling_gmres.hpp"
#include "ringsim/common/input_error.hpp"
#include "ringsim/ring/section_properties.hpp"

namespace ringsim::cycle {

ring::BoreShape RingBoreShape(const BoreSpec& bore) {
  ring::BoreShape shape;
  for (std::size_t i = 0; i < bore.orders.size(); ++i) {
    const int n = bore.orders[i];
    if (n < 2) throw InputError("", 0, "bore.distortion_orders", "order " + std::to_string(n) + " must be >= 2");
    const std::size_t k = static_cast<std::size_t>(n - 2);
    if (shape.cos_m.size() <= k) {
      shape.cos_m.resize(k + 1, 0.0);
      shape.sin_m.resize(k + 1, 0.0);
    }
    shape.cos_m[k] += i < bore.cos_m.size() ? bore.cos_m[i] : 0.0;
    shape.sin_m[k] += i < bore.sin_m.size() ? bore.sin_m[i] : 0.0;
  }
  if (bore.table_phi_rad.empty()) return shape;
  // A measured table: its orders 2..8 by the Fourier integrals of its
  // periodic linear interpolant (trapezoid rule on kSamples points, exact
  // to roundoff for the piecewise-linear curve's low orders at this
  // density). The film's Δ(φ) takes the table itself (BoreSpec::Deviation_m);
  // the ring's shape is its smooth part, as ring::BoreShape holds.
  BoreSpec table_only;
  table_only.table_phi_rad = bore.table_phi_rad;
  table_only.table_deviation_m = bore.table_deviation_m;
  constexpr int kSamples = 8192, kHighestOrder = 8;
  shape.cos_m.resize(kHighestOrder - 1, 0.0);
  shape.sin_m.resize(kHighestOrder - 1, 0.0);
  for (int s = 0; s < kSamples; ++s) {
    const double phi = 2.0 * std::numbers::pi * s / kSamples, d = table_only.Deviation_m(phi);
    for (int n = 2; n <= kHighestOrder; ++n) {
      shape.cos_m[n - 2] += 2.0 / kSamples * d * std::cos(n * phi);
      shape.sin_m[n - 2] += 2.0 / kSamples * d * std::sin(n * phi);
    }
  }
  return shape;
}

void ElasticRestingOilContent(const ConjunctionModel& model, double h_min_m, double rho,
                              std::vector<double>& rho_h) {
  const int nx = model.grid().nodes(), columns = model.grid2d().nphi();
  rho_h.resize(static_cast<std::size_t>(nx) * columns);
  for (int j = 0; j < columns; ++j)
    for (int i = 0; i < nx; ++i) rho_h[j * nx + i] = rho * (h_min_m + model.profile_node_m()[i]);
}

namespace {

// Halvings of a Newton step before a trial is accepted even if its mismatch
// did not fall (the iteration cap then ends the step with a solver error),
// and of the diagonal Newton's step before the modal Newton takes over.
constexpr int kMaxHalvings = 12;
constexpr int kDiagonalHalvings = 3;
// The modal Newton's forward-difference probes move the film of no column
// by more than kModalProbe h_m. 1e-3 was too coarse a difference for the
// static start with 20 in-plane modes on the 48 columns of
// bore_distortion_2d_elastic.toml: its Jacobian gave no descent even for
// tiny steps (the mismatch stalled at 4.7 µm); 1e-4 to 1e-6 all converge
// there in 7–8 iterations (elastic_start_test.cpp). When the line search
// halves a modal step kModalHalvings times without descent, the Jacobian
// is taken again at the accepted state with a probe ten times smaller (at
// most down to kSmallestModalProbe, above the film solver's resolution).
constexpr double kModalProbe = 1e-4;
constexpr double kSmallestModalProbe = 1e-7;
constexpr int kModalHalvings = 4;

// A one-solve evaluation (EvaluateOneSolve) whose load is off by more than
// this fraction of the applied load is not used: the radial balance's own
// iteration (bracket, step limits) takes over from that solve's Newton step
// on h_m. Film solves per crank step with 1e-2 / 1e-3: 3.31 / 3.67 on
// 100 × 90 × 20 at 0.5° (the balance alone: 4.26), 12.3 / 13.9 on 30 × 48
// at 4° (ElasticStart.TwentyModesFiredCycleIsPeriodicAndBalanced; 14.1);
// the motored quasi-static ring with relaxation ½ (Integrators/
// DistortedBore) 5.7 / 4.5 (4.5).
constexpr double kOneSolveResidual = 1e-2;

// The Jacobian-free Newton step (KrylovDirection) that takes over from the
// diagonal Newton when it stalls, before the modal Newton: GMRES to this
// relative residual (an inexact Newton step: the diagonal Newton stalls a
// few times the coupling tolerance from the root, so two digits finish it)
// or at most this many products (radial balances).
constexpr double kKrylovTolerance = 1e-2;
constexpr int kKrylovMaxProducts = 24;
// A Krylov step that gives no descent after this many halvings hands over
// to the modal Newton: where the exact step's linear model fails that badly
// (mismatches of tens of µm on a coarse film, tests/cycle/twist_test.cpp),
// backtracking along it took most of a crank step's coupling iterations.
constexpr int kKrylovHalvings = 1;

// An update that took the fraction f of the Newton step from a mismatch m
// and left m' within kModelAgreement of the linear model's (1 − f) m shows
// that the Jacobian holds over the step: the next updates take it whole.
constexpr double kModelAgreement = 0.25;

// A diagonal Newton update that moves no column's film h_m + Δ_j by more
// than this fraction of itself is taken whole from the first update of a
// crank step (the relaxation guards the large moves, where the film's
// loads are far from linear in h): the relaxed first update made most
// crank steps take three balances (BM_CycleElastic2D/40/48/20: 3.03
// balances per step with it, 2.09 without; docs/theory.md).
constexpr double kLinearMove = 0.05;

/// The relaxation of the next diagonal Newton update after one that took
/// `fraction` of its step from mismatch `before` to `after`: 1 when the
/// linear model predicted `after` (a relaxed iteration on an exact Jacobian
/// only contracts by 1 − f per update: ω = ½ took 9 balances per step in
/// BM_CycleElastic2D where the full step takes 2–3), else `relaxation`.
double TrustedRelaxation(double relaxation, double fraction, double before, double after) {
  if (!(fraction > 0.0 && fraction < 1.0) || !std::isfinite(before)) return relaxation;
  const double predicted = (1.0 - fraction) * before;
  return std::abs(after - predicted) <= kModelAgreement * predicted ? 1.0 : relaxation;
}

ring::ElasticRing MakeRing(const ConjunctionModel& model, double dt_s) {
  const Problem& p = model.problem();
  if (!model.two_d())
    throw InputError(p.source_file, 0, "ring.model",
                     "model = \"elastic\" needs [solver] conjunction = \"2d\" (the 1D film has no circumference "
                     "for the ring to bend along)");
  const auto& r = p.ring;
  const ring::SectionProperties section = ring::RectangularRingSection(
      r.face_width_m, r.radial_width_m, p.engine.bore_m, r.youngs_modulus_Pa, r.poisson_ratio, r.density_kg_m3);
  try {
    return ring::ElasticRing(section, r.structure, r.gap_width_m, p.engine.bore_m, RingBoreShape(p.bore),
                             model.grid2d().phi_rad, dt_s);
  } catch (const std::invalid_argument& e) {
    throw InputError(p.source_file, 0, "ring.structure", e.what());
  }
}

/// Shifts Δ so that its minimum over the ring's columns is 0 (h_m stays the
/// minimum film, SPEC §3); gap columns (no ring) are kept ≥ 0.
/// Returns the shift (the minimum before it) [m].
double ShiftToMinimumZero(const std::vector<int>& ring_cols, std::vector<double>& delta) {
  double lowest = INFINITY;
  for (int j : ring_cols) lowest = std::min(lowest, delta[j]);
  for (double& d : delta) d = std::max(0.0, d - lowest);
  return lowest;
}

}  // namespace

ElasticCoupling::ElasticCoupling(const ConjunctionModel& model, double dt_s)
    : model_(model), ring_(MakeRing(model, dt_s)), rws_(ring_.MakeWorkspace()) {
  const Problem& p = model.problem();
  face_to_axis_ = 0.5 * p.engine.bore_m / ring_.model().section.radius_m;
  ring_cols_ = model.ring_columns();
  one_solve_ = p.reynolds.cavitation != reynolds::Cavitation::kJfo &&
               model.reynolds2d_options().method == reynolds::Method2D::kActiveSet;
  const auto& phi = model.grid2d().phi_rad;
  const int nphi = model.grid2d().nphi();
  bore_m_.resize(nphi);
  for (int j = 0; j < nphi; ++j) bore_m_[j] = p.bore.Deviation_m(phi[j]);
  offset_.assign(nphi, 0.0);  // the first step starts from a ring that follows the bore
  target_.assign(nphi, 0.0);
  base_offset_.assign(nphi, 0.0);
  direction_.assign(nphi, 0.0);
  q_r_.setZero(nphi);
  const auto& basis = ring_.basis();
  const int n = static_cast<int>(ring_cols_.size()), m = basis.in_plane_count();
  w_ring_.resize(n, m);
  length_ring_.resize(n);
  for (int r = 0; r < n; ++r) {
    w_ring_.row(r) = basis.w().row(ring_cols_[r]).head(m);
    length_ring_(r) = basis.column_length_m()(ring_cols_[r]);
  }
  // Twist: only with out-of-plane modes (otherwise the step is the in-plane
  // coupling alone, bit for bit).
  twist_ = p.ring.structure.out_of_plane_modes > 0;
  half_radial_m_ = 0.5 * p.ring.radial_width_m;
  if (twist_) {
    beta_.assign(nphi, 0.0);
    m_t_.setZero(nphi);
    const int n_out = basis.size() - m;
    b_ring_.resize(n, n_out);
    for (int r = 0; r < n; ++r) b_ring_.row(r) = basis.beta().row(ring_cols_[r]);
    // The groove flank (SPEC §6, Eq. 4): its axial force and twist restraint.
    flank_ = MakeGrooveFlank(p.ring.structure, p.ring.radial_width_m);
    mass_per_length_kg_m_ = p.ring.density_kg_m3 * p.ring.radial_width_m * p.ring.face_width_m;
    m_film_.setZero(nphi);
  }
}

void ElasticCoupling::AddFlankMoments() {
  // The flank's moment at the film's β (the film moment's β), so that the
  // twist Newton's F(β) = β − β'(β) takes both at one state.
  m_t_ = m_film_;
  for (int j : ring_cols_) m_t_(j) += FlankReaction(flank_, axial_N_per_m_, beta_[j]).moment_N;
}

void ElasticCoupling::TwistMoments(const ConjunctionWorkspace& ws, Eigen::VectorXd& m) const {
  // Moment about the section's centroid, along +β (SPEC §3: β > 0 opens the
  // film toward the crankcase side, x > 0), per unit face length:
  //   film and asperity pressure pushing the face inward at x from the face
  //   centre: ∫ (p + p_a − p_cav) x dx (p_cav: the constant part has no
  //   moment on the symmetric face; it only saves roundoff);
  //   friction f along +x on the face, a/2 outward of the centroid: (a/2) f.
  // Uniform gas pressures on the flanks and the back of the rectangular
  // section have their resultants through the centroid: no moment.
  const auto& g = model_.grid();
  const int nx = g.nodes();
  const auto& p = ws.reynolds2d.p_Pa;
  const auto& asp = model_.asperity();
  const double cutoff = asp.negligible_contact_film_m();
  const double p_cav = model_.problem().reynolds.cavitation_pressure_Pa;
  const double delta = ws.asperity_interference_m;
  m.setZero(static_cast<Eigen::Index>(model_.grid2d().nphi()));
  for (int j : ring_cols_) {
    double sum = 0.0;
    for (int i = 0; i < nx; ++i) {
      const double h = ws.h_node_m[j * nx + i] - delta;
      const double pa = h < cutoff ? asp.Pressure_Pa(h) : 0.0;
      const double w = (i == 0 || i == nx - 1) ? 0.5 * g.dx_m : g.dx_m;
      sum += w * (p[j * nx + i] - p_cav + pa) * g.x_m[i];
    }
    m(j) = face_to_axis_ * (sum + half_radial_m_ * friction_N_per_m_);
  }
}

void ElasticCoupling::NetLoads(const ConjunctionWorkspace& ws) {
  // SPEC §6, Eq. 1: q = w_e + w_g − w_h − w_a per column; its ℓ-weighted
  // mean is the rigid-body part, carried by h_m (the radial balance), so the
  // ring sees only the variation around the circumference.
  double sum = 0.0, length = 0.0;
  for (std::size_t r = 0; r < ring_cols_.size(); ++r) {
    const int j = ring_cols_[r];
    sum += length_ring_(r) * (ws.column_load_N_per_m[j] + ws.column_asperity_N_per_m[j]);
    length += length_ring_(r);
  }
  const double mean = length > 0.0 ? sum / length : 0.0;
  q_r_.setZero();
  for (int j : ring_cols_)
    q_r_(j) = face_to_axis_ * (mean - ws.column_load_N_per_m[j] - ws.column_asperity_N_per_m[j]);
}

void ElasticCoupling::Deflect() {
  const Eigen::VectorXd& m = twist_ ? m_t_ : empty_;
  if (started_)
    ring_.TrialStep(q_r_, empty_, empty_, m, &rws_);
  else
    ring_.Start(q_r_, empty_, empty_, m, &rws_);  // at rest, in static equilibrium
  for (std::size_t j = 0; j < target_.size(); ++j) target_[j] = bore_m_[j] - rws_.w(static_cast<Eigen::Index>(j));
  ShiftToMinimumZero(ring_cols_, target_);
}

double ElasticCoupling::ModalCompliance(int j) const {
  const double w = ring_.basis().omega_rad_s()(j);
  return started_ ? ring_.integrator().compliance()(j) : (w > 0.0 ? 1.0 / (w * w) : 0.0);
}

Eigen::VectorXd ElasticCoupling::DiagonalNewtonSolve(const Eigen::VectorXd& k, const Eigen::VectorXd& residual) const {
  // F(Δ) = Δ − Δ'(Δ) = 0 on the ring's columns. Linearised: a change δ of Δ
  // moves the column loads by −k (δ + δh_m) with δh_m = −Σkδ/Σk (the radial
  // balance), the ring's loads by s (I − 1ℓᵀ/Σℓ) K (I − 1kᵀ/Σk) δ, and w by
  // W diag(c) Wᵀ diag(ℓ) times that (c: the step's modal compliance). So
  // F' = I + W A with A = diag(c) Wᵀ diag(ℓ) s (I − 1ℓᵀ/Σℓ) K (I − 1kᵀ/Σk),
  // of rank m (the kept in-plane modes): Woodbury, an m × m solve.
  const int m = static_cast<int>(w_ring_.cols());
  Eigen::VectorXd delta = residual;
  const double k_sum = k.sum();
  if (m > 0 && k_sum > 0.0) {
    Eigen::VectorXd c(m);
    for (int j = 0; j < m; ++j) c(j) = ModalCompliance(j);
    Eigen::MatrixXd A = w_ring_.transpose() * length_ring_.asDiagonal();  // m × n
    const Eigen::VectorXd a1 = A.rowwise().sum();
    A -= a1 * length_ring_.transpose() / length_ring_.sum();
    A *= (face_to_axis_ * k).asDiagonal();
    const Eigen::VectorXd a2 = A.rowwise().sum();
    A -= a2 * k.transpose() / k_sum;
    A = c.asDiagonal() * A;
    const Eigen::MatrixXd small = Eigen::MatrixXd::Identity(m, m) + A * w_ring_;
    const Eigen::VectorXd y = small.partialPivLu().solve(A * residual);
    delta -= w_ring_ * y;
  }
  return delta;
}

void ElasticCoupling::SetDirection(const Eigen::VectorXd& delta, const Eigen::VectorXd& k, double h_min_m,
                                   double dh_load_m) {
  const int n = static_cast<int>(ring_cols_.size());
  // Trust region: the film loads are strongly nonlinear in h (∝ 1/h and
  // steeper in contact), so no column's film h_m + Δ_j may shrink by more
  // than half or grow by more than three times itself in one update; the
  // whole step is scaled (its direction kept).
  double t = 1.0;
  for (int r = 0; r < n; ++r) {
    const double film = h_min_m + offset_[ring_cols_[r]];
    if (delta(r) < 0.0) t = std::min(t, 0.5 * film / -delta(r));
    if (delta(r) > 0.0) t = std::min(t, 3.0 * film / delta(r));
  }
  // The line search starts from this Δ; the gap columns (no ring) move
  // toward the nearer end's Δ' along with it, so that a vanishing step gives
  // back this very film.
  base_offset_ = offset_;
  for (std::size_t j = 0; j < offset_.size(); ++j) direction_[j] = target_[j] - offset_[j];
  for (int r = 0; r < n; ++r) direction_[ring_cols_[r]] = t * delta(r);
  // The radial balance's answer to it: δh_m = −Σkδ/Σk (the same linear
  // film), so that the next balance starts next to its root.
  const double k_sum = k.sum();
  dh_direction_ = k_sum > 0.0 ? -t * k.dot(delta) / k_sum : 0.0;
  // The load's Newton step on h_m is exact (a scalar, its slope the
  // film's): whole at any fraction of the Δ step (StepAlong).
  dh_load_ = k_sum > 0.0 ? dh_load_m : 0.0;
  relative_move_ = 0.0;
  for (int r = 0; r < n; ++r)
    relative_move_ = std::max(relative_move_, t * std::abs(delta(r)) / (h_min_m + offset_[ring_cols_[r]]));
}

void ElasticCoupling::RingColumns(const std::vector<double>& stiffness, Eigen::VectorXd& k,
                                  Eigen::VectorXd& mismatch) const {
  const int n = static_cast<int>(ring_cols_.size());
  k.resize(n);
  mismatch.resize(n);
  for (int r = 0; r < n; ++r) {
    mismatch(r) = target_[ring_cols_[r]] - offset_[ring_cols_[r]];
    k(r) = stiffness[ring_cols_[r]];
  }
}

void ElasticCoupling::NewtonDirection(const std::vector<double>& stiffness, double h_min_m,
                                      double load_residual_N_per_m) {
  Eigen::VectorXd k, residual;
  RingColumns(stiffness, k, residual);
  // A film that carries R more than the applied load (a one-solve
  // evaluation, EvaluateOneSolve) also moves h_m by δh_R = n R/Σk, the
  // balance's Newton step; its load change −k δh_R, less its mean, bends
  // the ring by δw_R, which the Δ step takes as known: (I + W A) δ = F − δw_R.
  const double k_sum = k.sum();
  const int m = static_cast<int>(w_ring_.cols());
  double dh_load = 0.0;
  if (load_residual_N_per_m != 0.0 && k_sum > 0.0) {
    dh_load = static_cast<double>(k.size()) * load_residual_N_per_m / k_sum;
    if (m > 0) {
      const double k_mean = length_ring_.dot(k) / length_ring_.sum();
      const Eigen::VectorXd dq = face_to_axis_ * (k.array() - k_mean).matrix() * dh_load;
      Eigen::VectorXd zeta = w_ring_.transpose() * length_ring_.cwiseProduct(dq);
      for (int j = 0; j < m; ++j) zeta(j) *= ModalCompliance(j);
      residual += w_ring_ * zeta;  // F − δw_R (Δ' = bore − w)
    }
  }
  SetDirection(DiagonalNewtonSolve(k, residual), k, h_min_m, dh_load);
}

bool ElasticCoupling::KrylovDirection(ConjunctionCondition& c, double applied, const std::vector<double>& stiffness,
                                      double h_min_m, ConjunctionWorkspace& ws, CouplingSummary& s) {
  // Newton on F(Δ) = Δ'(Δ) − Δ with the exact Jacobian's action by forward
  // differences (each product one radial balance at a probed Δ), solved by
  // GMRES right-preconditioned with the diagonal film's Newton solve M⁻¹
  // (DiagonalNewtonSolve): J M⁻¹ u = −F, δ = M⁻¹ u. M misses only the film's
  // coupling between columns, so J M⁻¹ is close to I and a few products
  // replace the m of the modal Newton's finite-difference Jacobian.
  Eigen::VectorXd k, f0;
  RingColumns(stiffness, k, f0);
  const int n = static_cast<int>(ring_cols_.size());
  const std::vector<double> base = offset_, target0 = target_;
  const double k_sum = k.sum();
  CouplingSummary probe;
  auto apply = [&](const Eigen::VectorXd& u, Eigen::VectorXd& ju) {
    const Eigen::VectorXd d = DiagonalNewtonSolve(k, u);
    const double reach = d.cwiseAbs().maxCoeff();
    if (!(reach > 0.0)) {
      ju.setZero(n);
      return true;
    }
    // The probe moves no column's film by more than kModalProbe h_m.
    const double eps = kModalProbe * h_min_m / reach;
    offset_ = base;
    for (int r = 0; r < n; ++r) offset_[ring_cols_[r]] += eps * d(r);
    double h = h_min_m + (k_sum > 0.0 ? -eps * k.dot(d) / k_sum : 0.0);
    h += ShiftToMinimumZero(ring_cols_, offset_);
    probe.iterations = s.iterations;
    probe.reynolds_solves = 0;
    const bool ok = Evaluate(c, applied, h, ws, probe);
    s.reynolds_solves += probe.reynolds_solves;
    if (!ok) return false;
    // Δ' is a function of the film alone (h_m takes up any shift of Δ), so
    // J d = (Δ'(base + εd) − Δ'(base))/ε − d on the unshifted Δ.
    ju.resize(n);
    for (int r = 0; r < n; ++r) ju(r) = (target_[ring_cols_[r]] - target0[ring_cols_[r]]) / eps - d(r);
    return true;
  };
  const GmresResult g = SolveGmres(apply, -f0, kKrylovTolerance, kKrylovMaxProducts);
  offset_ = base;
  target_ = target0;
  if (g.iterations == 0 && g.failed) return false;
  SetDirection(DiagonalNewtonSolve(k, g.x), k, h_min_m);
  return true;
}

double ElasticCoupling::StepAlong(double fraction) {
  for (std::size_t j = 0; j < offset_.size(); ++j) offset_[j] = base_offset_[j] + fraction * direction_[j];
  // The film is h_m + Δ: the shift of Δ to min 0 moves h_m up by as much.
  return dh_load_ + fraction * dh_direction_ + ShiftToMinimumZero(ring_cols_, offset_);
}

bool ElasticCoupling::EvaluateOneSolve(const ConjunctionCondition& c, double applied, double& h,
                                       ConjunctionWorkspace& ws, CouplingSummary& s) {
  const CycleOptions& opt = model_.problem().cycle;
  if (!(h > opt.min_film_m * (1.0 + 1e-6) && h < opt.max_film_m)) return false;  // the balance's bounds: its own logic
  BalanceSummary b;
  ws.asperity_interference_m = 0.0;
  try {
    b.loads = SolveConjunctionLoads(model_, c, h, /*want_slope=*/true, ws);
  } catch (const SolverError&) {
    ++s.reynolds_solves;
    return false;  // the radial balance retries from a cold start
  }
  b.reynolds_solves = b.loads.solves;
  const double residual = b.loads.film_N_per_m + b.loads.asperity_N_per_m - applied;
  b.relative_residual = std::abs(residual) / applied;
  s.reynolds_solves += b.reynolds_solves;  // taken back below when used (Evaluate adds the balance's)
  if (!b.loads.reynolds.converged || !std::isfinite(b.relative_residual) || !std::isfinite(b.loads.reynolds.change))
    return false;
  if (!(b.relative_residual <= kOneSolveResidual)) {
    // Too far from the balance for the coupling's Newton step: the radial
    // balance takes over, from this solve's Newton step on h_m (in ln h_m,
    // at most a factor 4, as the balance's own).
    const double slope = b.loads.slope_N_per_m2;
    if (slope < 0.0 && std::isfinite(slope))
      h *= std::exp(std::clamp(-residual / (h * slope), -std::log(4.0), std::log(4.0)));
    return false;
  }
  s.reynolds_solves -= b.reynolds_solves;
  b.h_min_m = h;
  b.iterations = 1;
  b.converged = b.relative_residual <= opt.load_tolerance;
  s.balance = b;
  return true;
}

bool ElasticCoupling::Evaluate(ConjunctionCondition& c, double applied, double& h, ConjunctionWorkspace& ws,
                               CouplingSummary& s, bool one_solve) {
  c.column_offset_m = offset_;
  const bool one = one_solve && EvaluateOneSolve(c, applied, h, ws, s);
  one_solve_evaluated_ = one;
  if (!one) s.balance = SolveRadialBalance(model_, c, applied, h, ws);
  s.reynolds_solves += s.balance.reynolds_solves;
  if (!one && !s.balance.converged) {
    std::ostringstream os;
    os << "elastic coupling iteration " << s.iterations << ": " << s.balance.message;
    s.message = os.str();
    return false;
  }
  h = s.balance.h_min_m;
  NetLoads(ws);
  Deflect();
  s.change_m = 0.0;
  for (int j : ring_cols_) s.change_m = std::max(s.change_m, std::abs(target_[j] - offset_[j]));
  return true;
}

void ElasticCoupling::OffsetFromModes(const Eigen::VectorXd& zeta) {
  const auto& w = ring_.basis().w();
  for (std::size_t j = 0; j < offset_.size(); ++j)
    offset_[j] = bore_m_[j] - w.row(static_cast<Eigen::Index>(j)).head(zeta.size()).dot(zeta);
  ShiftToMinimumZero(ring_cols_, offset_);
}

Eigen::VectorXd ElasticCoupling::ModesFromOffset() const {
  // Least squares on the ring's columns: bore − Δ = W ζ + c (the shift).
  const int n = static_cast<int>(ring_cols_.size()), m = static_cast<int>(w_ring_.cols());
  Eigen::MatrixXd a(n, m + 1);
  Eigen::VectorXd b(n);
  a.leftCols(m) = w_ring_;
  a.col(m).setOnes();
  for (int r = 0; r < n; ++r) b(r) = bore_m_[ring_cols_[r]] - offset_[ring_cols_[r]];
  return a.colPivHouseholderQr().solve(b).head(m);
}

CouplingSummary ElasticCoupling::Step(ConjunctionCondition c, double applied, double h_guess_m,
                                      ConjunctionWorkspace& ws) {
  if (!twist_) return StepInPlane(c, applied, h_guess_m, ws);
  // Twist (SPEC §3, §6): an outer Newton iteration on β around the in-plane
  // coupling. At the β in use: the in-plane coupling converges Δ and h_m;
  // the film's twisting moments load the out-of-plane modes (the same
  // integrator step) → β'; stop when max |β' − β| ≤ twist_tolerance.
  // Otherwise F(β) = β − β'(β) = 0 by Newton with the film's twist
  // stiffness per column, k_j = −dm_j/dβ (one extra solve at a uniform
  // tilt), as diagonal and the ring's out-of-plane step compliance exactly:
  // F' = I + B diag(c) Bᵀ diag(ℓ k) (B the kept β shapes), by Woodbury
  // (TwistNewtonStep). On the groove's flanks (groove_flank.hpp) the update
  // instead solves that linearised film with the flank's clamped restraint
  // exact (SolveLinearisedTwist): its k_β ≈ 10³ × the ring's rolling
  // stiffness and its pivot defeat a plain Newton step at light axial loads.
  const auto& spec = model_.problem().ring.structure;
  const int n = static_cast<int>(ring_cols_.size()), m_in = static_cast<int>(w_ring_.cols());
  const int n_out = static_cast<int>(b_ring_.cols());
  const double b_half = 0.5 * model_.face_width_m();
  CouplingSummary total;
  double h = h_guess_m;
  Eigen::VectorXd m_probe;
  std::vector<double> probe(beta_.size()), beta_base(beta_.size()), beta_step(beta_.size());
  double accepted_change = INFINITY, fraction = 1.0;
  int halvings = 0;
  const double crown = *std::max_element(model_.profile_node_m().begin(), model_.profile_node_m().end());
  // The groove flank's axial force (uniform around the ring: the gas, the
  // lagged mean friction per neutral-axis length and the inertia).
  axial_N_per_m_ = FlankAxialForce_N_per_m(c.p_combustion_Pa, c.p_crankcase_Pa, model_.problem().ring.radial_width_m,
                                           face_to_axis_ * friction_N_per_m_, mass_per_length_kg_m_,
                                           acceleration_m_s2_);
  for (int outer = 1;; ++outer) {
    c.column_twist_rad = beta_;
    CouplingSummary s = StepInPlane(c, applied, h, ws);
    s.iterations += total.iterations;
    s.reynolds_solves += total.reynolds_solves;
    s.twist_iterations = outer;
    total = s;
    if (!s.converged) return total;
    h = s.balance.h_min_m;
    TwistMoments(ws, m_film_);
    AddFlankMoments();
    Deflect();  // the in-plane answer is unchanged (q_r the same): this adds β'
    double change = 0.0;
    for (int j : ring_cols_) change = std::max(change, std::abs(rws_.beta(j) - beta_[j]));
    total.twist_change_rad = change;
    if (change <= spec.twist_tolerance_rad) break;
    if (outer < spec.max_coupling_iterations && change >= accepted_change && halvings < kMaxHalvings) {
      // No descent: withdraw the update and halve it (β is the film's; the
      // ring's answer is recomputed at the next pass).
      ++halvings;
      fraction *= 0.5;
      for (std::size_t j = 0; j < beta_.size(); ++j) beta_[j] = beta_base[j] + fraction * beta_step[j];
      continue;
    }
    if (outer >= spec.max_coupling_iterations) {
      std::ostringstream os;
      os << "elastic coupling: twist did not converge in " << outer << " updates: max |change of beta| = " << change
         << " rad > tolerance " << spec.twist_tolerance_rad << " rad";
      total.converged = false;
      total.message = os.str();
      return total;
    }
    // Film twist stiffness per column: the moment's change under a uniform
    // extra tilt that moves the face edges by 1e-3 h_m; the flank's is exact.
    const double dbeta = 1e-3 * h / b_half;
    for (std::size_t j = 0; j < beta_.size(); ++j) probe[j] = beta_[j] + dbeta;
    c.column_offset_m = offset_;
    c.column_twist_rad = probe;
    const ConjunctionLoads shifted = SolveConjunctionLoads(model_, c, h, false, ws);
    total.reynolds_solves += shifted.solves;
    TwistMoments(ws, m_probe);
    Eigen::VectorXd r(n), k(n), answer(n), now(n), moment(n), film(n);
    for (int i = 0; i < n; ++i) {
      const int j = ring_cols_[i];
      r(i) = rws_.beta(j) - beta_[j];
      k(i) = std::max(0.0, -(m_probe(j) - m_film_(j)) / dbeta);
      answer(i) = rws_.beta(j);
      now(i) = beta_[j];
      moment(i) = m_t_(j);
      film(i) = m_film_(j);
    }
    Eigen::VectorXd cc(n_out);
    for (int q = 0; q < n_out; ++q) {
      const double w = ring_.basis().omega_rad_s()(m_in + q);
      cc(q) = started_ ? ring_.integrator().compliance()(m_in + q) : (w > 0.0 ? 1.0 / (w * w) : 0.0);
    }
    // The flank's restraint is stiff and piecewise linear: the update solves
    // the linearised film with the exact flank (SolveLinearisedTwist); the
    // free ring keeps the Newton step on the fixed point.
    const Eigen::VectorXd d =
        flank_.enabled ? Eigen::VectorXd(SolveLinearisedTwist(b_ring_, cc, length_ring_, answer, now, moment, film, k,
                                                              flank_, axial_N_per_m_) -
                                         now)
                       : TwistNewtonStep(b_ring_, cc, length_ring_, k, r);
    // Trust region: the tilt moves no column's face edge by more than half
    // its film plus a tenth of the crown (the tilted profile is re-zeroed,
    // so a tilt moves the film's shape, not its minimum).
    double t = 1.0;
    for (int i = 0; i < n; ++i) {
      const double allowed = 0.5 * (h + offset_[ring_cols_[i]]) + 0.1 * crown;
      if (std::abs(d(i)) * b_half > allowed) t = std::min(t, allowed / (std::abs(d(i)) * b_half));
    }
    accepted_change = change;
    halvings = 0;
    fraction = spec.coupling_relaxation;
    beta_base = beta_;
    for (std::size_t j = 0; j < beta_.size(); ++j)  // gap columns: toward the ring's (nearer end's) β
      beta_step[j] = rws_.beta(static_cast<Eigen::Index>(j)) - beta_[j];
    for (int i = 0; i < n; ++i) beta_step[ring_cols_[i]] = t * d(i);
    for (std::size_t j = 0; j < beta_.size(); ++j) beta_[j] = beta_base[j] + fraction * beta_step[j];
  }
  // The accepted twist: β in use (the film in ws), the ring's answer within
  // the tolerance (committed).
  double sum = 0.0, length = 0.0, most = 0.0, flank_most = 0.0, pivoting = 0.0;
  for (int i = 0; i < n; ++i) {
    const int j = ring_cols_[i];
    sum += length_ring_(i) * beta_[j];
    length += length_ring_(i);
    most = std::max(most, std::abs(beta_[j]));
    const FlankMoment f = FlankReaction(flank_, axial_N_per_m_, beta_[j]);
    flank_most = std::max(flank_most, std::abs(f.moment_N));
    if (f.pivoting) pivoting += length_ring_(i);
  }
  total.twist_mean_rad = length > 0.0 ? sum / length : 0.0;
  total.twist_max_abs_rad = most;
  total.flank_axial_force_N_per_m = axial_N_per_m_;
  total.flank_moment_max_abs_N = flank_most;
  total.flank_pivot_fraction = length > 0.0 ? pivoting / length : 0.0;
  return total;
}

CouplingSummary ElasticCoupling::StepInPlane(ConjunctionCondition c, double applied, double h_guess_m,
                                             ConjunctionWorkspace& ws) {
  // Full steps (TrustedRelaxation) cut the coupling iterations about 3×;
  // should they oscillate until max_coupling_iterations or throw the film
  // into a state its solver does not converge from, the step is done again
  // from its start with the relaxed updates alone.
  const auto& spec = model_.problem().ring.structure;
  if (extrapolate_) {
    // The first coupling of a crank step starts from Δ extrapolated along
    // the last two accepted steps (their change is smooth at a fraction of
    // a degree), not from the last Δ: a smaller first mismatch, whose
    // update kLinearMove then lets through whole.
    extrapolate_ = false;
    for (std::size_t j = 0; j < offset_.size(); ++j)
      offset_[j] = std::max(0.0, 2.0 * committed_offset_[j] - previous_offset_[j]);
    ShiftToMinimumZero(ring_cols_, offset_);
  }
  const std::vector<double> entry_offset = offset_;
  CouplingSummary s = StepInPlaneOnce(c, applied, h_guess_m, ws, /*trust=*/true, /*one_solve=*/one_solve_);
  if (s.converged) return s;
  auto again = [&](bool trust, bool one_solve) {
    offset_ = entry_offset;
    CouplingSummary next = StepInPlaneOnce(c, applied, h_guess_m, ws, trust, one_solve);
    next.iterations += s.iterations;
    next.reynolds_solves += s.reynolds_solves;
    s = next;
  };
  // The one-solve evaluations move h_m and Δ together; where that fails
  // (Δ microns from its answer on a coarse film,
  // Twist.FiredCycleWithOutOfPlaneModesIsPeriodicAndTwists) the step is
  // done again with the radial balance at every evaluation.
  if (one_solve_) again(/*trust=*/true, /*one_solve=*/false);
  if (s.converged || !(spec.coupling_relaxation < 1.0)) return s;
  again(/*trust=*/false, /*one_solve=*/false);
  return s;
}

CouplingSummary ElasticCoupling::StepInPlaneOnce(ConjunctionCondition c, double applied, double h_guess_m,
                                                 ConjunctionWorkspace& ws, bool trust, bool one_solve) {
  const auto& spec = model_.problem().ring.structure;
  CouplingSummary s;
  std::vector<double> loads(offset_.size()), stiffness(offset_.size());
  const int m = static_cast<int>(w_ring_.cols());
  // Backtracking line search on max_j |Δ'_j − Δ_j|: the film's stiffness
  // times the ring's compliance is 1e2 at a micron of film and 1e4 in
  // asperity contact (docs/theory.md), so a Newton step from an inexact
  // Jacobian can overshoot; a trial whose mismatch is not below the last
  // accepted one is withdrawn and the step halved. When halving cannot
  // reduce it (the diagonal film Jacobian gives no descent: thin films near
  // firing TDC), the rest of the step is Newton with the film's Jacobian
  // exact in its action (KrylovDirection: GMRES on probed balances, a few
  // per update); should that stall too, a Newton iteration on the modal
  // coordinates, Δ(ζ) = bore − Wζ, with the Jacobian of ζ'(ζ) − ζ by finite
  // differences (one balance per kept in-plane mode). Probes are not
  // counted as coupling iterations; their solves are in reynolds_solves.
  double accepted_change = INFINITY, fraction = 0.0, accepted_h = h_guess_m;
  // The diagonal Newton's updates start at coupling_relaxation and go to
  // the full step once one update has done what the linear model predicted
  // (TrustedRelaxation), within this crank step, until the first halving.
  // Carried over to the next crank step it made the robustness sweep fail
  // on three 2D elastic draws (seed 2: 34, 214, 230; docs/reliability.md)
  // and saved no time in BM_CycleElastic2D.
  double relaxation = spec.coupling_relaxation;
  int halvings = 0;
  bool modal = false, krylov = false, retake_jacobian = false, halved = false;
  double probe_scale = kModalProbe;
  std::vector<double> krylov_start_offset;
  double krylov_start_h = h_guess_m;
  Eigen::VectorXd zeta_base, zeta_step, zeta;
  double h = h_guess_m;
  for (s.iterations = 1;; ++s.iterations) {
    // The diagonal Newton's evaluations solve the film once (the load's
    // residual goes into its next step); the Krylov and modal Newtons'
    // take the radial balance, as their probes do.
    if (!Evaluate(c, applied, h, ws, s, /*one_solve=*/one_solve && !krylov && !modal)) return s;
    const bool within = s.change_m <= spec.coupling_tolerance_m;
    if (within && s.balance.converged) {
      s.converged = true;
      break;
    }
    if (s.iterations >= spec.max_coupling_iterations) {
      std::ostringstream os;
      os << "elastic coupling did not converge in " << s.iterations << " iterations: max |change of Delta| = "
         << s.change_m << " m > tolerance " << spec.coupling_tolerance_m << " m";
      if (ring_.basis().residual_shapes() > 0 && w_ring_.cols() + 1 > static_cast<Eigen::Index>(ring_cols_.size()))
        os << " (the " << w_ring_.cols() << " in-plane modes and residual shapes of the static correction outnumber "
           << "the ring's " << ring_cols_.size() << " film columns: give more [solver] phi_nodes, or [ring.structure] "
           << "static_correction = false; docs/reliability.md)";
      s.message = os.str();
      return s;
    }
    // The diagonal Newton's step, halved a few times, gives no descent, or
    // an accepted step gained under 10 %: the Jacobian-free Newton takes
    // over (KrylovDirection) from the accepted Δ; should it stall as well,
    // the modal Newton.
    // Δ within the tolerance but the load not yet balanced (a one-solve
    // evaluation): accepted, the next step mostly moves h_m.
    const bool worse = !within && s.change_m >= accepted_change;
    const bool stuck = !modal && m > 0 && !within &&
                       ((worse && halvings >= (krylov ? kKrylovHalvings : kDiagonalHalvings)) ||
                        (!worse && s.change_m > 0.9 * accepted_change));
    if (stuck && !krylov) {
      krylov = true;
      // From the accepted Δ (this one when it gained), evaluated again with
      // the radial balance: the Krylov step's base.
      if (worse) {
        offset_ = base_offset_;
        h = accepted_h;
      }
      krylov_start_offset = offset_;
      krylov_start_h = h;
      accepted_change = INFINITY;
      halvings = 0;
      continue;
    } else if (stuck) {
      if (worse) offset_ = base_offset_;  // back to the accepted Δ
      if (krylov) {
        // The modal Newton starts where the Krylov step did: a Δ the Krylov
        // updates moved is not always one the kept modes fit (more modes and
        // residual shapes than film columns: robustness sweep seed 1,
        // problem 123, whose modal Newton stalled at a mismatch of 123 nm
        // from there).
        offset_ = krylov_start_offset;
        accepted_h = krylov_start_h;
      }
      modal = true;
      accepted_change = INFINITY;
      halvings = 0;
      zeta = ModesFromOffset();
      OffsetFromModes(zeta);
      h = accepted_h;
      continue;
    }
    if (modal && worse && halvings >= kModalHalvings &&
        probe_scale > kSmallestModalProbe) {
      // The modal step gives no descent: its Jacobian is poor. Back to the
      // accepted ζ, whose next evaluation is accepted and takes the
      // Jacobian again with a finer probe.
      probe_scale *= 0.1;
      retake_jacobian = true;
      halvings = 0;
      zeta = zeta_base;
      OffsetFromModes(zeta);
      h = accepted_h;
      continue;
    }
    if (worse && !retake_jacobian) {
      if (halvings < kMaxHalvings) {
        ++halvings;
        halved = true;
        relaxation = spec.coupling_relaxation;
        fraction *= 0.5;
        h = accepted_h;
        if (modal) {
          zeta = zeta_base + fraction * zeta_step;
          OffsetFromModes(zeta);
        } else {
          h = std::clamp(h + StepAlong(fraction), 0.5 * h, 2.0 * h);
        }
        continue;
      }
    }
    if (!modal && trust) relaxation = TrustedRelaxation(relaxation, fraction, accepted_change, s.change_m);
    accepted_change = s.change_m;
    accepted_h = h;
    halvings = 0;
    retake_jacobian = false;
    if (modal) {
      // G(ζ) = ζ' − ζ with ζ' the ring's answer; J = dζ'/dζ − I by forward
      // differences, each probe moving the film by probe_scale h_m at most.
      zeta_base = zeta;
      base_offset_ = offset_;
      const Eigen::VectorXd g = rws_.trial.q.head(m) - zeta_base;
      Eigen::MatrixXd jac(m, m);
      CouplingSummary probe;
      for (int k = 0; k < m; ++k) {
        const double reach = w_ring_.col(k).cwiseAbs().maxCoeff();
        const double eps = reach > 0.0 ? probe_scale * accepted_h / reach : 1e-12;
        Eigen::VectorXd zk = zeta_base;
        zk(k) += eps;
        OffsetFromModes(zk);
        double hk = accepted_h;
        probe.iterations = s.iterations;
        probe.reynolds_solves = 0;
        const bool ok = Evaluate(c, applied, hk, ws, probe);
        s.reynolds_solves += probe.reynolds_solves;
        if (!ok) {
          s.balance = probe.balance;
          s.message = probe.message;
          return s;
        }
        jac.col(k) = (rws_.trial.q.head(m) - zeta_base - g) / eps;
        jac(k, k) -= 1.0;
      }
      zeta_step = jac.partialPivLu().solve(-g);
      // The same trust region as the diagonal step: no film halves or
      // triples in one update, measured on Δ after the shift to min 0 (a
      // near-uniform part of Wδζ, the split ring opening, moves no film).
      OffsetFromModes(zeta_base + zeta_step);
      double t = 1.0;
      for (int j : ring_cols_) {
        const double film = accepted_h + base_offset_[j], moved = offset_[j] - base_offset_[j];
        if (moved < 0.0) t = std::min(t, 0.5 * film / -moved);
        if (moved > 0.0) t = std::min(t, 3.0 * film / moved);
      }
      fraction = t;
      h = accepted_h;
      zeta = zeta_base + fraction * zeta_step;
      OffsetFromModes(zeta);
      continue;
    }
    // Film stiffness per column, −dW_j/dh_m, for a uniform shift of the film:
    // from the linearisation the balance's last solve left (its slope's
    // dp/dh_m, no film solve); else (SOR, JFO) by a forward difference
    // (one more solve; the next radial balance overwrites the workspace).
    if (!ColumnStiffness2D(model_, c, h, ws, stiffness)) {
      for (std::size_t j = 0; j < loads.size(); ++j)
        loads[j] = ws.column_load_N_per_m[j] + ws.column_asperity_N_per_m[j];
      const double dh = 1e-3 * h;
      const ConjunctionLoads shifted = SolveConjunctionLoads(model_, c, h + dh, false, ws);
      s.reynolds_solves += shifted.solves;
      for (std::size_t j = 0; j < loads.size(); ++j)
        stiffness[j] = std::max(0.0, (loads[j] - ws.column_load_N_per_m[j] - ws.column_asperity_N_per_m[j]) / dh);
    }
    if (krylov) {
      if (!KrylovDirection(c, applied, stiffness, h, ws, s)) {
        // Not even one probe balanced: the modal Newton from here.
        modal = true;
        accepted_change = INFINITY;
        zeta = ModesFromOffset();
        OffsetFromModes(zeta);
        continue;
      }
      fraction = 1.0;  // the trust region (SetDirection) already bounds it
      h = std::clamp(h + StepAlong(fraction), 0.5 * h, 2.0 * h);
      continue;
    }
    // (A balanced film's residual is within load_tolerance: no h_m step.)
    NewtonDirection(stiffness, h,
                    one_solve_evaluated_
                        ? s.balance.loads.film_N_per_m + s.balance.loads.asperity_N_per_m - applied
                        : 0.0);
    // A step that moves no column's film by more than kLinearMove of itself
    // stays where the film's loads are close to linear in h: taken whole
    // (until the first halving of this crank step shows the Jacobian off).
    fraction = trust && !halved && relative_move_ <= kLinearMove ? 1.0 : relaxation;
    h = std::clamp(h + StepAlong(fraction), 0.5 * h, 2.0 * h);
  }
  // The accepted state: Δ in use, and the ring's answer to its loads.
  s.delta_min_m = s.deflection_min_m = INFINITY;
  s.delta_max_m = s.deflection_max_m = -INFINITY;
  for (int j : ring_cols_) {
    const double w = rws_.w(j), d = bore_m_[j] - w;
    s.delta_min_m = std::min(s.delta_min_m, d);
    s.delta_max_m = std::max(s.delta_max_m, d);
    s.deflection_min_m = std::min(s.deflection_min_m, w);
    s.deflection_max_m = std::max(s.deflection_max_m, w);
  }
  return s;
}

void ElasticCoupling::Commit() {
  rws_.Commit();
  // The next crank step's Δ is extrapolated from this one and the last
  // (StepInPlane) once two steps are committed.
  extrapolate_ = committed_steps_ > 0;
  previous_offset_.swap(committed_offset_);
  committed_offset_ = offset_;
  ++committed_steps_;
  started_ = true;
}

}  // namespace ringsim::cycle
