// Issue 3 part 1 in 2D: mass-conserving (JFO) cavitation over (x, φ)
// (SPEC §5). A uniform film reproduces the 1D JFO solver (steady and one
// transient step with θ history), a steady flooded ring equals 2D
// Swift–Stieber, the mass balance closes (steady and transient, with the
// ring gap), a cos 2φ film redistributes the load, a starved inlet lowers
// it, load slopes match finite differences, warm starts, bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "reynolds_test_util.hpp"
#include "ringsim/common/input_error.hpp"
#include "ringsim/reynolds/jfo1d.hpp"
#include "ringsim/reynolds/jfo2d.hpp"
#include "ringsim/reynolds/reynolds2d.hpp"
#include "tolerance.hpp"

namespace ringsim::reynolds {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kWidth = 1.15e-3;  // ring face width b [m]
constexpr double kCrown = 5e-6;     // parabolic crown δ at the edges [m]
constexpr double kRadius = 44e-3;   // bore radius [m]
constexpr double kHm = 1.5e-6;      // minimum film [m]
constexpr double kU = 5.0;          // entrainment speed [m/s]
constexpr double kPc = 5e5, kPl = 1e5, kPcav = 1e5;
constexpr double kT = 373.15;

lubricant::Lubricant IsoviscousOil() { return testing::IsoviscousOil(0.01, 850.0); }
lubricant::Lubricant PiezoviscousOil() { return lubricant::Lubricant(lubricant::OilSpec{}); }

std::vector<double> Profile(const Grid1D& g) {
  std::vector<double> s;
  for (double x : g.x_m) s.push_back(kCrown * (2.0 * x / kWidth) * (2.0 * x / kWidth));
  return s;
}

Reynolds2DInput Film2D(const std::vector<double>& h, double u = kU) {
  Reynolds2DInput in;
  in.h_node_m = h;
  in.entrainment_m_s = u;
  in.sliding_m_s = 2.0 * u;
  in.p_combustion_Pa = kPc;
  in.p_crankcase_Pa = kPl;
  in.temperature_K = kT;
  return in;
}

Reynolds2DOptions Options2D(LinearSolver2D solver = LinearSolver2D::kLineBicgstab) {
  Reynolds2DOptions o;
  o.cavitation_pressure_Pa = kPcav;
  o.linear_solver = solver;
  return o;
}

/// One column of the 2D film as 1D JFO input (faces: node means, as 2D).
struct Slice {
  std::vector<double> node, face, old;
  Jfo1DInput in;
  Slice(const Grid2D& g, const std::vector<double>& h, int j, const Reynolds2DInput& f2, double theta_in = 1.0) {
    node.assign(h.begin() + g.Index(0, j), h.begin() + g.Index(0, j) + g.nx());
    for (int i = 0; i + 1 < g.nx(); ++i) face.push_back(0.5 * (node[i] + node[i + 1]));
    in.film.h_node_m = node;
    in.film.h_face_m = face;
    in.film.entrainment_m_s = f2.entrainment_m_s;
    in.film.sliding_m_s = f2.sliding_m_s;
    in.film.p_combustion_Pa = f2.p_combustion_Pa;
    in.film.p_crankcase_Pa = f2.p_crankcase_Pa;
    in.film.temperature_K = f2.temperature_K;
    in.film.dt_s = f2.dt_s;
    if (f2.dt_s > 0.0) {
      old.assign(f2.rho_h_old_kg_m2.begin() + g.Index(0, j), f2.rho_h_old_kg_m2.begin() + g.Index(0, j) + g.nx());
      in.film.rho_h_old_kg_m2 = old;
    }
    in.inlet_film_fraction = theta_in;
  }
};

ReynoldsOptions Options1D(int nodes) {
  ReynoldsOptions o;
  o.nodes = nodes;
  o.cavitation = Cavitation::kJfo;
  o.cavitation_pressure_Pa = kPcav;
  o.max_iterations = 500;
  return o;
}

double Load1D(const Grid1D& g, const std::vector<double>& p) {
  double w = 0.0;
  for (int i = 0; i < g.nodes(); ++i) w += (i == 0 || i == g.nodes() - 1 ? 0.5 : 1.0) * (p[i] - kPcav);
  return w * g.dx_m;
}

/// Largest |w_j / w_ref − 1| over the columns.
double WorstColumn(const std::vector<double>& w, double w_ref) {
  double worst = 0.0;
  for (double v : w) worst = std::max(worst, std::abs(v / w_ref - 1.0));
  return worst;
}

void ExpectUniformEquals1D(const lubricant::Lubricant& oil, const char* name) {
  const Grid2D g(kWidth, 201, kRadius, 24);
  const auto h = ComposeFilm(g, Profile(g.x), kHm, {});
  // Steady.
  Reynolds2DWorkspace ws;
  Jfo2DWorkspace jws;
  const Jfo2DInput in{Film2D(h), {}};
  const auto s = SolveJfo2D(g, oil, Options2D(), in, ws, jws);
  ASSERT_TRUE(s.converged) << s.iterations << " " << s.residual;
  Slice sl(g, h, 0, in.film);
  Reynolds1DWorkspace w1;
  Jfo1DWorkspace j1;
  ASSERT_TRUE(SolveJfo1D(g.x, oil, Options1D(g.nx()), sl.in, w1, j1).converged);
  const double load1 = Load1D(g.x, w1.p_Pa);
  const double worst = WorstColumn(LoadPerLength(g, ws, kPcav), load1);
  double worst_theta = 0.0;
  for (int j = 0; j < g.nphi(); ++j)
    for (int i = 0; i < g.nx(); ++i) worst_theta = std::max(worst_theta, std::abs(jws.theta[g.Index(i, j)] - j1.theta[i]));
  std::printf("[JFO 2D vs 1D, %s, steady] W1D = %.6g N/m, max |w_j/W1D - 1| = %.2e, max |dθ| = %.2e, "
              "%d iterations, cavitated %.3f\n",
              name, load1, worst, worst_theta, s.iterations, s.cavitated_fraction());
  EXPECT_LE(worst, 1e-3);
  EXPECT_LE(worst_theta, 1e-6);
  EXPECT_GT(s.active_nodes, 0);
  // One transient step with θ history: the film closes by 30 nm in 50 µs,
  // the old content ρθh is the steady solution's (θ < 1 where cavitated).
  std::vector<double> old(g.size());
  for (int k = 0; k < g.size(); ++k) old[k] = ws.rho_kg_m3[k] * jws.theta[k] * h[k];
  const auto h2 = ComposeFilm(g, Profile(g.x), kHm - 30e-9, {});
  Jfo2DInput tin{Film2D(h2), {}};
  tin.film.dt_s = 5e-5;
  tin.film.rho_h_old_kg_m2 = old;
  const auto st = SolveJfo2D(g, oil, Options2D(), tin, ws, jws);
  ASSERT_TRUE(st.converged) << st.iterations;
  Slice tsl(g, h2, 0, tin.film);
  ASSERT_TRUE(SolveJfo1D(g.x, oil, Options1D(g.nx()), tsl.in, w1, j1).converged);
  const double tload1 = Load1D(g.x, w1.p_Pa);
  const double tworst = WorstColumn(LoadPerLength(g, ws, kPcav), tload1);
  const auto b = ComputeJfo2DMassBalance(g, tin, ws, jws);
  std::printf("[JFO 2D vs 1D, %s, transient] W1D = %.6g N/m (steady %.6g), max |w_j/W1D - 1| = %.2e, "
              "%d iterations, mass balance %.2e\n",
              name, tload1, load1, tworst, st.iterations, b.relative_error);
  EXPECT_LE(tworst, 1e-3);
  EXPECT_GT(tload1, load1);  // the closing film carries more
  EXPECT_LT(b.relative_error, 1e-6);
}

TEST(Jfo2D, UniformFilmEquals1DJfoIsoviscous) { ExpectUniformEquals1D(IsoviscousOil(), "isoviscous"); }
TEST(Jfo2D, UniformFilmEquals1DJfoPiezoviscous) { ExpectUniformEquals1D(PiezoviscousOil(), "piezoviscous"); }

TEST(Jfo2D, SteadyFloodedRingEqualsSwiftStieber2D) {
  // Cavitation runs to the 1 bar trailing edge (= p_cav): no reformation,
  // so the full-film pressures of both models coincide.
  const auto oil = PiezoviscousOil();
  const Grid2D g(kWidth, 121, kRadius, 48);
  const auto h = ComposeFilm(g, Profile(g.x), kHm, FourierShape({0.0, 0.0, 0.3 * kHm}, {}));
  for (auto solver : {LinearSolver2D::kDirect, LinearSolver2D::kLineBicgstab}) {
    Reynolds2DWorkspace ss, ws;
    Jfo2DWorkspace jws;
    ASSERT_TRUE(SolveReynolds2D(g, oil, Options2D(solver), Film2D(h), ss).converged);
    const Jfo2DInput in{Film2D(h), {}};
    const auto s = SolveJfo2D(g, oil, Options2D(solver), in, ws, jws);
    ASSERT_TRUE(s.converged) << s.iterations;
    const double w_ss = TotalLoad(g, ss, kPcav), w_jfo = TotalLoad(g, ws, kPcav);
    std::printf("[JFO 2D vs Swift-Stieber 2D, %s] W = %.6g N, JFO/SS - 1 = %.2e, %d iterations (%d Krylov)\n",
                solver == LinearSolver2D::kDirect ? "SparseLU" : "line BiCGSTAB", w_ss, w_jfo / w_ss - 1.0,
                s.iterations, s.krylov_iterations);
    EXPECT_REL_NEAR(w_jfo, w_ss, 2e-3);
  }
}

TEST(Jfo2D, MassBalanceClosesSteadyAndTransientWithGap) {
  const auto oil = PiezoviscousOil();
  RingGap gap;
  gap.width_m = 0.2e-3;
  const Grid2D g(kWidth, 121, kRadius, 180, gap);
  const auto h = ComposeFilm(g, Profile(g.x), kHm, FourierShape({0.0, 0.0, 0.3 * kHm}, {}));
  Reynolds2DWorkspace ws;
  Jfo2DWorkspace jws;
  const Jfo2DInput in{Film2D(h), {}};
  const auto s = SolveJfo2D(g, oil, Options2D(), in, ws, jws);
  ASSERT_TRUE(s.converged) << s.iterations;
  const auto b = ComputeJfo2DMassBalance(g, in, ws, jws);
  std::printf("[JFO 2D mass balance, steady] in %.6e, out %.6e, gap %.6e kg/s, relative error %.2e\n",
              b.inflow_kg_s, b.outflow_kg_s, b.gap_exchange_kg_s, b.relative_error);
  EXPECT_GT(b.inflow_kg_s, 0.0);
  EXPECT_NE(b.gap_exchange_kg_s, 0.0);
  EXPECT_LT(b.relative_error, 1e-6);
  // A column of the JFO solution as a 1D workspace (ExtractColumn) carries
  // the θ-weighted Couette fluxes: its face fluxes sum to the balance's.
  Reynolds1DWorkspace col;
  double in_sum = 0.0, out_sum = 0.0;
  for (int j = 0; j < g.nphi(); ++j) {
    if (g.gap_column[j]) continue;
    ExtractColumn(g, ws, j, col);
    in_sum += FaceMassFlux(g.x, col, 0) * g.dy_m;
    out_sum += FaceMassFlux(g.x, col, g.nx() - 2) * g.dy_m;
  }
  EXPECT_REL_NEAR(in_sum, b.inflow_kg_s, 1e-12);
  EXPECT_REL_NEAR(out_sum, b.outflow_kg_s, 1e-12);
  // Transient: the film opens by 50 nm in 20 µs from the steady content.
  std::vector<double> old;
  Jfo2DOilContent(in.film, ws, jws, &old);
  double content = 0.0;
  for (int j = 0; j < g.nphi(); ++j)
    for (int i = 1; i + 1 < g.nx(); ++i)
      if (!g.gap_column[j]) content += old[g.Index(i, j)] * g.x.dx_m * g.dy_m;
  EXPECT_REL_NEAR(b.content_kg, content, 1e-12);
  // The cavitated zone holds less oil than a full film would.
  double full_content = 0.0;
  for (int j = 0; j < g.nphi(); ++j)
    for (int i = 1; i + 1 < g.nx(); ++i)
      if (!g.gap_column[j]) full_content += ws.rho_kg_m3[g.Index(i, j)] * h[g.Index(i, j)] * g.x.dx_m * g.dy_m;
  EXPECT_LT(content, 0.95 * full_content);
  const auto h2 = ComposeFilm(g, Profile(g.x), kHm + 50e-9, FourierShape({0.0, 0.0, 0.3 * kHm}, {}));
  Jfo2DInput tin{Film2D(h2), {}};
  tin.film.dt_s = 2e-5;
  tin.film.rho_h_old_kg_m2 = old;
  const auto st = SolveJfo2D(g, oil, Options2D(), tin, ws, jws);
  ASSERT_TRUE(st.converged) << st.iterations;
  const auto bt = ComputeJfo2DMassBalance(g, tin, ws, jws);
  std::printf("[JFO 2D mass balance, transient] in %.6e, out %.6e, gap %.6e, accumulation %.6e kg/s, "
              "relative error %.2e (%d iterations)\n",
              bt.inflow_kg_s, bt.outflow_kg_s, bt.gap_exchange_kg_s, bt.accumulation_kg_s, bt.relative_error,
              st.iterations);
  EXPECT_GT(bt.accumulation_kg_s, 0.0);  // the opening film fills up
  EXPECT_LT(bt.relative_error, 1e-6);
}

TEST(Jfo2D, Cos2FilmRedistributesLoadAndGapIsHeld) {
  const auto oil = IsoviscousOil();
  RingGap gap;
  gap.width_m = 0.2e-3;
  const Grid2D g(kWidth, 121, kRadius, 144, gap);
  const auto prof = Profile(g.x);
  const double a = 0.3 * kHm;  // order-2 bore distortion Δh = a cos 2φ
  const auto h = ComposeFilm(g, prof, kHm, FourierShape({0.0, 0.0, a}, {}));
  Reynolds2DWorkspace ws, ss;
  Jfo2DWorkspace jws;
  const Jfo2DInput in{Film2D(h), {}};
  const auto s = SolveJfo2D(g, oil, Options2D(), in, ws, jws);
  ASSERT_TRUE(s.converged) << s.iterations;
  const auto w = LoadPerLength(g, ws, kPcav);
  // The uniform film at the mean h_m, by the 1D JFO solver.
  const auto hu = ComposeFilm(g, prof, kHm, {});
  Slice sl(g, hu, 0, Film2D(hu));
  Reynolds1DWorkspace w1;
  Jfo1DWorkspace j1;
  ASSERT_TRUE(SolveJfo1D(g.x, oil, Options1D(g.nx()), sl.in, w1, j1).converged);
  const double w_uniform = Load1D(g.x, w1.p_Pa);
  // Thickest film at φ = 0, π (cos 2φ = 1), thinnest at π/2, 3π/2.
  const int j90 = g.nphi() / 4, j180 = g.nphi() / 2, j270 = 3 * g.nphi() / 4;
  EXPECT_GT(w[j90], 1.3 * w_uniform);
  EXPECT_LT(w[j180], 0.9 * w_uniform);
  EXPECT_NEAR(w[j90], w[j270], 1e-9 * w_uniform);
  EXPECT_NEAR(*std::max_element(w.begin(), w.end()), w[j90], 1e-9 * w_uniform);
  double mean = 0.0;
  for (int j = 0; j < g.nphi(); ++j)
    if (!g.gap_column[j]) mean += w[j];
  int open = 0;
  for (char c : g.gap_column) open += c ? 0 : 1;
  mean /= open;
  // Gap columns: Dirichlet at the Eq. 35 mean, θ = 1; the rest is 1D-like.
  const double p_gap = 0.5 * (kPc + kPl);
  int gap_columns = 0;
  for (int j = 0; j < g.nphi(); ++j) {
    if (!g.gap_column[j]) continue;
    ++gap_columns;
    for (int i = 0; i < g.nx(); ++i) {
      EXPECT_EQ(ws.p_Pa[g.Index(i, j)], p_gap);
      EXPECT_EQ(jws.theta[g.Index(i, j)], 1.0);
    }
  }
  ASSERT_GE(gap_columns, 1);
  ASSERT_TRUE(SolveReynolds2D(g, oil, Options2D(), Film2D(h), ss).converged);
  const double w_jfo = TotalLoad(g, ws, kPcav), w_ss = TotalLoad(g, ss, kPcav);
  const auto b = ComputeJfo2DMassBalance(g, in, ws, jws);
  std::printf("[JFO 2D cos2φ] a/h_m = 0.3: w(thin) = %.5g, w(thick) = %.5g, w(uniform, 1D JFO) = %.5g N/m, "
              "mean over open columns %.5g (%+.2f %%); %d gap column(s) at %.3g Pa, w(gap) = %.3g; "
              "total JFO %.6g N vs SS %.6g N (%+.2e); mass balance %.1e; %d iterations\n",
              w[j90], w[j180], w_uniform, mean, 100.0 * (mean / w_uniform - 1.0), gap_columns, p_gap, w[0],
              w_jfo, w_ss, w_jfo / w_ss - 1.0, b.relative_error, s.iterations);
  // W(h) is convex (≈ 1/h), so a zero-mean variation raises the mean (Jensen).
  EXPECT_GT(mean, w_uniform);
  EXPECT_LT(mean, 1.2 * w_uniform);
  EXPECT_LT(b.relative_error, 1e-6);
  // The gap at 3 bar feeds its cavitated neighbours by pressure flow only
  // (φ-conductance ~(dx/dy)² of the x one): the totals stay close.
  EXPECT_REL_NEAR(w_jfo, w_ss, 2e-3);
  // Loads mirror about the gap at φ = 0.
  for (int j = 1; j < g.nphi() / 2; ++j) EXPECT_NEAR(w[j], w[g.nphi() - j], 1e-8 * w_uniform);
}

TEST(Jfo2D, StarvedInletPerColumnLowersLoad) {
  // Uniform film; the oil on the liner ahead of the ring is 1.6 µm in half
  // of the columns (φ < π) and flooded in the others.
  const auto oil = IsoviscousOil();
  const Grid2D g(kWidth, 161, kRadius, 48);
  const auto h = ComposeFilm(g, Profile(g.x), kHm, {});
  const double h_in = 0.5 * (h[0] + h[1]);  // the inlet face
  const double theta_in = 1.6e-6 / h_in;
  std::vector<double> fraction(g.nphi(), 1.0);
  for (int j = 0; j < g.nphi() / 2; ++j) fraction[j] = theta_in;
  Jfo2DInput in{Film2D(h), fraction};
  Reynolds2DWorkspace ws, wf;
  Jfo2DWorkspace jws, jf;
  const auto s = SolveJfo2D(g, oil, Options2D(), in, ws, jws);
  ASSERT_TRUE(s.converged) << s.iterations;
  ASSERT_TRUE(SolveJfo2D(g, oil, Options2D(), Jfo2DInput{Film2D(h), {}}, wf, jf).converged);
  const auto w = LoadPerLength(g, ws, kPcav), wfl = LoadPerLength(g, wf, kPcav);
  // Far from the flooded/starved boundaries each column is the 1D solution.
  Slice starved(g, h, 0, in.film, theta_in), flooded(g, h, 0, in.film);
  Reynolds1DWorkspace w1;
  Jfo1DWorkspace j1;
  ASSERT_TRUE(SolveJfo1D(g.x, oil, Options1D(g.nx()), starved.in, w1, j1).converged);
  const double w_starved_1d = Load1D(g.x, w1.p_Pa);
  j1.warm = false;
  ASSERT_TRUE(SolveJfo1D(g.x, oil, Options1D(g.nx()), flooded.in, w1, j1).converged);
  const double w_flooded_1d = Load1D(g.x, w1.p_Pa);
  const int js = g.nphi() / 4, jf_ = 3 * g.nphi() / 4;
  const auto b = ComputeJfo2DMassBalance(g, in, ws, jws);
  double supply = 0.0;  // all that enters a starved column is the supply film's Couette flux
  for (int j = 0; j < g.nphi(); ++j) supply += (j < g.nphi() / 2 ? 1.0 : 0.0) * kU * 850.0 * h_in * theta_in * g.dy_m;
  std::printf("[JFO 2D starved] θ_in = %.3f (1.6 um of oil): w(starved col) = %.5g (1D %.5g), w(flooded col) = %.5g "
              "(1D %.5g), total %.5g N vs flooded %.5g N; mass balance %.1e; %d iterations\n",
              theta_in, w[js], w_starved_1d, w[jf_], w_flooded_1d, TotalLoad(g, ws, kPcav), TotalLoad(g, wf, kPcav),
              b.relative_error, s.iterations);
  EXPECT_LT(w_starved_1d, 0.95 * w_flooded_1d);
  EXPECT_REL_NEAR(w[js], w_starved_1d, 1e-3);
  EXPECT_REL_NEAR(w[jf_], w_flooded_1d, 1e-3);
  EXPECT_REL_NEAR(wfl[js], w_flooded_1d, 1e-3);
  for (int j = 0; j < g.nphi(); ++j) EXPECT_LE(w[j], wfl[j] * (1.0 + 1e-9)) << j;
  EXPECT_LT(TotalLoad(g, ws, kPcav), TotalLoad(g, wf, kPcav));
  EXPECT_LT(b.relative_error, 1e-6);
  EXPECT_GT(b.inflow_kg_s, supply);  // the flooded half takes in more
}

TEST(Jfo2D, LoadSensitivitiesMatchFiniteDifferences) {
  const auto oil = PiezoviscousOil();
  RingGap gap;
  gap.width_m = 0.2e-3;
  const Grid2D g(kWidth, 101, kRadius, 36, gap);
  const auto prof = Profile(g.x);
  const auto shape = FourierShape({0.0, 0.0, 0.2 * kHm}, {});
  // Old content: the film 40 nm thicker 20 µs ago, partly filled.
  const auto h_old = ComposeFilm(g, prof, kHm + 40e-9, shape);
  std::vector<double> old;
  for (double v : h_old) old.push_back(850.0 * 0.9 * v);
  auto jfo_load = [&](double hm, double* slope) {
    const auto h = ComposeFilm(g, prof, hm, shape);
    Jfo2DInput in{Film2D(h), {}};
    in.film.dt_s = 2e-5;
    in.film.rho_h_old_kg_m2 = old;
    Reynolds2DWorkspace ws;
    Jfo2DWorkspace jws;
    EXPECT_TRUE(SolveJfo2D(g, oil, Options2D(), in, ws, jws).converged);
    if (slope) *slope = Jfo2DLoadSensitivity(g, in, ws, jws);
    return TotalLoad(g, ws, 0.0);
  };
  auto ss_load = [&](double hm, double* slope, LinearSolver2D solver) {
    const auto h = ComposeFilm(g, prof, hm, shape);
    Reynolds2DWorkspace ws;
    EXPECT_TRUE(SolveReynolds2D(g, oil, Options2D(solver), Film2D(h), ws).converged);
    if (slope) *slope = LoadSensitivity2D(g, Options2D(solver), Film2D(h), ws);
    return TotalLoad(g, ws, 0.0);
  };
  const double dh = 1e-10;
  double jfo_slope = 0.0;
  jfo_load(kHm, &jfo_slope);
  const double jfo_fd = (jfo_load(kHm + dh, nullptr) - jfo_load(kHm - dh, nullptr)) / (2 * dh);
  std::printf("[load slope] JFO 2D dW/dh_m = %.6e N/m, finite difference %.6e (%+.2e)\n", jfo_slope, jfo_fd,
              jfo_slope / jfo_fd - 1.0);
  EXPECT_LT(jfo_slope, 0.0);
  EXPECT_REL_NEAR(jfo_slope, jfo_fd, 0.02);
  for (auto solver : {LinearSolver2D::kDirect, LinearSolver2D::kLineBicgstab}) {
    double ss_slope = 0.0;
    ss_load(kHm, &ss_slope, solver);
    const double ss_fd = (ss_load(kHm + dh, nullptr, solver) - ss_load(kHm - dh, nullptr, solver)) / (2 * dh);
    std::printf("[load slope] Swift-Stieber 2D dW/dh_m = %.6e N/m, finite difference %.6e (%+.2e)\n", ss_slope,
                ss_fd, ss_slope / ss_fd - 1.0);
    EXPECT_REL_NEAR(ss_slope, ss_fd, 0.02);
  }
  Reynolds2DWorkspace cold;
  EXPECT_THROW(LoadSensitivity2D(g, Options2D(), Film2D(old), cold), SolverError);
}

TEST(Jfo2D, WarmStartConvergesInFewIterationsAndMatchesColdSolve) {
  const auto oil = PiezoviscousOil();
  const Grid2D g(kWidth, 121, kRadius, 60);
  const auto prof = Profile(g.x);
  const auto shape = FourierShape({0.0, 0.0, 0.2 * kHm}, {});
  Reynolds2DWorkspace ws;
  Jfo2DWorkspace jws;
  const auto h1 = ComposeFilm(g, prof, kHm, shape);
  const auto cold = SolveJfo2D(g, oil, Options2D(), Jfo2DInput{Film2D(h1), {}}, ws, jws);
  ASSERT_TRUE(cold.converged);
  int worst = 0;
  std::vector<double> h;
  for (double f : {1.005, 1.01, 0.995}) {  // a crank loop's small film changes
    h = ComposeFilm(g, prof, f * kHm, shape);
    const auto warm = SolveJfo2D(g, oil, Options2D(), Jfo2DInput{Film2D(h), {}}, ws, jws);
    ASSERT_TRUE(warm.converged);
    EXPECT_EQ(jws.restarts, 0);
    worst = std::max(worst, warm.iterations);
  }
  Reynolds2DWorkspace wc;
  Jfo2DWorkspace jc;
  ASSERT_TRUE(SolveJfo2D(g, oil, Options2D(), Jfo2DInput{Film2D(h), {}}, wc, jc).converged);
  std::printf("[JFO 2D warm start] cold %d iterations (%d 1D slice iterations), warm at most %d\n", cold.iterations,
              jws.slice_iterations, worst);
  EXPECT_LE(worst, 4);
  EXPECT_REL_NEAR(TotalLoad(g, ws, kPcav), TotalLoad(g, wc, kPcav), 1e-9);
}

TEST(Jfo2D, PredictedWarmStartNeedsNoMoreIterations) {
  // The radial balance's Newton on h_m: slope, predictor, solve at the new h_m.
  const auto oil = PiezoviscousOil();
  const Grid2D g(kWidth, 121, kRadius, 60);
  const auto prof = Profile(g.x);
  const auto shape = FourierShape({0.0, 0.0, 0.2 * kHm}, {});
  const auto h1 = ComposeFilm(g, prof, kHm, shape), h2 = ComposeFilm(g, prof, kHm + 15e-9, shape);
  Reynolds2DWorkspace a, b;
  Jfo2DWorkspace ja, jb;
  const Jfo2DInput in1{Film2D(h1), {}}, in2{Film2D(h2), {}};
  ASSERT_TRUE(SolveJfo2D(g, oil, Options2D(), in1, a, ja).converged);
  ASSERT_TRUE(SolveJfo2D(g, oil, Options2D(), in1, b, jb).converged);
  const double slope = Jfo2DLoadSensitivity(g, in1, b, jb);
  const double w1 = TotalLoad(g, b, kPcav);
  Jfo2DPredictUniformShift(15e-9, b, jb);
  const double w_predicted = TotalLoad(g, b, kPcav);
  const auto plain = SolveJfo2D(g, oil, Options2D(), in2, a, ja);
  const auto predicted = SolveJfo2D(g, oil, Options2D(), in2, b, jb);
  ASSERT_TRUE(plain.converged && predicted.converged);
  const double w2 = TotalLoad(g, b, kPcav);
  std::printf("[JFO 2D predictor] dW/dh_m = %.4e N/m; W %.6g -> %.6g N, predicted %.6g (%+.2e); iterations plain %d, "
              "predicted %d\n",
              slope, w1, w2, w_predicted, w_predicted / w2 - 1.0, plain.iterations, predicted.iterations);
  EXPECT_LE(predicted.iterations, plain.iterations);
  EXPECT_LT(std::abs(w_predicted - w2), 0.05 * std::abs(w2 - w1));  // first order: the error is O(dh²)
  EXPECT_REL_NEAR(TotalLoad(g, a, kPcav), w2, 1e-9);
}

TEST(Jfo2D, FlowReversalAndDeadCentreMatch1D) {
  // A crank loop passes through u = 0 (squeeze only) and reverses the flow;
  // the warm 2D solves must land on the 1D solutions of a uniform film.
  const auto oil = PiezoviscousOil();
  const Grid2D g(kWidth, 161, kRadius, 24);
  const auto h = ComposeFilm(g, Profile(g.x), kHm, {});
  Reynolds2DWorkspace ws;
  Jfo2DWorkspace jws;
  ASSERT_TRUE(SolveJfo2D(g, oil, Options2D(), Jfo2DInput{Film2D(h), {}}, ws, jws).converged);
  std::vector<double> old(g.size());
  for (int k = 0; k < g.size(); ++k) old[k] = ws.rho_kg_m3[k] * jws.theta[k] * h[k];
  const auto h2 = ComposeFilm(g, Profile(g.x), kHm - 10e-9, {});
  for (double u : {0.0, -3.0, 4.0}) {
    Jfo2DInput in{Film2D(h2, u), {}};
    in.film.dt_s = 2e-5;
    in.film.rho_h_old_kg_m2 = old;
    const auto s = SolveJfo2D(g, oil, Options2D(), in, ws, jws);
    ASSERT_TRUE(s.converged) << u << " " << s.iterations;
    Slice sl(g, h2, 0, in.film);
    Reynolds1DWorkspace w1;
    Jfo1DWorkspace j1;
    ASSERT_TRUE(SolveJfo1D(g.x, oil, Options1D(g.nx()), sl.in, w1, j1).converged);
    const double load1 = Load1D(g.x, w1.p_Pa);
    const double worst = WorstColumn(LoadPerLength(g, ws, kPcav), load1);
    const auto b = ComputeJfo2DMassBalance(g, in, ws, jws);
    std::printf("[JFO 2D warm, u = %+.0f m/s, squeeze] W1D = %.6g N/m, max |w_j/W1D - 1| = %.2e, %d iterations "
                "(%d restarts), mass balance %.1e\n",
                u, load1, worst, s.iterations, jws.restarts, b.relative_error);
    EXPECT_LE(worst, 1e-3);
    EXPECT_LT(b.relative_error, 1e-6);
    EXPECT_EQ(jws.restarts, 0);  // a reversal starts from the 1D columns at once
  }
}

TEST(Jfo2D, CrankSequenceTransportsOilAs1D) {
  // Ten implicit-Euler steps of a crank-like motion (u = 5 cos ωt through a
  // dead centre and back, h_m breathing by ±40 nm), θ history carried from
  // step to step by Jfo2DOilContent, warm starts throughout: every step of
  // the uniform 2D film equals the 1D JFO sequence, and each balance closes.
  const auto oil = PiezoviscousOil();
  const Grid2D g(kWidth, 121, kRadius, 12);
  const double dt = 5e-5;
  Reynolds2DWorkspace ws;
  Jfo2DWorkspace jws;
  Reynolds1DWorkspace w1;
  Jfo1DWorkspace j1;
  std::vector<double> old2, old1;
  int total = 0, worst_its = 0;
  double worst = 0.0, worst_balance = 0.0;
  for (int step = 0; step < 10; ++step) {
    const double phase = 2.0 * kPi * step / 10.0 + 0.1;
    const double u = kU * std::cos(phase);
    const auto h = ComposeFilm(g, Profile(g.x), kHm + 40e-9 * std::sin(phase), {});
    Jfo2DInput in{Film2D(h, u), {}};
    if (step > 0) {
      in.film.dt_s = dt;
      in.film.rho_h_old_kg_m2 = old2;
    }
    const auto s = SolveJfo2D(g, oil, Options2D(), in, ws, jws);
    ASSERT_TRUE(s.converged) << step;
    Slice sl(g, h, 0, in.film);
    if (step > 0) sl.in.film.rho_h_old_kg_m2 = old1;
    ASSERT_TRUE(SolveJfo1D(g.x, oil, Options1D(g.nx()), sl.in, w1, j1).converged) << step;
    const double load1 = Load1D(g.x, w1.p_Pa);
    worst = std::max(worst, WorstColumn(LoadPerLength(g, ws, kPcav), load1));
    worst_balance = std::max(worst_balance, ComputeJfo2DMassBalance(g, in, ws, jws).relative_error);
    total += s.iterations;
    worst_its = std::max(worst_its, s.iterations);
    Jfo2DOilContent(in.film, ws, jws, &old2);
    old1.resize(g.nx());
    for (int i = 0; i < g.nx(); ++i) old1[i] = w1.rho_kg_m3[i] * j1.theta[i] * h[i];
  }
  std::printf("[JFO 2D crank sequence] 10 steps: max |w_j/W1D - 1| = %.2e, max mass-balance error %.1e, "
              "%d iterations in all (at most %d)\n",
              worst, worst_balance, total, worst_its);
  EXPECT_LE(worst, 1e-3);
  EXPECT_LT(worst_balance, 1e-6);
}

TEST(Jfo2D, BadInputGivesClearErrors) {
  const auto oil = IsoviscousOil();
  const Grid2D g(kWidth, 41, kRadius, 12);
  auto h = ComposeFilm(g, Profile(g.x), kHm, {});
  Reynolds2DWorkspace ws;
  Jfo2DWorkspace jws;
  auto expect_error = [&](const Jfo2DInput& in, const Reynolds2DOptions& o, const std::string& key,
                          const std::string& text) {
    try {
      SolveJfo2D(g, oil, o, in, ws, jws);
      ADD_FAILURE() << "no error for " << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key);
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  std::vector<double> wrong_size(g.nphi() - 1, 0.5), zero(g.nphi(), 0.5), above(g.nphi(), 0.5);
  zero[3] = 0.0;
  above[5] = 1.5;
  expect_error(Jfo2DInput{Film2D(h), wrong_size}, Options2D(), "jfo2d.inlet_film_fraction", "one value per φ column");
  expect_error(Jfo2DInput{Film2D(h), zero}, Options2D(), "jfo2d.inlet_film_fraction", "column 3 must lie in (0, 1]");
  expect_error(Jfo2DInput{Film2D(h), above}, Options2D(), "jfo2d.inlet_film_fraction", "column 5 must lie in (0, 1]");
  std::vector<double> short_h(h.begin(), h.end() - 1);
  expect_error(Jfo2DInput{Film2D(short_h), {}}, Options2D(), "reynolds2d.film", "node values");
  h[17] = -1e-7;
  expect_error(Jfo2DInput{Film2D(h), {}}, Options2D(), "reynolds2d.film", "positive");
  h[17] = kHm;
  auto sor = Options2D();
  sor.method = Method2D::kSor;
  expect_error(Jfo2DInput{Film2D(h), {}}, sor, "jfo2d", "active-set");
  auto bad = Options2D();
  bad.tolerance = 0.0;
  expect_error(Jfo2DInput{Film2D(h), {}}, bad, "reynolds2d", "tolerance");
  Jfo2DInput transient{Film2D(h), {}};
  transient.film.dt_s = 1e-5;  // no old content
  expect_error(transient, Options2D(), "reynolds2d.input", "previous");
  Reynolds2DWorkspace fresh;
  Jfo2DWorkspace fresh_j;
  EXPECT_THROW(Jfo2DLoadSensitivity(g, Jfo2DInput{Film2D(h), {}}, fresh, fresh_j), SolverError);
}

// A textured slider: the unit cell of a periodic array of dimples, L = 1 mm
// wide along the sliding direction and 1 mm long across it (periodic in y:
// the grid's "bore" has a circumference of 1 mm), a parallel film of 1 µm
// with one smooth dimple (cos² in the distance from its centre, radius
// 0.15 mm, depth 2 µm) upstream of the centre, both edges at 1 bar, p_cav = 0
// (the 2D version of the pocketed slider of jfo_test.cpp). The dimple's
// diverging entry cavitates; Swift–Stieber reforms as soon as the pressure
// rises, JFO only once the dimple has refilled (Ausas et al. 2007).
constexpr double kCellX = 1e-3, kCellY = 0.5e-3, kCellH = 1e-6, kDimpleDepth = 2e-6, kDimpleRadius = 0.15e-3;
constexpr double kCellEdges = 1e5;

struct DimpleResult {
  double load_N = 0.0;
  int iterations = 0;
  double balance = 0.0;
};

DimpleResult DimpleLoad(int nodes, bool jfo) {
  const auto oil = IsoviscousOil();
  const Grid2D g(kCellX, nodes, kCellY / (2.0 * kPi), (nodes - 1) / 2);  // dy = dx
  std::vector<double> h(g.size());
  for (int j = 0; j < g.nphi(); ++j)
    for (int i = 0; i < g.nx(); ++i) {
      const double dx = g.x.x_m[i] + 0.2e-3, dy = g.radius_m * g.phi_rad[j] - 0.5 * kCellY;
      const double r = std::sqrt(dx * dx + dy * dy) / kDimpleRadius;
      const double c = r < 1.0 ? std::cos(0.5 * kPi * r) : 0.0;
      h[g.Index(i, j)] = kCellH + kDimpleDepth * c * c;
    }
  Reynolds2DInput f;
  f.h_node_m = h;
  f.entrainment_m_s = 2.5;
  f.sliding_m_s = 5.0;
  f.p_combustion_Pa = f.p_crankcase_Pa = kCellEdges;
  f.temperature_K = kT;
  auto o = Options2D(LinearSolver2D::kDirect);
  o.cavitation_pressure_Pa = 0.0;
  o.max_iterations = 400;
  Reynolds2DWorkspace ws;
  Jfo2DWorkspace jws;
  DimpleResult r;
  const Jfo2DInput in{f, {}};
  const auto s = jfo ? SolveJfo2D(g, oil, o, in, ws, jws) : SolveReynolds2D(g, oil, o, f, ws);
  EXPECT_TRUE(s.converged) << nodes << " " << s.iterations << " " << s.residual;
  EXPECT_GT(s.active_nodes, 0);
  r.iterations = s.iterations;
  if (jfo) r.balance = ComputeJfo2DMassBalance(g, in, ws, jws).relative_error;
  r.load_N = TotalLoad(g, ws, kCellEdges);
  return r;
}

TEST(Jfo2D, DimpledCellDiffersFromSwiftStieberAndConverges) {
  // dx = dy: the x-lines no longer dominate, so this case uses the direct
  // steps. Three grids, each halving both spacings: the observed order by
  // Richardson, p = log2((w1 − w2)/(w2 − w3)).
  const double w_ss = DimpleLoad(121, false).load_N;
  std::vector<double> w;
  for (int n : {61, 121, 241}) {
    const auto r = DimpleLoad(n, true);
    w.push_back(r.load_N);
    std::printf("[dimpled cell] %3d x %3d nodes: JFO load %.6e N (%d iterations, mass balance %.1e)\n", n, (n - 1) / 2,
                r.load_N, r.iterations, r.balance);
    EXPECT_LT(r.balance, 1e-6);
  }
  const double order = std::log2((w[0] - w[1]) / (w[1] - w[2]));
  const double extrapolated = w[2] + (w[2] - w[1]) / (std::pow(2.0, order) - 1.0);
  std::printf("[dimpled cell] Swift-Stieber %.6e N (121 nodes), JFO/SS = %.3f; JFO observed order %.2f, "
              "extrapolated %.6e N, finest grid error %.2e\n",
              w_ss, w[2] / w_ss, order, extrapolated, w[2] / extrapolated - 1.0);
  RecordProperty("jfo2d_dimple_observed_order", std::to_string(order));
  EXPECT_LT(w[2], 0.1 * w_ss);  // the models differ by far more than discretisation
  EXPECT_GT(w[2], 0.0);
  EXPECT_GT(order, 0.7);  // first-order upwind θ at the reformation front
  EXPECT_LT(order, 1.5);
  EXPECT_LT(std::abs(w[2] / extrapolated - 1.0), 0.02);
}

TEST(Reynolds2D, ColumnLoadSensitivitiesSplitTheTotalAndMatchFiniteDifferences) {
  // The elastic coupling's film stiffness per column (ColumnStiffness2D)
  // reads the dp/dh_m that LoadSensitivity2D leaves: its column sums must
  // add up to that total and match each column's load difference.
  const auto oil = PiezoviscousOil();
  RingGap gap;
  gap.width_m = 0.2e-3;
  const Grid2D g(kWidth, 81, kRadius, 36, gap);
  const auto prof = Profile(g.x);
  const auto shape = FourierShape({0.0, 0.0, 0.2 * kHm}, {});
  for (auto solver : {LinearSolver2D::kDirect, LinearSolver2D::kLineBicgstab}) {
    const auto h = ComposeFilm(g, prof, kHm, shape);
    Reynolds2DWorkspace ws;
    std::vector<double> columns;
    EXPECT_FALSE(ColumnLoadSensitivity2D(g, ws, columns));  // no solve yet
    ASSERT_TRUE(SolveReynolds2D(g, oil, Options2D(solver), Film2D(h), ws).converged);
    const double total = LoadSensitivity2D(g, Options2D(solver), Film2D(h), ws);
    ASSERT_TRUE(ColumnLoadSensitivity2D(g, ws, columns));
    ASSERT_EQ(static_cast<int>(columns.size()), g.nphi());
    double sum = 0.0;
    for (double d : columns) sum += d;
    EXPECT_REL_NEAR(sum * g.dy_m, total, 1e-12);
    const auto w0 = LoadPerLength(g, ws, 0.0);
    const double dh = 1e-4 * kHm;
    const auto h1 = ComposeFilm(g, prof, kHm + dh, shape);
    Reynolds2DWorkspace w1ws;
    ASSERT_TRUE(SolveReynolds2D(g, oil, Options2D(solver), Film2D(h1), w1ws).converged);
    const auto w1 = LoadPerLength(g, w1ws, 0.0);
    double largest = 0.0;
    for (double d : columns) largest = std::max(largest, std::abs(d));
    for (int j = 0; j < g.nphi(); ++j) EXPECT_NEAR(columns[j], (w1[j] - w0[j]) / dh, 0.02 * largest) << "column " << j;
  }
}

}  // namespace
}  // namespace ringsim::reynolds
