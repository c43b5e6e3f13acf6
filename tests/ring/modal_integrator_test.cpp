// Newmark average acceleration on the ring's modes: energy conservation,
// second-order accuracy against the exact forced response, damping, and
// the quasi-static option.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ring_test_util.hpp"
#include "ringsim/ring/modal_basis.hpp"
#include "ringsim/ring/modal_integrator.hpp"
#include "tolerance.hpp"

namespace ringsim::ring {
namespace {

using testing::kBore_m;
using testing::SeedSection;

Eigen::VectorXd SplitRingOmegas(int in_plane, int out_of_plane) {
  const RingModes m = ComputeModes(AssembleRing(SeedSection(), SplitRingGeometry(0.15e-3, kBore_m, 48)));
  return ModalBasis(m, in_plane, out_of_plane, {0.0, M_PI}).omega_rad_s();
}

TEST(Newmark, ConservesModalEnergyOverACycleWithoutDampingOrLoad) {
  // 24 split-ring modes (92 Hz … 40 kHz), one engine cycle at 1500 rpm in
  // 0.5° steps (1440 steps of 55.6 µs: the top modes take ~2 steps a period).
  const Eigen::VectorXd omega = SplitRingOmegas(12, 12);
  ModalIntegrator nm(omega, 0.0, RingIntegrator::kNewmark);
  const double rpm = 1500.0, step_deg = 0.5;
  nm.SetTimeStep(step_deg / (6.0 * rpm));
  ModalState a, b;
  a.Resize(nm.size());
  b.Resize(nm.size());
  for (int j = 0; j < nm.size(); ++j) {
    a.q(j) = 1e-6 * std::cos(0.7 * j);
    a.qd(j) = 1e-6 * omega(j) * std::sin(1.3 * j);
  }
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nm.size());
  nm.Start(zero, &a);
  const double e0 = nm.Energy(a);
  double worst = 0.0;
  for (int n = 0; n < 1440; ++n) {
    nm.Step(a, zero, &b);
    std::swap(a, b);
    worst = std::max(worst, std::abs(nm.Energy(a) / e0 - 1.0));
  }
  std::printf("Newmark, 24 modes, 1440 steps: max |E/E0 - 1| = %.2e\n", worst);
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(e0, 0.0);
}

TEST(Newmark, SecondOrderAgainstTheExactForcedResponse) {
  // ζ̈ + 2ξωζ̇ + ω²ζ = F sin Ωt from rest: compare ζ(T) with the closed form.
  const double w = 2 * M_PI * 200.0, xi = 0.05, F = 3.0, W = 2 * M_PI * 130.0, T = 0.02;
  auto exact = [&](double t) {
    // Particular solution + homogeneous part matching ζ(0) = ζ̇(0) = 0.
    const double d = (w * w - W * W) * (w * w - W * W) + 4 * xi * xi * w * w * W * W;
    const double A = F * (w * w - W * W) / d, B = -F * 2 * xi * w * W / d;  // ζ_p = A sin + B cos
    const double wd = w * std::sqrt(1 - xi * xi);
    const double C = -B, D = (-A * W + xi * w * C) / wd;  // ζ_h = e^{−ξωt}(C cos + D sin)
    return A * std::sin(W * t) + B * std::cos(W * t) + std::exp(-xi * w * t) * (C * std::cos(wd * t) + D * std::sin(wd * t));
  };
  double previous = 0.0;
  for (int steps : {400, 800, 1600}) {
    ModalIntegrator nm(Eigen::VectorXd::Constant(1, w), xi, RingIntegrator::kNewmark);
    nm.SetTimeStep(T / steps);
    ModalState a, b;
    a.Resize(1);
    b.Resize(1);
    nm.Start(Eigen::VectorXd::Zero(1), &a);
    for (int n = 1; n <= steps; ++n) {
      nm.Step(a, Eigen::VectorXd::Constant(1, F * std::sin(W * n * T / steps)), &b);
      std::swap(a, b);
    }
    const double err = std::abs(a.q(0) - exact(T));
    if (previous > 0.0) {
      std::printf("Newmark forced response, %d steps: error %.3e, order %.2f\n", steps, err, std::log2(previous / err));
      EXPECT_NEAR(std::log2(previous / err), 2.0, 0.15);
    }
    previous = err;
  }
}

TEST(Newmark, DampingDecaysTheEnergy) {
  ModalIntegrator nm(Eigen::VectorXd::Constant(1, 2 * M_PI * 100.0), 0.02, RingIntegrator::kNewmark);
  nm.SetTimeStep(1e-4);
  ModalState a, b;
  a.Resize(1);
  b.Resize(1);
  a.q(0) = 1.0;
  nm.Start(Eigen::VectorXd::Zero(1), &a);
  const double e0 = nm.Energy(a);
  for (int n = 0; n < 1000; ++n) {  // 10 periods: E ∝ e^{−2ξωt}
    nm.Step(a, Eigen::VectorXd::Zero(1), &b);
    std::swap(a, b);
  }
  EXPECT_REL_NEAR(nm.Energy(a) / e0, std::exp(-2 * 0.02 * 2 * M_PI * 100.0 * 0.1), 2e-2);
}

TEST(QuasiStatic, IsTheStaticModalSolutionAndIgnoresRigidModes) {
  Eigen::VectorXd omega(3);
  omega << 0.0, 500.0, 2000.0;
  ModalIntegrator qs(omega, 0.02, RingIntegrator::kQuasiStatic);
  qs.SetTimeStep(1e-4);
  ModalState a, b;
  a.Resize(3);
  b.Resize(3);
  const Eigen::Vector3d Q(1.0, 2.0, 3.0);
  qs.Step(a, Q, &b);
  EXPECT_EQ(b.q(0), 0.0);
  EXPECT_DOUBLE_EQ(b.q(1), 2.0 / (500.0 * 500.0));
  EXPECT_DOUBLE_EQ(b.q(2), 3.0 / (2000.0 * 2000.0));
  EXPECT_DOUBLE_EQ(qs.compliance()(1), 1.0 / (500.0 * 500.0));
  // Newmark's step compliance tends to the static one for ωΔt → ∞.
  ModalIntegrator nm(omega, 0.0, RingIntegrator::kNewmark);
  nm.SetTimeStep(10.0);
  EXPECT_REL_NEAR(nm.compliance()(2), 1.0 / (2000.0 * 2000.0), 1e-6);
}

}  // namespace
}  // namespace ringsim::ring
