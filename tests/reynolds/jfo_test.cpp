// SPEC §5/§9 checks of the mass-conserving (JFO) solver: agreement with
// Swift–Stieber on a flooded ring, steady and transient mass balance, a
// pocketed slider where the two models differ (with grid convergence),
// the load slope, and the input checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "ringsim/reynolds/film_balance.hpp"
#include "ringsim/reynolds/jfo1d.hpp"
#include "ringsim/reynolds/reynolds1d.hpp"
#include "reynolds_test_util.hpp"
#include "tolerance.hpp"

namespace ringsim::reynolds {
namespace {

constexpr double kEta = 0.01;   // Pa·s
constexpr double kRho = 850.0;  // kg/m³
constexpr double kAmbient = 101325.0;

lubricant::Lubricant IsoviscousOil() { return testing::IsoviscousOil(kEta, kRho); }
using testing::Film;

double Load(const Grid1D& g, const std::vector<double>& p, double p_ref) {
  const int n = g.nodes();
  double w = 0.0;
  for (int i = 0; i < n; ++i) w += (i == 0 || i == n - 1 ? 0.5 : 1.0) * (p[i] - p_ref);
  return w * g.dx_m;
}

ReynoldsOptions Options(double p_cav, Cavitation c) {
  ReynoldsOptions o;
  o.cavitation_pressure_Pa = p_cav;
  o.cavitation = c;
  o.max_iterations = 500;
  return o;
}

// The seed's ring face: crown 10 µm over 1.2 mm.
constexpr double kB = 1.2e-3, kCrown = 10e-6;
auto RingFilm(double h0) {
  return [h0](double x) { return h0 + kCrown * std::pow(x / (0.5 * kB), 2); };
}

TEST(ReynoldsJfo, SteadyFloodedRingEqualsSwiftStieber) {
  const auto oil = IsoviscousOil();
  for (double h0 : {0.5e-6, 1e-6, 3e-6}) {
    for (double u : {5.0, -3.0}) {
      const Film f(kB, 400, RingFilm(h0));
      Reynolds1DWorkspace ss, ws;
      Jfo1DWorkspace jws;
      ASSERT_TRUE(SolveReynolds1D(f.grid, oil, Options(kAmbient, Cavitation::kSwiftStieber),
                                  f.Input(u, kAmbient), ss)
                      .converged);
      const Jfo1DInput in{f.Input(u, kAmbient)};
      const auto s = SolveJfo1D(f.grid, oil, Options(kAmbient, Cavitation::kJfo), in, ws, jws);
      ASSERT_TRUE(s.converged) << s.iterations;
      EXPECT_GT(s.active_nodes, 0);
      const double w_ss = Load(f.grid, ss.p_Pa, kAmbient), w_jfo = Load(f.grid, ws.p_Pa, kAmbient);
      std::printf("flooded ring h0 = %.1f um, u = %+.0f m/s: load JFO/SS - 1 = %.2e (%d iterations)\n",
                  h0 * 1e6, u, w_jfo / w_ss - 1.0, s.iterations);
      EXPECT_REL_NEAR(w_jfo, w_ss, 2e-3);
      // With the gas above the ring (5 bar) and 1.5 bar below, the film
      // reforms at the trailing edge: Swift–Stieber rises from p_cav at once,
      // JFO only where the oil pushed back from the edge fills the gap. Into
      // the 1.5 bar edge (u > 0) the loads still agree within 0.2 %; against
      // the 5 bar edge (u < 0) the reformation zone is wider and the models
      // differ by a few per cent (reported, bounded loosely).
      Jfo1DInput gas{f.Input(u, kAmbient)};
      gas.film.p_combustion_Pa = 5e5;
      gas.film.p_crankcase_Pa = 1.5e5;
      Reynolds1DWorkspace ss_gas, ws_gas;
      Jfo1DWorkspace jws_gas;
      ASSERT_TRUE(SolveReynolds1D(f.grid, oil, Options(kAmbient, Cavitation::kSwiftStieber), gas.film, ss_gas)
                      .converged);
      const auto sg = SolveJfo1D(f.grid, oil, Options(kAmbient, Cavitation::kJfo), gas, ws_gas, jws_gas);
      ASSERT_TRUE(sg.converged) << sg.iterations;
      const double g_ss = Load(f.grid, ss_gas.p_Pa, kAmbient), g_jfo = Load(f.grid, ws_gas.p_Pa, kAmbient);
      std::printf("  with 5 / 1.5 bar edges: load JFO/SS - 1 = %.2e (%d iterations, %d cavitated)\n",
                  g_jfo / g_ss - 1.0, sg.iterations, sg.active_nodes);
      EXPECT_REL_NEAR(g_jfo, g_ss, u > 0.0 ? 2e-3 : 5e-2);
      // The cavitated zone carries a film fraction that falls with the
      // diverging gap: θ h = const (pure Couette) downstream of the rupture.
      for (int i = 1; i + 1 < f.grid.nodes(); ++i) {
        EXPECT_LE(jws.theta[i], 1.0);
        EXPECT_GE(jws.theta[i], 0.0);
      }
    }
  }
}

TEST(ReynoldsJfo, SteadyMassBalanceClosesAndSwiftStieberDoesNot) {
  const auto oil = IsoviscousOil();
  const Film f(kB, 400, RingFilm(1e-6));
  Reynolds1DWorkspace ws, ss;
  Jfo1DWorkspace jws;
  const Jfo1DInput in{f.Input(5.0, kAmbient)};
  ASSERT_TRUE(SolveJfo1D(f.grid, oil, Options(kAmbient, Cavitation::kJfo), in, ws, jws).converged);
  const auto b = ComputeJfoMassBalance(f.grid, in, ws, jws);
  std::printf("steady JFO: inflow %.9e, outflow %.9e kg/(m s), relative error %.2e\n",
              b.inflow_kg_m_s, b.outflow_kg_m_s, b.relative_error);
  EXPECT_GT(b.inflow_kg_m_s, 0.0);
  EXPECT_LT(b.relative_error, 1e-6);
  // Swift–Stieber: the cavitated nodes only satisfy F ≥ 0, so oil is made
  // in the diverging zone (outflow u ρ h at the edge ≫ inflow).
  ASSERT_TRUE(SolveReynolds1D(f.grid, oil, Options(kAmbient, Cavitation::kSwiftStieber), in.film, ss)
                  .converged);
  const double q_in = FaceMassFlux(f.grid, ss, 0), q_out = FaceMassFlux(f.grid, ss, f.grid.nodes() - 2);
  std::printf("steady Swift-Stieber: outflow/inflow = %.3f\n", q_out / q_in);
  EXPECT_GT(q_out / q_in, 1.5);
}

TEST(ReynoldsJfo, LoadSensitivityMatchesFiniteDifference) {
  const auto oil = IsoviscousOil();
  auto load_at = [&](double h0, double* slope) {
    const Film f(kB, 400, RingFilm(h0));
    std::vector<double> old(f.node.size());
    for (size_t i = 0; i < old.size(); ++i) old[i] = kRho * 0.8 * (f.node[i] - h0 + 1.5e-6);
    Jfo1DInput in{f.Input(3.0, kAmbient)};
    in.film.dt_s = 1e-5;
    in.film.rho_h_old_kg_m2 = old;
    Reynolds1DWorkspace ws;
    Jfo1DWorkspace jws;
    EXPECT_TRUE(SolveJfo1D(f.grid, oil, Options(kAmbient, Cavitation::kJfo), in, ws, jws).converged);
    if (slope) *slope = JfoLoadSensitivity(f.grid, in, ws, jws);
    return Load(f.grid, ws.p_Pa, 0.0);
  };
  double slope = 0.0;
  load_at(1e-6, &slope);
  const double dh = 1e-10;
  const double fd = (load_at(1e-6 + dh, nullptr) - load_at(1e-6 - dh, nullptr)) / (2 * dh);
  EXPECT_REL_NEAR(slope, fd, 0.02);
}

// A parallel slider (h0 = 1 µm over 1 mm) with one smooth pocket (depth
// 2 µm, cos² flanks) upstream of the centre, both edges at 1 bar, p_cav = 0:
// the pocket's diverging entry cavitates and its converging exit reforms
// the film. Swift–Stieber reforms as soon as the pressure rises above p_cav
// and carries a load; JFO reforms only once the pocket has refilled with
// the oil carried through the cavitated zone, so almost no pressure builds
// (Ausas et al. 2007 report the same for textured bearings).
constexpr double kSliderB = 1e-3, kH0 = 1e-6, kDepth = 2e-6, kPocketHalf = 0.1e-3;
constexpr double kSliderEdges = 1e5, kSliderCav = 0.0;
double PocketFilm(double x) {
  const double xc = -0.2e-3;
  const double s = (x - xc) / kPocketHalf;
  if (std::abs(s) >= 1.0) return kH0;
  const double c = std::cos(0.5 * M_PI * s);
  return kH0 + kDepth * c * c;
}

double PocketLoad(int nodes, Cavitation cav, int* iterations = nullptr) {
  const auto oil = IsoviscousOil();
  const Film f(kSliderB, nodes, PocketFilm);
  Reynolds1DWorkspace ws;
  Jfo1DWorkspace jws;
  const Jfo1DInput in{f.Input(2.5, kSliderEdges)};
  const auto o = Options(kSliderCav, cav);
  const auto s = cav == Cavitation::kJfo ? SolveJfo1D(f.grid, oil, o, in, ws, jws)
                                         : SolveReynolds1D(f.grid, oil, o, in.film, ws);
  EXPECT_TRUE(s.converged) << nodes;
  EXPECT_GT(s.active_nodes, 0) << nodes;
  if (iterations) *iterations = s.iterations;
  if (cav == Cavitation::kJfo) {
    EXPECT_LT(ComputeJfoMassBalance(f.grid, in, ws, jws).relative_error, 1e-6);
  }
  return Load(f.grid, ws.p_Pa, kSliderEdges);
}

TEST(ReynoldsJfo, PocketedSliderDiffersFromSwiftStieberAndConverges) {
  const double w_ss = PocketLoad(1601, Cavitation::kSwiftStieber);
  const double w_ref = PocketLoad(25601, Cavitation::kJfo);
  std::printf("pocketed slider: Swift-Stieber load %.6e N/m, JFO %.6e N/m (25601 nodes)\n", w_ss, w_ref);
  EXPECT_LT(w_ref, 0.1 * w_ss);  // the models differ by far more than discretisation
  EXPECT_GT(w_ref, 0.0);
  // With a free boundary (the reformation front falls between nodes, θ
  // upwinded) the error oscillates inside a shrinking envelope: fit the
  // observed order over four grid halvings against the 25601-node solution
  // (8× finer than the finest grid of the fit).
  const std::vector<int> grids = {201, 401, 801, 1601, 3201};
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::vector<double> err;
  for (int nodes : grids) {
    int its = 0;
    const double w = PocketLoad(nodes, Cavitation::kJfo, &its);
    err.push_back(std::abs(w / w_ref - 1.0));
    std::printf("pocketed slider, %5d nodes: JFO load %.6e N/m, relative error %.2e (%d iterations)\n",
                nodes, w, err.back(), its);
    const double x = std::log(1.0 / (nodes - 1)), y = std::log(err.back());
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double m = static_cast<double>(grids.size());
  const double order = (m * sxy - sx * sy) / (m * sxx - sx * sx);
  std::printf("pocketed slider JFO load: observed order %.2f (least squares, 201..3201 nodes)\n", order);
  RecordProperty("jfo_pocket_observed_order", std::to_string(order));
  EXPECT_GT(order, 0.8);
  EXPECT_LT(err.back(), 1e-3);
}

// Starved inlet (SPEC §8). Flooded, this film (h0 = 1 µm) takes in the
// Couette flux of a gap of ≈ 1.22 µm (the rest of the inlet gap's oil is
// pushed back by the inlet pressure gradient); a supply above that changes
// only the back-flow, one below it is all that enters: the meniscus moves
// into the gap, the pressure builds later, the load at the same h_m falls,
// and the mass balance still closes. A supply thinner than h0 cannot fill
// the gap anywhere: no film pressure (only the inlet gas).
TEST(ReynoldsJfo, StarvedInletCarriesLessLoadAndConservesTheSupply) {
  const auto oil = IsoviscousOil();
  const double h0 = 1e-6, u = 5.0;
  const Film f(kB, 400, RingFilm(h0));
  double last = INFINITY, flooded = 0.0;
  for (double oil_um : {0.0, 1.20, 1.15, 1.10, 1.05}) {  // θ_in h at the inlet face; 0: flooded
    const double theta_in = oil_um > 0.0 ? oil_um * 1e-6 / f.face[0] : 1.0;
    Jfo1DInput in{f.Input(u, kAmbient), theta_in};
    in.film.p_combustion_Pa = 3e5;  // gas on the inlet side
    Reynolds1DWorkspace ws;
    Jfo1DWorkspace jws;
    const auto s = SolveJfo1D(f.grid, oil, Options(kAmbient, Cavitation::kJfo), in, ws, jws);
    ASSERT_TRUE(s.converged) << theta_in;
    const double w = Load(f.grid, ws.p_Pa, kAmbient);
    const auto b = ComputeJfoMassBalance(f.grid, in, ws, jws);
    int meniscus = 1;
    while (meniscus < f.grid.nodes() - 1 && !jws.full[meniscus]) ++meniscus;
    std::printf("inlet oil %.2f um (theta %.3f): load %.4e N/m, meniscus at x = %+.4f mm, inflow %.4e kg/(m s), "
                "balance error %.1e (%d iterations)\n",
                oil_um, theta_in, w, f.grid.x_m[meniscus] * 1e3, b.inflow_kg_m_s, b.relative_error, s.iterations);
    EXPECT_LT(b.relative_error, 1e-6);
    if (theta_in == 1.0) {
      flooded = w;
    } else {
      EXPECT_LT(w, (oil_um == 1.20 ? 0.99 : 1.0) * last);
      // The supply is all that enters: the Couette flux of the inlet face.
      EXPECT_REL_NEAR(b.inflow_kg_m_s, u * kRho * f.face[0] * theta_in, 1e-9);
      EXPECT_GT(f.grid.x_m[meniscus], f.grid.x_m[1]);
    }
    last = w;
  }
  EXPECT_LT(last, 0.8 * flooded);
  EXPECT_GT(last, 0.05 * flooded);
}

// The bordered JFO iteration (film_balance.hpp) against the separate one:
// a ring film of the seed's piezoviscous oil in a transient step whose
// applied load is the film load of SolveJfo1D at h_star (no asperities).
// Started warm from the solve at 1.04 h_star, it must find h_star, the same
// p–θ field and set, and a closed mass balance.
void NoAsperities(const void*, double, double* load, double* slope) { *load = *slope = 0.0; }

TEST(ReynoldsJfo, BorderedLoadIterationFindsTheSeparateSolution) {
  const lubricant::Lubricant oil{lubricant::OilSpec{}};  // Houpert, Dowson–Higginson (seed oil)
  constexpr double h_star = 0.8e-6, T = 380.0;
  const Film shape(kB, 300, RingFilm(0.0));  // s(x): the profile above h_m
  auto input_at = [&](double h, std::vector<double>& node, std::vector<double>& face,
                      const std::vector<double>& rho_h_old) {
    for (size_t i = 0; i < node.size(); ++i) node[i] = h + shape.node[i];
    for (size_t f = 0; f < face.size(); ++f) face[f] = h + shape.face[f];
    Jfo1DInput in;
    in.film.h_node_m = node;
    in.film.h_face_m = face;
    in.film.entrainment_m_s = 4.0;
    in.film.sliding_m_s = 8.0;
    in.film.p_combustion_Pa = 2e5;
    in.film.p_crankcase_Pa = kAmbient;
    in.film.temperature_K = T;
    in.film.dt_s = 5e-5;
    in.film.rho_h_old_kg_m2 = rho_h_old;
    return in;
  };
  const int n = shape.grid.nodes();
  std::vector<double> old(n), node(n), face(n - 1);
  for (int i = 0; i < n; ++i) old[i] = 840.0 * (h_star + 1.02 * shape.node[i]);  // a slightly wider gap before
  const auto opt = Options(kAmbient, Cavitation::kJfo);
  // Reference: SolveJfo1D at h_star.
  Reynolds1DWorkspace ref;
  Jfo1DWorkspace jref;
  ASSERT_TRUE(SolveJfo1D(shape.grid, oil, opt, input_at(h_star, node, face, old), ref, jref).converged);
  const double applied = Load(shape.grid, ref.p_Pa, 0.0);
  // Warm start at 1.04 h_star, then the bordered iteration.
  Reynolds1DWorkspace ws;
  Jfo1DWorkspace jws;
  ASSERT_TRUE(SolveJfo1D(shape.grid, oil, opt, input_at(1.04 * h_star, node, face, old), ws, jws).converged);
  FilmLoadBalance bal;
  bal.s_node_m = shape.node;
  bal.s_face_m = shape.face;
  bal.applied_N_per_m = applied;
  bal.min_film_m = 1e-8;
  bal.max_film_m = 1e-4;
  bal.load_tolerance = 1e-10;
  bal.asperity = &NoAsperities;
  const Jfo1DInput in = input_at(1.04 * h_star, node, face, old);
  const auto r = SolveJfo1DWithLoad(shape.grid, oil, opt, in, node, face, 1.04 * h_star, bal, ws, jws);
  ASSERT_TRUE(r.applicable);
  ASSERT_TRUE(r.converged) << r.evaluations;
  std::printf("bordered JFO: h_m/h* - 1 = %.2e after %d evaluations, %d cavitated\n", r.h_min_m / h_star - 1.0,
              r.evaluations, r.reynolds.active_nodes);
  EXPECT_REL_NEAR(r.h_min_m, h_star, 1e-8);
  EXPECT_REL_NEAR(r.film_N_per_m, applied, 1e-10);
  EXPECT_GT(r.reynolds.active_nodes, 0);
  double p_max = 0.0;
  for (int i = 0; i < n; ++i) p_max = std::max(p_max, ref.p_Pa[i]);
  for (int i = 1; i + 1 < n; ++i) {
    EXPECT_EQ(jws.full[i], jref.full[i]) << i;
    EXPECT_TOL_NEAR(ws.p_Pa[i], ref.p_Pa[i], 0.0, 1e-7 * p_max) << i;
    EXPECT_TOL_NEAR(jws.theta[i], jref.theta[i], 0.0, 1e-7) << i;
  }
  EXPECT_LT(ComputeJfoMassBalance(shape.grid, in, ws, jws).relative_error, 1e-6);
  // The slope of the last step is the converged sensitivity's, to the
  // step's size.
  const double slope = JfoLoadSensitivity(shape.grid, in, ws, jws);
  EXPECT_REL_NEAR(r.slope_N_per_m2, slope, 1e-3);
}

TEST(ReynoldsJfo, BorderedLoadIterationThatGivesUpLeavesTheStartUnchanged) {
  const auto oil = IsoviscousOil();
  const Film f(kB, 200, RingFilm(1e-6));
  Reynolds1DWorkspace ws;
  Jfo1DWorkspace jws;
  const auto opt = Options(kAmbient, Cavitation::kJfo);
  ASSERT_TRUE(SolveJfo1D(f.grid, oil, opt, Jfo1DInput{f.Input(3.0, kAmbient)}, ws, jws).converged);
  const std::vector<double> p0 = ws.p_Pa, theta0 = jws.theta;
  const std::vector<char> full0 = jws.full;
  std::vector<double> node(f.node.size()), face(f.face.size()), s_node(f.node.size()), s_face(f.face.size());
  for (size_t i = 0; i < node.size(); ++i) s_node[i] = f.node[i] - 1e-6;
  for (size_t i = 0; i < face.size(); ++i) s_face[i] = f.face[i] - 1e-6;
  FilmLoadBalance bal;
  bal.s_node_m = s_node;
  bal.s_face_m = s_face;
  bal.applied_N_per_m = 10.0 * Load(f.grid, p0, 0.0);
  bal.min_film_m = 1e-8;
  bal.max_film_m = 1e-4;
  bal.max_iterations = 1;  // one evaluation: cannot converge
  bal.asperity = &NoAsperities;
  Reynolds1DInput film = f.Input(3.0, kAmbient);
  film.h_node_m = node;
  film.h_face_m = face;
  const auto r = SolveJfo1DWithLoad(f.grid, oil, opt, Jfo1DInput{film}, node, face, 1e-6, bal, ws, jws);
  ASSERT_TRUE(r.applicable);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.evaluations, 1);
  EXPECT_EQ(ws.p_Pa, p0);
  EXPECT_EQ(jws.theta, theta0);
  EXPECT_EQ(jws.full, full0);
  EXPECT_FALSE(jws.dz_dh_valid);
  // A starved inlet is not for this iteration.
  const auto starved = SolveJfo1DWithLoad(f.grid, oil, opt, Jfo1DInput{film, 0.5}, node, face, 1e-6, bal, ws, jws);
  EXPECT_FALSE(starved.applicable);
}

}  // namespace
}  // namespace ringsim::reynolds
