// The 2D JFO film and the radial balance in one bordered Newton iteration
// (film_balance.hpp SolveJfo2DWithLoad): it must find the h_m, p–θ field
// and cavitated set that the separate solve gives for the same load, keep
// the oil balance closed, give back the state on entry when it gives up,
// and decline what it does not handle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "reynolds_test_util.hpp"
#include "ringsim/common/input_error.hpp"
#include "ringsim/reynolds/film_balance.hpp"
#include "ringsim/reynolds/jfo2d.hpp"
#include "ringsim/reynolds/reynolds2d.hpp"
#include "tolerance.hpp"

namespace ringsim::reynolds {
namespace {

constexpr double kWidth = 1.15e-3, kCrown = 5e-6, kRadius = 44e-3;
constexpr double kHStar = 0.9e-6;  // the h_m whose film load is applied [m]
constexpr double kPcav = 1e5;

void NoAsperities(const void*, double, double* load, double* slope) { *load = *slope = 0.0; }

/// A ring with a 0.2 mm gap over a cos 2φ bore of 0.2 h*, squeeze from a
/// film 2 % wider before; the base film (above h_m) at the nodes and x-faces.
struct Case {
  Case() : grid(kWidth, 81, kRadius, 36, Gap()) {
    std::vector<double> prof;
    for (double x : grid.x.x_m) prof.push_back(kCrown * (2.0 * x / kWidth) * (2.0 * x / kWidth));
    const auto shape = FourierShape({0.0, 0.0, 0.2 * kHStar}, {});
    const auto at_star = ComposeFilm(grid, prof, kHStar, shape);
    const int nx = grid.nx(), nphi = grid.nphi();
    for (double h : at_star) base_node.push_back(h - kHStar);
    for (int j = 0; j < nphi; ++j)
      for (int i = 0; i + 1 < nx; ++i)
        base_face.push_back(0.5 * (base_node[grid.Index(i, j)] + base_node[grid.Index(i + 1, j)]));
    for (double b : base_node) old.push_back(840.0 * (kHStar + 1.02 * b));
    node.resize(base_node.size());
    face.resize(base_face.size());
  }
  static RingGap Gap() {
    RingGap g;
    g.width_m = 0.2e-3;
    return g;
  }
  /// The input of the film h_m + base (node and face arrays filled).
  Reynolds2DInput At(double h) {
    for (size_t k = 0; k < node.size(); ++k) node[k] = h + base_node[k];
    for (size_t f = 0; f < face.size(); ++f) face[f] = h + base_face[f];
    Reynolds2DInput in;
    in.h_node_m = node;
    in.h_xface_m = face;
    in.entrainment_m_s = 4.0;
    in.sliding_m_s = 8.0;
    in.p_combustion_Pa = 3e5;
    in.p_crankcase_Pa = kPcav;
    in.temperature_K = 380.0;
    in.dt_s = 5e-5;
    in.rho_h_old_kg_m2 = old;
    return in;
  }
  /// Mean over the columns outside the gap of ∫ p dx [N/m].
  double MeanLoad(const Reynolds2DWorkspace& ws) const {
    const auto w = LoadPerLength(grid, ws, 0.0);
    double sum = 0.0;
    int columns = 0;
    for (int j = 0; j < grid.nphi(); ++j)
      if (!grid.gap_column[j]) sum += w[j], ++columns;
    return sum / columns;
  }
  FilmLoadBalance Balance(double applied) const {
    FilmLoadBalance bal;
    bal.s_node_m = base_node;
    bal.s_face_m = base_face;
    bal.applied_N_per_m = applied;
    bal.min_film_m = 1e-8;
    bal.max_film_m = 1e-4;
    bal.load_tolerance = 1e-10;
    bal.asperity = &NoAsperities;
    return bal;
  }
  Grid2D grid;
  std::vector<double> base_node, base_face, old, node, face;
};

Reynolds2DOptions Options() {
  Reynolds2DOptions o;
  o.cavitation_pressure_Pa = kPcav;
  o.linear_solver = LinearSolver2D::kLineBicgstab;
  return o;
}

TEST(Jfo2DWithLoad, FindsTheSeparateSolution) {
  const lubricant::Lubricant oil{lubricant::OilSpec{}};  // Houpert, Dowson–Higginson (seed oil)
  Case c;
  // Reference: SolveJfo2D at h*.
  Reynolds2DWorkspace ref;
  Jfo2DWorkspace jref;
  ASSERT_TRUE(SolveJfo2D(c.grid, oil, Options(), Jfo2DInput{c.At(kHStar), {}}, ref, jref).converged);
  const double applied = c.MeanLoad(ref);
  const std::vector<double> p_ref = ref.p_Pa, theta_ref = jref.theta;
  const std::vector<char> full_ref = jref.full;
  // Warm start at 1.04 h*, then the bordered iteration for the load at h*.
  Reynolds2DWorkspace ws;
  Jfo2DWorkspace jws;
  ASSERT_TRUE(SolveJfo2D(c.grid, oil, Options(), Jfo2DInput{c.At(1.04 * kHStar), {}}, ws, jws).converged);
  const Reynolds2DInput in = c.At(1.04 * kHStar);
  const auto r = SolveJfo2DWithLoad(c.grid, oil, Options(), in, c.node, c.face, 1.04 * kHStar,
                                    c.Balance(applied), ws, jws);
  ASSERT_TRUE(r.applicable);
  ASSERT_TRUE(r.converged) << r.evaluations << " evaluations, residual " << r.relative_residual;
  std::printf("bordered JFO 2D: h_m/h* - 1 = %.2e after %d evaluations, %d cavitated\n", r.h_min_m / kHStar - 1.0,
              r.evaluations, r.reynolds.active_nodes);
  EXPECT_REL_NEAR(r.h_min_m, kHStar, 1e-8);
  EXPECT_REL_NEAR(r.film_N_per_m, applied, 1e-10);
  EXPECT_REL_NEAR(c.MeanLoad(ws), applied, 1e-10);
  EXPECT_GT(r.reynolds.active_nodes, 0);
  EXPECT_LE(r.evaluations, 6);
  const double p_max = *std::max_element(p_ref.begin(), p_ref.end());
  int differing = 0;
  for (size_t k = 0; k < p_ref.size(); ++k) {
    differing += jws.full[k] != full_ref[k];
    EXPECT_TOL_NEAR(ws.p_Pa[k], p_ref[k], 0.0, 1e-6 * p_max) << k;
    EXPECT_TOL_NEAR(jws.theta[k], theta_ref[k], 0.0, 1e-6) << k;
  }
  EXPECT_EQ(differing, 0);
  const Jfo2DInput jin{c.At(r.h_min_m), {}};
  EXPECT_LT(ComputeJfo2DMassBalance(c.grid, jin, ws, jws).relative_error, 1e-6);
  // The film's slope of the last step is the converged sensitivity's, per
  // unit length of the ring's columns.
  int columns = 0;
  for (char gap : c.grid.gap_column) columns += gap ? 0 : 1;
  const double slope = Jfo2DLoadSensitivity(c.grid, jin, ws, jws) / (c.grid.dy_m * columns);
  EXPECT_LT(r.slope_N_per_m2, 0.0);
  EXPECT_REL_NEAR(r.slope_N_per_m2, slope, 1e-3);
}

TEST(Jfo2DWithLoad, GivingUpLeavesTheStartUnchanged) {
  const lubricant::Lubricant oil{lubricant::OilSpec{}};
  Case c;
  Reynolds2DWorkspace ws;
  Jfo2DWorkspace jws;
  ASSERT_TRUE(SolveJfo2D(c.grid, oil, Options(), Jfo2DInput{c.At(1.3 * kHStar), {}}, ws, jws).converged);
  const std::vector<double> p0 = ws.p_Pa, theta0 = jws.theta;
  const std::vector<char> full0 = jws.full;
  Reynolds2DWorkspace ref;
  Jfo2DWorkspace jref;
  ASSERT_TRUE(SolveJfo2D(c.grid, oil, Options(), Jfo2DInput{c.At(kHStar), {}}, ref, jref).converged);
  FilmLoadBalance bal = c.Balance(c.MeanLoad(ref));
  bal.max_iterations = 1;  // one evaluation: never converged
  const Reynolds2DInput in = c.At(1.3 * kHStar);
  const auto r = SolveJfo2DWithLoad(c.grid, oil, Options(), in, c.node, c.face, 1.3 * kHStar, bal, ws, jws);
  ASSERT_TRUE(r.applicable);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(ws.p_Pa, p0);
  EXPECT_EQ(jws.theta, theta0);
  EXPECT_EQ(jws.full, full0);
}

TEST(Jfo2DWithLoad, DeclinesWhatItDoesNotHandle) {
  const lubricant::Lubricant oil{lubricant::OilSpec{}};
  Case c;
  const FilmLoadBalance bal = c.Balance(1000.0);
  // No warm start.
  {
    Reynolds2DWorkspace ws;
    Jfo2DWorkspace jws;
    const Reynolds2DInput in = c.At(kHStar);
    EXPECT_FALSE(SolveJfo2DWithLoad(c.grid, oil, Options(), in, c.node, c.face, kHStar, bal, ws, jws).applicable);
  }
  Reynolds2DWorkspace ws;
  Jfo2DWorkspace jws;
  ASSERT_TRUE(SolveJfo2D(c.grid, oil, Options(), Jfo2DInput{c.At(kHStar), {}}, ws, jws).converged);
  // Shear thinning: the thinning factor depends on h.
  lubricant::OilSpec thin;
  thin.shear_thinning = true;
  {
    const Reynolds2DInput in = c.At(kHStar);
    EXPECT_FALSE(SolveJfo2DWithLoad(c.grid, lubricant::Lubricant(thin), Options(), in, c.node, c.face, kHStar, bal,
                                    ws, jws)
                     .applicable);
  }
  // A flow reversal: the fronts of the last solve are no start.
  {
    Reynolds2DInput in = c.At(kHStar);
    in.entrainment_m_s = -4.0;
    EXPECT_FALSE(SolveJfo2DWithLoad(c.grid, oil, Options(), in, c.node, c.face, kHStar, bal, ws, jws).applicable);
  }
  // Film arrays that are not the input's.
  {
    std::vector<double> other(c.node.size());
    const Reynolds2DInput in = c.At(kHStar);
    EXPECT_THROW(SolveJfo2DWithLoad(c.grid, oil, Options(), in, other, c.face, kHStar, bal, ws, jws), SolverError);
  }
}

}  // namespace
}  // namespace ringsim::reynolds
