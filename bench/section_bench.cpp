// The cross-section FE at 20 000 elements (issue 7 target: one solve ≤ 1 s):
// model (mesh + assembly) and solve (factorisation, recovery) separately.
#include <benchmark/benchmark.h>

#include "ringsim/section/section.hpp"

namespace {

using namespace ringsim::section;

SectionSpec Spec20k(ElementType type) {
  SectionSpec s;  // seed geometry, Table 7 materials, 50 µm coating
  s.mesh.element = type;
  s.mesh.radial_elements_core = 200;
  s.mesh.radial_elements_coating = 50;
  s.mesh.axial_elements = 80;  // 250 × 80 = 20 000 elements
  s.mesh.grading = 8.0;
  return s;
}

SectionLoads Loads(const SectionSpec& s) {
  SectionLoads l;
  l.top = PressureProfile::Uniform(1.5e6);
  l.inner = PressureProfile::Uniform(1.7e6);
  for (int i = 0; i <= 200; ++i) {
    const double z = s.geometry.axial_width_m * i / 200.0, t = z / s.geometry.axial_width_m;
    l.outer.at_m.push_back(z);
    l.outer.p_Pa.push_back(1e6 + 6e6 * 4.0 * t * (1.0 - t));
  }
  l.supports.push_back({Face::kBottom, SupportType::kHinge});
  return l;
}

void BM_Section20kTotal(benchmark::State& state) {
  const auto type = static_cast<ElementType>(state.range(0));
  const SectionSpec spec = Spec20k(type);
  const SectionLoads loads = Loads(spec);
  for (auto _ : state) {
    const SectionModel model(spec);
    const SectionResult r = SolveSection(model, loads);
    const double von_mises = r.von_mises_max.value;  // a const copy, as cycle_timing.hpp
    benchmark::DoNotOptimize(von_mises);
    state.counters["elements"] = r.summary.elements;
    state.counters["dofs"] = r.summary.free_dofs;
    state.counters["assemble_s"] = r.summary.assemble_s;
    state.counters["solve_s"] = r.summary.solve_s;
    state.counters["recover_s"] = r.summary.recover_s;
  }
}
BENCHMARK(BM_Section20kTotal)
    ->Arg(static_cast<int>(ElementType::kQuad8))
    ->Arg(static_cast<int>(ElementType::kQuad4))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
