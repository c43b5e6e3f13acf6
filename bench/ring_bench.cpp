// The ring structure (issue 4): assembly + modal analysis of the split ring
// at 72/144/288 elements, and the per-crank-step work of the elastic ring at
// a 180-column film grid with 24 modes (projection, one Newmark step,
// reconstruction).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "ringsim/ring/elastic_ring.hpp"
#include "ringsim/ring/modes.hpp"

namespace {

using namespace ringsim::ring;

constexpr double kBore_m = 0.08904;
constexpr double kGap_m = 0.15e-3;

SectionProperties Seed() { return RectangularRingSection(1.2e-3, 3.2e-3, kBore_m, 205e9, 0.27, 7850.0); }

void BM_RingAssembleAndModes(benchmark::State& state) {
  const int elements = static_cast<int>(state.range(0));
  const RingGeometry g = SplitRingGeometry(0.15e-3, kBore_m, elements);
  for (auto _ : state) {
    const RingFeModel model = AssembleRing(Seed(), g);
    const RingModes modes = ComputeModes(model);
    benchmark::DoNotOptimize(modes.in_plane.omega2.data());
  }
  state.counters["dofs_per_family"] = 4.0 * (elements + 1);
}
BENCHMARK(BM_RingAssembleAndModes)->Arg(72)->Arg(144)->Arg(288)->Unit(benchmark::kMillisecond);

void BM_RingAssembleOnly(benchmark::State& state) {
  const RingGeometry g = SplitRingGeometry(0.15e-3, kBore_m, static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const RingFeModel model = AssembleRing(Seed(), g);
    benchmark::DoNotOptimize(model.in_plane_stiffness.data());
  }
}
BENCHMARK(BM_RingAssembleOnly)->Arg(72)->Arg(288)->Unit(benchmark::kMicrosecond);

// One crank step of the coupling loop at 0.5° and 1500 rpm: project the four
// loads at 180 columns, one Newmark step of 24 modes, reconstruct w, v, u, β.
void BM_RingCrankStep(benchmark::State& state) {
  const int columns = 180;
  std::vector<double> phi(columns);
  for (int k = 0; k < columns; ++k) phi[k] = (k + 0.5) * 2.0 * M_PI / columns;
  RingStructureSpec spec;
  spec.in_plane_modes = 12;
  spec.out_of_plane_modes = 12;
  const ElasticRing ring(Seed(), spec, kGap_m, kBore_m, {}, phi, 0.5 / (6.0 * 1500.0));
  RingWorkspace ws = ring.MakeWorkspace();
  Eigen::VectorXd q_r(columns), q_t(columns), q_a(columns), m_t(columns);
  for (int k = 0; k < columns; ++k) {
    q_r(k) = 50.0 * std::cos(2.0 * phi[k]);
    q_t(k) = 0.0;
    q_a(k) = 3.0 * std::sin(phi[k]);
    m_t(k) = 1e-3;
  }
  ring.Start(q_r, q_t, q_a, m_t, &ws);
  for (auto _ : state) {
    ring.TrialStep(q_r, q_t, q_a, m_t, &ws);
    ws.Commit();
    benchmark::DoNotOptimize(ws.w.data());
  }
  state.counters["modes"] = ring.basis().size();
}
BENCHMARK(BM_RingCrankStep)->Unit(benchmark::kMicrosecond);

// The Newmark step alone (24 modes).
void BM_RingNewmarkStep(benchmark::State& state) {
  Eigen::VectorXd omega = Eigen::VectorXd::LinSpaced(24, 500.0, 60000.0);
  ModalIntegrator nm(omega, 0.02, RingIntegrator::kNewmark);
  nm.SetTimeStep(5.6e-5);
  ModalState a, b;
  a.Resize(24);
  b.Resize(24);
  const Eigen::VectorXd Q = Eigen::VectorXd::Ones(24);
  for (auto _ : state) {
    nm.Step(a, Q, &b);
    std::swap(a, b);
    benchmark::DoNotOptimize(a.q.data());
  }
}
BENCHMARK(BM_RingNewmarkStep)->Unit(benchmark::kNanosecond);

}  // namespace
