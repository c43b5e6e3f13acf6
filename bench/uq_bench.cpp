// Issue 8 (uncertainty studies): samples per second of a 64-sample study on
// 1 and 2 threads (parallel efficiency = rate(2) / (2 · rate(1))), and the
// per-sample cost of what MPI adds: a run's checkpoint line encoded on its
// rank and decoded on rank 0 (the transfer itself is a few kB).
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>

#include "ringsim/inverse/uq.hpp"
#include "ringsim/io/problem_document.hpp"
#include "ringsim/io/uq_checkpoint.hpp"
#include "ringsim/io/uq_section.hpp"

namespace {

// problems/uq_calibrated.toml, with or without the Sobol' design (64 samples).
ringsim::io::ProblemDocument Document(bool sobol_indices) {
  const std::string dir = RINGSIM_PROBLEMS_DIR;
  std::ifstream in(dir + "/uq_calibrated.toml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  if (!sobol_indices) text.replace(text.find("sobol_indices = true"), 20, "sobol_indices = false");
  return ringsim::io::ProblemDocument::FromText(text, "uq_calibrated.toml", dir);
}

void BM_UqStudy64(benchmark::State& state) {
  const auto document = Document(false);
  const auto study = ringsim::io::ReadUqSection(document);
  const auto design = ringsim::inverse::BuildUqDesign(study);
  ringsim::inverse::SweepStudy runs;
  runs.paths = design.paths;
  runs.points = design.runs;
  runs.options.threads = static_cast<int>(state.range(0));
  std::vector<int> todo;
  for (int k = 0; k < static_cast<int>(design.runs.size()); ++k) todo.push_back(k);
  double samples = 0.0;
  for (auto _ : state) {
    const auto out = ringsim::inverse::RunSweep(document, runs, todo);
    benchmark::DoNotOptimize(ringsim::inverse::AnalyseUq(study, design, out).outputs[0].mean);
    samples += static_cast<double>(out.size());
  }
  state.counters["samples_per_s"] = benchmark::Counter(samples, benchmark::Counter::kIsRate);
}
// Process CPU time: its total over the threads shows the pool adds no work
// even when the shared machine gives it no second core.
BENCHMARK(BM_UqStudy64)->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->MeasureProcessCPUTime()->UseRealTime();

// Arg 0: a base sample (its line carries the friction and film traces);
// arg 64: a run of block B (outputs only), as are (k + 1)/(k + 2) of a
// Saltelli design's runs.
void BM_UqGatherPerSample(benchmark::State& state) {
  const auto document = Document(true);
  const auto design = ringsim::inverse::BuildUqDesign(ringsim::io::ReadUqSection(document));
  ringsim::inverse::SweepStudy one;
  one.paths = design.paths;
  one.points = design.runs;
  const int k = static_cast<int>(state.range(0));
  const auto outcome = ringsim::inverse::RunSweep(document, one, {k})[static_cast<std::size_t>(k)];
  const std::string header = ringsim::io::UqCheckpointHeader(design);
  for (auto _ : state) {
    const std::string line = ringsim::io::UqCheckpointLine(design, k, outcome);
    benchmark::DoNotOptimize(ringsim::io::ParseUqCheckpoint(header + line, "bench", design).size());
  }
}
BENCHMARK(BM_UqGatherPerSample)->Arg(0)->Arg(64)->Unit(benchmark::kMicrosecond);

}  // namespace
