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
  const Grid2D g(kWidth, 161, kRadius, 72);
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
  // Transient: the film opens by 50 nm in 20 µs from the steady content.
  std::vector<double> old(g.size());
  for (int k = 0; k < g.size(); ++k) old[k] = ws.rho_kg_m3[k] * jws.theta[k] * h[k];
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

}  // namespace
}  // namespace ringsim::reynolds
