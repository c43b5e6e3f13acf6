// SPEC §9 analytical checks of the 1D Reynolds solver: Martin's rigid
// cylinder with a Reynolds exit, half-Sommerfeld, the plane inclined slider,
// squeeze of an infinite parabola, grid convergence, LCP vs SOR.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "ringsim/reynolds/reynolds1d.hpp"
#include "reynolds_test_util.hpp"
#include "tolerance.hpp"

namespace ringsim::reynolds {
namespace {

constexpr double kEta = 0.01;    // Pa·s
constexpr double kRho = 850.0;   // kg/m³

lubricant::Lubricant IsoviscousOil() { return testing::IsoviscousOil(kEta, kRho); }
using testing::Film;

double Load(const Film& f, const std::vector<double>& p, double p_ref, bool positive_only = false) {
  const int n = f.grid.nodes();
  double w = 0.0;
  for (int i = 0; i < n; ++i) {
    double v = p[i] - p_ref;
    if (positive_only) v = std::max(v, 0.0);
    w += (i == 0 || i == n - 1 ? 0.5 : 1.0) * v;
  }
  return w * f.grid.dx_m;
}

ReynoldsOptions Options(double p_cav) {
  ReynoldsOptions o;
  o.cavitation_pressure_Pa = p_cav;
  o.max_iterations = 500;
  return o;
}

// Rigid cylinder (parabola x²/2R) on a plane, inlet 100 contact half-widths
// √(2R h0) upstream: δ/h0 = 1e4 as SPEC §9 asks.
constexpr double kR = 0.01, kH0 = 1e-6, kU = 2.0;
const double kL = std::sqrt(2.0 * kR * kH0);
auto Parabola = [](double x) { return kH0 + x * x / (2.0 * kR); };

TEST(ReynoldsAnalytic, MartinLoadAndRuptureWithReynoldsExit) {
  const Film f(200.0 * kL, 20001, Parabola);
  const auto oil = IsoviscousOil();
  Reynolds1DWorkspace ws;
  const auto s = SolveReynolds1D(f.grid, oil, Options(0.0), f.Input(kU, 0.0), ws);
  ASSERT_TRUE(s.converged) << s.iterations;
  const double expected = 4.895 * kEta * kU * kR / kH0;
  EXPECT_REL_NEAR(Load(f, ws.p_Pa, 0.0), expected, 0.005);
  // Rupture as the cycle outputs locate it.
  const auto cb = FindCavitationBoundaries(f.grid, f.Input(kU, 0.0), ws);
  ASSERT_TRUE(cb.ruptured);
  EXPECT_REL_NEAR(cb.x_rupture_m, 0.4751 * kL, 0.005);
  EXPECT_DOUBLE_EQ(cb.x_reformation_m, f.grid.x_m.back());  // flooded: cavitated to the edge
}

TEST(ReynoldsAnalytic, HalfSommerfeldLoad) {
  const Film f(200.0 * kL, 20001, Parabola);
  const auto oil = IsoviscousOil();
  Reynolds1DWorkspace ws;
  // No cavitation bound: the full-Sommerfeld antisymmetric field, then the
  // negative half discarded (half-Sommerfeld).
  const auto s = SolveReynolds1D(f.grid, oil, Options(-1e30), f.Input(kU, 0.0), ws);
  ASSERT_TRUE(s.converged);
  EXPECT_EQ(s.active_nodes, 0);
  EXPECT_REL_NEAR(Load(f, ws.p_Pa, 0.0, true), 4.000 * kEta * kU * kR / kH0, 0.005);
  EXPECT_NEAR(Load(f, ws.p_Pa, 0.0), 0.0, 1e-6 * 4.0 * kEta * kU * kR / kH0);
}

double SliderLoadCoefficient(double K, int nodes) {
  const double B = 1e-3, ho = 1e-6, U = 5.0;
  // Inlet (upstream, x = −B/2) film (1 + K) h_o, outlet h_o.
  const Film f(B, nodes, [&](double x) { return ho * (1.0 + K * (0.5 - x / B)); });
  const auto oil = IsoviscousOil();
  Reynolds1DWorkspace ws;
  const auto s = SolveReynolds1D(f.grid, oil, Options(0.0), f.Input(0.5 * U, 0.0), ws);
  EXPECT_TRUE(s.converged);
  EXPECT_EQ(s.active_nodes, 0);  // converging wedge: full film
  return Load(f, ws.p_Pa, 0.0) * ho * ho / (kEta * U * B * B);
}

TEST(ReynoldsAnalytic, InclinedSliderMatchesClosedForm) {
  for (double K : {0.5, 1.189, 2.0, 4.0}) {
    const double exact = 6.0 / (K * K) * (std::log(1.0 + K) - 2.0 * K / (2.0 + K));
    EXPECT_REL_NEAR(SliderLoadCoefficient(K, 1001), exact, 1e-4) << "K = " << K;
  }
  EXPECT_NEAR(SliderLoadCoefficient(1.189, 1001), 0.16024, 2e-5);
}

TEST(ReynoldsAnalytic, GridConvergenceOfTheLoadIsSecondOrder) {
  // Observed order from three grids halving dx (Richardson).
  const double w1 = SliderLoadCoefficient(1.189, 21);
  const double w2 = SliderLoadCoefficient(1.189, 41);
  const double w4 = SliderLoadCoefficient(1.189, 81);
  const double order = std::log2(std::abs(w1 - w2) / std::abs(w2 - w4));
  std::printf("inclined slider load: observed order of grid convergence %.3f\n", order);
  RecordProperty("observed_order", std::to_string(order));
  EXPECT_GT(order, 1.8);
  EXPECT_LT(order, 2.2);
}

TEST(ReynoldsAnalytic, GridConvergenceOfTheMartinLoad) {
  // With a free boundary (the Reynolds exit falls between nodes) the error
  // oscillates inside a first-order envelope: we require the envelope to
  // shrink at least like dx (8× finer grids → ≥ 4× smaller worst error) and
  // report the observed order. The 2e-4 floor is the finite inlet.
  const auto oil = IsoviscousOil();
  const double exact = 4.895;
  std::vector<double> err;
  const std::vector<int> grids = {1001, 2001, 8001, 16001};
  for (int nodes : grids) {
    const Film f(200.0 * kL, nodes, Parabola);
    Reynolds1DWorkspace ws;
    ASSERT_TRUE(SolveReynolds1D(f.grid, oil, Options(0.0), f.Input(kU, 0.0), ws).converged);
    err.push_back(std::abs(Load(f, ws.p_Pa, 0.0) / (kEta * kU * kR / kH0) / exact - 1.0));
    std::printf("Martin load, %d nodes (dx = %.3f half-widths): relative error %.2e\n", nodes,
                200.0 / (nodes - 1), err.back());
  }
  const double order = std::log(err[0] / err[2]) / std::log(8.0);
  std::printf("Martin load: observed order %.2f (1001 -> 8001 nodes)\n", order);
  RecordProperty("martin_observed_order", std::to_string(order));
  EXPECT_LT(std::max(err[2], err[3]), 0.25 * std::max(err[0], err[1]));
  EXPECT_LT(err[3], 1e-3);
}

TEST(ReynoldsAnalytic, SqueezeOfInfiniteParabola) {
  const double V = 1e-3;  // approach speed [m/s]
  const Film f(200.0 * kL, 20001, Parabola);
  const auto oil = IsoviscousOil();
  std::vector<double> rho_h_old;
  const double dt = 1e-6;
  for (double h : f.node) rho_h_old.push_back(kRho * (h + V * dt));  // film was thicker
  Reynolds1DInput in = f.Input(0.0, 0.0);
  in.dt_s = dt;
  in.rho_h_old_kg_m2 = rho_h_old;
  Reynolds1DWorkspace ws;
  ASSERT_TRUE(SolveReynolds1D(f.grid, oil, Options(0.0), in, ws).converged);
  const double expected =
      3.0 * std::sqrt(2.0) * std::numbers::pi * kEta * V * std::pow(kR, 1.5) / std::pow(kH0, 1.5);
  EXPECT_REL_NEAR(Load(f, ws.p_Pa, 0.0), expected, 0.005);
}

TEST(ReynoldsAnalytic, LcpAndSorAgreeOnTheSameGrid) {
  // A ring-like parabola (crown 10 µm on 1.2 mm) at 1 µm, cavitating.
  const double b = 1.2e-3, delta = 10e-6;
  const Film f(b, 200, [&](double x) { return 1e-6 + delta * std::pow(x / (0.5 * b), 2); });
  const auto oil = IsoviscousOil();
  const double p_amb = 101325.0;
  ReynoldsOptions lcp = Options(p_amb);
  ReynoldsOptions sor = lcp;
  sor.method = Method::kSor;
  sor.sor_relaxation = 1.95;
  sor.sor_tolerance = 1e-9;
  Reynolds1DWorkspace ws_lcp, ws_sor;
  const auto a = SolveReynolds1D(f.grid, oil, lcp, f.Input(5.0, p_amb), ws_lcp);
  const auto s = SolveReynolds1D(f.grid, oil, sor, f.Input(5.0, p_amb), ws_sor);
  ASSERT_TRUE(a.converged);
  ASSERT_TRUE(s.converged) << s.iterations;
  EXPECT_GT(a.active_nodes, 0);
  EXPECT_REL_NEAR(Load(f, ws_sor.p_Pa, p_amb), Load(f, ws_lcp.p_Pa, p_amb), 1e-3);
  EXPECT_LT(a.iterations, 30);
}

TEST(ReynoldsAnalytic, LoadSensitivityMatchesFiniteDifference) {
  const double b = 1.2e-3, delta = 10e-6;
  const auto oil = IsoviscousOil();
  auto load_at = [&](double h0, double* slope) {
    const Film f(b, 400, [&](double x) { return h0 + delta * std::pow(x / (0.5 * b), 2); });
    std::vector<double> old(f.node.size());
    for (size_t i = 0; i < old.size(); ++i) old[i] = kRho * (f.node[i] - h0 + 1.5e-6);
    Reynolds1DInput in = f.Input(3.0, 101325.0);
    in.dt_s = 1e-5;
    in.rho_h_old_kg_m2 = old;
    Reynolds1DWorkspace ws;
    EXPECT_TRUE(SolveReynolds1D(f.grid, oil, Options(101325.0), in, ws).converged);
    if (slope) *slope = LoadSensitivity(f.grid, in, ws);
    return Load(f, ws.p_Pa, 0.0);
  };
  double slope = 0.0;
  load_at(1e-6, &slope);
  const double dh = 1e-10;
  const double fd = (load_at(1e-6 + dh, nullptr) - load_at(1e-6 - dh, nullptr)) / (2 * dh);
  EXPECT_REL_NEAR(slope, fd, 0.02);
}

}  // namespace
}  // namespace ringsim::reynolds
