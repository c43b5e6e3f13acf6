// Issue 3 part 2: the 2D conjunction over (x, φ) (SPEC §5, seed Eq. 35):
// a uniform film reproduces the 1D solver, a cos(2φ) film redistributes the
// load, the ring gap is applied, symmetry, SOR agreement and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "ringsim/common/input_error.hpp"
#include "ringsim/reynolds/reynolds1d.hpp"
#include "ringsim/reynolds/reynolds2d.hpp"
#include "tolerance.hpp"

namespace ringsim::reynolds {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kWidth = 1.15e-3;   // ring face width b [m]
constexpr double kCrown = 5e-6;      // parabolic crown δ at the edges [m]
constexpr double kRadius = 44e-3;    // bore radius [m]
constexpr double kHm = 1.5e-6;       // minimum film [m]
constexpr double kU = 5.0;           // entrainment speed [m/s]
constexpr double kPc = 5e5, kPl = 1e5, kPcav = 1e5;

lubricant::Lubricant IsoviscousOil() {
  lubricant::OilSpec s;
  s.viscosity_model = lubricant::ViscosityModel::kIsoviscous;
  s.isoviscous_Pa_s = 0.01;
  s.density_model = lubricant::DensityModel::kConstant;
  s.density_kg_m3 = 850.0;
  return lubricant::Lubricant(s);
}

lubricant::Lubricant PiezoviscousOil() { return lubricant::Lubricant(lubricant::OilSpec{}); }

std::vector<double> Profile(const Grid1D& g) {
  std::vector<double> s;
  for (double x : g.x_m) s.push_back(kCrown * (2.0 * x / kWidth) * (2.0 * x / kWidth));
  return s;
}

Reynolds2DInput Input2D(const std::vector<double>& h) {
  Reynolds2DInput in;
  in.h_node_m = h;
  in.entrainment_m_s = kU;
  in.sliding_m_s = 2.0 * kU;
  in.p_combustion_Pa = kPc;
  in.p_crankcase_Pa = kPl;
  in.temperature_K = 373.15;
  return in;
}

Reynolds2DOptions Options2D() {
  Reynolds2DOptions o;
  o.cavitation_pressure_Pa = kPcav;
  return o;
}

/// The 1D solution of one slice with film h_node (faces: node means, as the
/// 2D solver takes them); returns the gauge load [N/m] and fills p.
double Solve1D(const Grid1D& g, const lubricant::Lubricant& oil, const std::vector<double>& h_node,
               std::vector<double>* p) {
  std::vector<double> h_face;
  for (int i = 0; i + 1 < g.nodes(); ++i) h_face.push_back(0.5 * (h_node[i] + h_node[i + 1]));
  Reynolds1DInput in;
  in.h_node_m = h_node;
  in.h_face_m = h_face;
  in.entrainment_m_s = kU;
  in.sliding_m_s = 2.0 * kU;
  in.p_combustion_Pa = kPc;
  in.p_crankcase_Pa = kPl;
  in.temperature_K = 373.15;
  ReynoldsOptions o;
  o.nodes = g.nodes();
  o.cavitation_pressure_Pa = kPcav;
  o.max_iterations = 500;
  Reynolds1DWorkspace ws;
  const auto s = SolveReynolds1D(g, oil, o, in, ws);
  EXPECT_TRUE(s.converged);
  if (p) *p = ws.p_Pa;
  double w = 0.0;
  const int n = g.nodes();
  for (int i = 0; i < n; ++i) w += (i == 0 || i == n - 1 ? 0.5 : 1.0) * (ws.p_Pa[i] - kPcav);
  return w * g.dx_m;
}

void ExpectUniformMatches1D(const lubricant::Lubricant& oil) {
  const Grid2D g(kWidth, 201, kRadius, 36);
  const auto prof = Profile(g.x);
  const auto h = ComposeFilm(g, prof, kHm, {});
  Reynolds2DWorkspace ws;
  const auto s = SolveReynolds2D(g, oil, Options2D(), Input2D(h), ws);
  ASSERT_TRUE(s.converged) << s.iterations << " " << s.residual;
  std::vector<double> slice(h.begin(), h.begin() + g.nx()), p1;
  const double w1 = Solve1D(g.x, oil, slice, &p1);
  const auto w2 = LoadPerLength(g, ws, kPcav);
  const double peak = *std::max_element(p1.begin(), p1.end()) - kPcav;
  double worst_w = 0.0, worst_p = 0.0;
  for (int j = 0; j < g.nphi(); ++j) {
    worst_w = std::max(worst_w, std::abs(w2[j] - w1) / w1);
    for (int i = 0; i < g.nx(); ++i)
      worst_p = std::max(worst_p, std::abs(ws.p_Pa[g.Index(i, j)] - p1[i]) / peak);
  }
  std::printf("[2D vs 1D] W1D = %.6g N/m, max rel. load diff %.2e, max pressure diff / peak %.2e, "
              "iterations %d, cavitated fraction %.3f\n",
              w1, worst_w, worst_p, s.iterations, s.cavitated_fraction());
  EXPECT_LE(worst_w, 1e-3);
  EXPECT_LE(worst_p, 1e-3);
  EXPECT_REL_NEAR(TotalLoad(g, ws, kPcav), w1 * 2.0 * kPi * kRadius, 1e-3);
  EXPECT_GT(s.active_nodes, 0);  // the film cavitates (Swift–Stieber active)
}

TEST(Reynolds2D, UniformFilmReproduces1DIsoviscous) { ExpectUniformMatches1D(IsoviscousOil()); }
TEST(Reynolds2D, UniformFilmReproduces1DPiezoviscous) { ExpectUniformMatches1D(PiezoviscousOil()); }

TEST(Reynolds2D, UniformFilmWithFaceValuesReproduces1D) {
  // The x-face film given explicitly (as the 1D solver takes it).
  const auto oil = IsoviscousOil();
  const Grid2D g(kWidth, 101, kRadius, 12);
  const auto prof = Profile(g.x);
  const auto h = ComposeFilm(g, prof, kHm, {});
  std::vector<double> hf;
  for (int j = 0; j < g.nphi(); ++j)
    for (double x : g.x.x_face_m) hf.push_back(kHm + kCrown * (2.0 * x / kWidth) * (2.0 * x / kWidth));
  auto in = Input2D(h);
  in.h_xface_m = hf;
  Reynolds2DWorkspace ws;
  ASSERT_TRUE(SolveReynolds2D(g, oil, Options2D(), in, ws).converged);
  std::vector<double> node(h.begin(), h.begin() + g.nx());
  std::vector<double> face(hf.begin(), hf.begin() + g.nx() - 1);
  Reynolds1DInput in1;
  in1.h_node_m = node;
  in1.h_face_m = face;
  in1.entrainment_m_s = kU;
  in1.sliding_m_s = 2 * kU;
  in1.p_combustion_Pa = kPc;
  in1.p_crankcase_Pa = kPl;
  in1.temperature_K = 373.15;
  ReynoldsOptions o;
  o.cavitation_pressure_Pa = kPcav;
  Reynolds1DWorkspace ws1;
  ASSERT_TRUE(SolveReynolds1D(g.x, oil, o, in1, ws1).converged);
  for (int i = 0; i < g.nx(); ++i) EXPECT_TOL_NEAR(ws.p_Pa[g.Index(i, 5)], ws1.p_Pa[i], 1e-9, 1e-3);
}

TEST(Reynolds2D, Cos2FilmRedistributesLoadTowardThinnerFilm) {
  const auto oil = IsoviscousOil();
  const Grid2D g(kWidth, 121, kRadius, 72);
  const auto prof = Profile(g.x);
  const double a = 0.3 * kHm;  // order-2 bore distortion Δh = a cos 2φ
  const auto h = ComposeFilm(g, prof, kHm, FourierShape({0.0, 0.0, a}, {}));
  Reynolds2DWorkspace ws;
  const auto s = SolveReynolds2D(g, oil, Options2D(), Input2D(h), ws);
  ASSERT_TRUE(s.converged);
  const auto w = LoadPerLength(g, ws, kPcav);
  std::vector<double> slice(g.nx());
  for (int i = 0; i < g.nx(); ++i) slice[i] = prof[i] + kHm;
  const double w_uniform = Solve1D(g.x, oil, slice, nullptr);
  // Thickest film at φ = 0, π (cos 2φ = 1), thinnest at π/2, 3π/2.
  const int j0 = 0, j90 = g.nphi() / 4, j180 = g.nphi() / 2;
  EXPECT_GT(w[j90], w_uniform);
  EXPECT_LT(w[j0], w_uniform);
  EXPECT_NEAR(w[j0], w[j180], 1e-9 * w_uniform);
  // The maxima are at π/2 and 3π/2 (equal by symmetry), the minima at 0, π.
  EXPECT_NEAR(*std::max_element(w.begin(), w.end()), w[j90], 1e-9 * w_uniform);
  EXPECT_NEAR(*std::min_element(w.begin(), w.end()), w[j0], 1e-9 * w_uniform);
  EXPECT_NEAR(w[j90], w[3 * g.nphi() / 4], 1e-9 * w_uniform);
  double mean = 0.0, slices_mean = 0.0;
  for (double v : w) mean += v / g.nphi();
  for (int j = 0; j < g.nphi(); ++j) {
    for (int i = 0; i < g.nx(); ++i) slice[i] = h[g.Index(i, j)];
    slices_mean += Solve1D(g.x, oil, slice, nullptr) / g.nphi();
  }
  std::printf("[cos2φ] a/h_m = 0.3: W(thin) = %.5g, W(thick) = %.5g, W(uniform h_m) = %.5g, "
              "circumferential mean 2D = %.5g (%+.2f %%), mean of independent slices = %.5g N/m\n",
              w[j90], w[j0], w_uniform, mean, 100.0 * (mean / w_uniform - 1.0), slices_mean);
  // W(h) is convex (W ~ 1/h for a parabolic ring), so the mean over a
  // zero-mean film variation exceeds the load at the mean film (Jensen).
  EXPECT_GT(mean, w_uniform);
  // Circumferential flow (x, φ coupled) moves pressure from the thin to the
  // thick film: the 2D peak-to-trough is below the independent slices'.
  for (int i = 0; i < g.nx(); ++i) slice[i] = h[g.Index(i, j90)];
  const double slice_thin = Solve1D(g.x, oil, slice, nullptr);
  EXPECT_LE(w[j90], slice_thin * (1.0 + 1e-9));
}

TEST(Reynolds2D, RingGapHeldAtGapPressureAndSmoothNextToIt) {
  const auto oil = IsoviscousOil();
  RingGap gap;
  gap.width_m = 0.2e-3;  // seed: 0.1–0.2 mm
  const Grid2D g(kWidth, 81, kRadius, 720, gap);
  int gap_columns = 0;
  for (char c : g.gap_column) gap_columns += c;
  ASSERT_GE(gap_columns, 1);
  const auto prof = Profile(g.x);
  const auto h = ComposeFilm(g, prof, kHm, {});
  Reynolds2DWorkspace ws;
  const auto s = SolveReynolds2D(g, oil, Options2D(), Input2D(h), ws);
  ASSERT_TRUE(s.converged);
  const double p_gap = 0.5 * (kPc + kPl);  // seed Eq. 35
  for (int i = 0; i < g.nx(); ++i) EXPECT_EQ(ws.p_Pa[g.Index(i, 0)], p_gap);
  const auto w = LoadPerLength(g, ws, kPcav);
  std::vector<double> slice(h.begin(), h.begin() + g.nx());
  const double w1 = Solve1D(g.x, oil, slice, nullptr);
  // Far from the gap the film is the 1D one; next to it the load recovers
  // monotonically from the gap column (no overshoot, no oscillation).
  EXPECT_REL_NEAR(w[g.nphi() / 2], w1, 1e-3);
  const int first = gap_columns / 2 + 1;  // first column outside the gap (gap centred on 0)
  ASSERT_FALSE(g.gap_column[first]);
  double prev = w[first - 1];
  for (int j = first; j < first + 20; ++j) {
    EXPECT_GE(w[j], prev - 1e-12 * w1) << j;
    EXPECT_LE(w[j], w1 * (1.0 + 1e-6)) << j;
    prev = w[j];
  }
  // Continuity: the jump from the gap column to its neighbour is a fraction
  // of the gap's whole effect, and each further step is smaller.
  const double total = w1 - w[first - 1];
  EXPECT_LT(w[first] - w[first - 1], 0.9 * total);
  EXPECT_LT(w[first + 1] - w[first], w[first] - w[first - 1]);
  std::printf("[gap] %d gap column(s): W(gap) = %.5g, next columns %.5g %.5g %.5g, far %.5g, 1D %.5g\n",
              gap_columns, w[first - 1], w[first], w[first + 1], w[first + 2], w[g.nphi() / 2], w1);
  // The gap is centred on φ = 0: loads mirror about it.
  for (int j = 1; j < g.nphi() / 2; ++j) EXPECT_NEAR(w[j], w[g.nphi() - j], 1e-9 * w1);
}

TEST(Reynolds2D, GapPressureCanBeGiven) {
  const auto oil = IsoviscousOil();
  RingGap gap;
  gap.width_m = 1e-3;
  gap.centre_rad = kPi;
  gap.pressure_Pa = 2.5e5;
  const Grid2D g(kWidth, 41, kRadius, 90, gap);
  const auto h = ComposeFilm(g, Profile(g.x), kHm, {});
  Reynolds2DWorkspace ws;
  ASSERT_TRUE(SolveReynolds2D(g, oil, Options2D(), Input2D(h), ws).converged);
  for (int j = 0; j < g.nphi(); ++j) {
    if (!g.gap_column[j]) continue;
    for (int i = 0; i < g.nx(); ++i) EXPECT_EQ(ws.p_Pa[g.Index(i, j)], 2.5e5);
  }
  EXPECT_TRUE(g.gap_column[45]);
  EXPECT_FALSE(g.gap_column[0]);
}

TEST(Reynolds2D, SymmetricFilmGivesSymmetricPressure) {
  const auto oil = PiezoviscousOil();
  const Grid2D g(kWidth, 81, kRadius, 64);
  const double a = 0.25 * kHm;
  const auto h = ComposeFilm(g, Profile(g.x), kHm, FourierShape({0.0, a, 0.0, 0.5 * a}, {}));
  Reynolds2DWorkspace ws;
  ASSERT_TRUE(SolveReynolds2D(g, oil, Options2D(), Input2D(h), ws).converged);
  double peak = 0.0, worst = 0.0;
  for (double p : ws.p_Pa) peak = std::max(peak, p - kPcav);
  for (int j = 1; j < g.nphi(); ++j)
    for (int i = 0; i < g.nx(); ++i)
      worst = std::max(worst, std::abs(ws.p_Pa[g.Index(i, j)] - ws.p_Pa[g.Index(i, g.nphi() - j)]));
  EXPECT_LE(worst, 1e-9 * peak);
  // And the piezoviscous, cos φ + cos 3φ film is not trivially uniform.
  const auto w = LoadPerLength(g, ws, kPcav);
  EXPECT_GT(*std::max_element(w.begin(), w.end()), 1.1 * *std::min_element(w.begin(), w.end()));
}

TEST(Reynolds2D, SorBaselineAgreesWithActiveSet) {
  const auto oil = IsoviscousOil();
  const Grid2D g(kWidth, 41, kRadius, 24);
  const auto h = ComposeFilm(g, Profile(g.x), kHm, FourierShape({0.0, 0.0, 0.3 * kHm}, {}));
  Reynolds2DWorkspace a, b;
  ASSERT_TRUE(SolveReynolds2D(g, oil, Options2D(), Input2D(h), a).converged);
  auto o = Options2D();
  o.method = Method2D::kSor;
  o.sor_tolerance = 1e-10;
  const auto s = SolveReynolds2D(g, oil, o, Input2D(h), b);
  ASSERT_TRUE(s.converged) << s.iterations;
  EXPECT_REL_NEAR(TotalLoad(g, b, kPcav), TotalLoad(g, a, kPcav), 1e-4);
}

void ExpectLineBicgstabMatchesDirect(const lubricant::Lubricant& oil, bool tight_tolerance) {
  RingGap gap;
  gap.width_m = 0.2e-3;
  const Grid2D g(kWidth, 101, kRadius, 90, gap);
  const auto h = ComposeFilm(g, Profile(g.x), kHm, FourierShape({0.0, 0.0, 0.3 * kHm, 0.0, 0.1 * kHm}, {}));
  Reynolds2DWorkspace a, b;
  const auto sa = SolveReynolds2D(g, oil, Options2D(), Input2D(h), a);
  auto o = Options2D();
  o.linear_solver = LinearSolver2D::kLineBicgstab;
  if (tight_tolerance) o.tolerance = 1e-12;
  const auto sb = SolveReynolds2D(g, oil, o, Input2D(h), b);
  ASSERT_TRUE(sa.converged && sb.converged);
  EXPECT_GT(sb.krylov_iterations, 0);
  double peak = 0.0, worst = 0.0;
  for (double p : a.p_Pa) peak = std::max(peak, p - kPcav);
  for (int k = 0; k < g.size(); ++k) worst = std::max(worst, std::abs(a.p_Pa[k] - b.p_Pa[k]));
  std::printf("[line BiCGSTAB] steps %d, Krylov iterations %d, max |Δp|/peak vs direct %.2e\n",
              sb.iterations, sb.krylov_iterations, worst / peak);
  EXPECT_LE(worst, 1e-7 * peak);
  EXPECT_EQ(sa.active_nodes, sb.active_nodes);
}

TEST(Reynolds2D, LineBicgstabStepMatchesDirectIsoviscous) { ExpectLineBicgstabMatchesDirect(IsoviscousOil(), false); }
TEST(Reynolds2D, LineBicgstabStepMatchesDirectPiezoviscous) {
  ExpectLineBicgstabMatchesDirect(PiezoviscousOil(), true);
}

TEST(Reynolds2D, UniformSqueezeFilmReproduces1D) {
  // Implicit-Euler squeeze (film closing by 20 nm in 50 µs) on a uniform
  // film: each column is the 1D squeeze solution, for both linear solvers.
  const auto oil = PiezoviscousOil();
  const Grid2D g(kWidth, 121, kRadius, 24);
  const auto prof = Profile(g.x);
  const auto h = ComposeFilm(g, prof, kHm, {});
  const auto h_old = ComposeFilm(g, prof, kHm + 20e-9, {});
  const auto iso = oil.AtTemperature(373.15);
  double rho0, drho;
  iso.Density(kPcav, &rho0, &drho);
  std::vector<double> rho_h_old;
  for (double v : h_old) rho_h_old.push_back(rho0 * v);
  auto in = Input2D(h);
  in.dt_s = 5e-5;
  in.rho_h_old_kg_m2 = rho_h_old;
  std::vector<double> node(h.begin(), h.begin() + g.nx()), face, old1(rho_h_old.begin(), rho_h_old.begin() + g.nx());
  for (int i = 0; i + 1 < g.nx(); ++i) face.push_back(0.5 * (node[i] + node[i + 1]));
  Reynolds1DInput in1;
  in1.h_node_m = node;
  in1.h_face_m = face;
  in1.entrainment_m_s = kU;
  in1.sliding_m_s = 2 * kU;
  in1.p_combustion_Pa = kPc;
  in1.p_crankcase_Pa = kPl;
  in1.temperature_K = 373.15;
  in1.dt_s = in.dt_s;
  in1.rho_h_old_kg_m2 = old1;
  ReynoldsOptions o1;
  o1.cavitation_pressure_Pa = kPcav;
  Reynolds1DWorkspace ws1;
  ASSERT_TRUE(SolveReynolds1D(g.x, oil, o1, in1, ws1).converged);
  double w1 = 0.0;
  for (int i = 0; i < g.nx(); ++i) w1 += (i == 0 || i == g.nx() - 1 ? 0.5 : 1.0) * (ws1.p_Pa[i] - kPcav);
  w1 *= g.x.dx_m;
  std::vector<double> steady;
  Solve1D(g.x, oil, node, &steady);
  for (auto solver : {LinearSolver2D::kDirect, LinearSolver2D::kLineBicgstab}) {
    auto o = Options2D();
    o.linear_solver = solver;
    Reynolds2DWorkspace ws;
    ASSERT_TRUE(SolveReynolds2D(g, oil, o, in, ws).converged);
    const auto w = LoadPerLength(g, ws, kPcav);
    for (int j = 0; j < g.nphi(); ++j) EXPECT_REL_NEAR(w[j], w1, 1e-3);
  }
  double w_steady = 0.0;
  for (int i = 0; i < g.nx(); ++i) w_steady += (i == 0 || i == g.nx() - 1 ? 0.5 : 1.0) * (steady[i] - kPcav);
  EXPECT_GT(w1, w_steady * g.x.dx_m);  // the closing film carries more
  auto bad = in;
  bad.rho_h_old_kg_m2 = std::span<const double>(rho_h_old).first(10);
  Reynolds2DWorkspace ws;
  EXPECT_THROW(SolveReynolds2D(g, oil, Options2D(), bad, ws), InputError);
}

TEST(Reynolds2D, WarmStartConvergesInFewIterations) {
  const auto oil = IsoviscousOil();
  const Grid2D g(kWidth, 101, kRadius, 60);
  const auto prof = Profile(g.x);
  Reynolds2DWorkspace ws;
  const auto h1 = ComposeFilm(g, prof, kHm, FourierShape({0.0, 0.0, 0.2 * kHm}, {}));
  const auto cold = SolveReynolds2D(g, oil, Options2D(), Input2D(h1), ws);
  ASSERT_TRUE(cold.converged);
  const auto h2 = ComposeFilm(g, prof, 1.005 * kHm, FourierShape({0.0, 0.0, 0.2 * kHm}, {}));
  const auto warm = SolveReynolds2D(g, oil, Options2D(), Input2D(h2), ws);
  ASSERT_TRUE(warm.converged);
  EXPECT_LE(warm.iterations, cold.iterations);
}

TEST(Reynolds2D, TableShapeInterpolatesPeriodically) {
  const auto t = TableShape({0.0, kPi / 2, kPi}, {1e-6, 3e-6, 2e-6});
  EXPECT_DOUBLE_EQ(t(kPi / 4), 2e-6);
  EXPECT_DOUBLE_EQ(t(kPi / 2), 3e-6);
  EXPECT_NEAR(t(1.5 * kPi), 1.5e-6, 1e-18);  // wraps from π to 2π ≡ 0
  EXPECT_NEAR(t(-kPi / 2), 1.5e-6, 1e-18);
  const auto f = FourierShape({1e-7, 0.0, 2e-6}, {0.0, 1e-6});
  EXPECT_NEAR(f(0.0), 2.1e-6, 1e-18);
  EXPECT_NEAR(f(kPi / 2), 1e-7 - 2e-6 + 1e-6, 1e-18);
}

TEST(Reynolds2D, BadInputGivesClearErrors) {
  const auto oil = IsoviscousOil();
  EXPECT_THROW(Grid2D(kWidth, 41, kRadius, 3), InputError);
  EXPECT_THROW(Grid2D(kWidth, 2, kRadius, 12), InputError);
  EXPECT_THROW(Grid2D(-1.0, 41, kRadius, 12), InputError);
  EXPECT_THROW(Grid2D(kWidth, 41, 0.0, 12), InputError);
  RingGap wide;
  wide.width_m = 4.0 * kRadius;
  EXPECT_THROW(Grid2D(kWidth, 41, kRadius, 12, wide), InputError);
  RingGap negative;
  negative.width_m = -1e-4;
  EXPECT_THROW(Grid2D(kWidth, 41, kRadius, 12, negative), InputError);
  EXPECT_THROW(TableShape({0.0, 1.0}, {1e-6}), InputError);
  EXPECT_THROW(TableShape({1.0, 0.5}, {1e-6, 1e-6}), InputError);

  const Grid2D g(kWidth, 41, kRadius, 12);
  const auto prof = Profile(g.x);
  EXPECT_THROW(ComposeFilm(g, std::vector<double>(40, 0.0), kHm, {}), InputError);
  try {
    ComposeFilm(g, prof, kHm, FourierShape({0.0, 0.0, 2.0 * kHm}, {}));  // touches zero
    ADD_FAILURE() << "no error for a non-positive film";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "reynolds2d.film");
    EXPECT_NE(std::string(e.what()).find("positive"), std::string::npos) << e.what();
  }
  auto h = ComposeFilm(g, prof, kHm, {});
  Reynolds2DWorkspace ws;
  std::vector<double> short_h(h.begin(), h.end() - 1);
  EXPECT_THROW(SolveReynolds2D(g, oil, Options2D(), Input2D(short_h), ws), InputError);
  std::vector<double> bad_faces(7, kHm);
  auto in = Input2D(h);
  in.h_xface_m = bad_faces;
  EXPECT_THROW(SolveReynolds2D(g, oil, Options2D(), in, ws), InputError);
  h[17] = 0.0;
  EXPECT_THROW(SolveReynolds2D(g, oil, Options2D(), Input2D(h), ws), InputError);
  h[17] = NAN;
  EXPECT_THROW(SolveReynolds2D(g, oil, Options2D(), Input2D(h), ws), InputError);
  h[17] = kHm;
  auto o = Options2D();
  Reynolds2DOptions k = Options2D();
  k.krylov_tolerance = 0.0;
  EXPECT_FALSE(k.IsValid(nullptr));
  o.sor_relaxation = 2.0;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_FALSE(why.empty());
  EXPECT_THROW(SolveReynolds2D(g, oil, o, Input2D(h), ws), InputError);
  EXPECT_TRUE(Options2D().IsValid(nullptr));
}

}  // namespace
}  // namespace ringsim::reynolds
