#pragma once
// Outputs of `ringsim uq` (docs/formats.md, "UQ outputs"):
//  - uq.json: samples, runs, failed, sampler, seed, inputs, outputs → name →
//    count, mean, std, p05, p50, p95; sobol → output → input → first, total,
//    first_ci, total_ci, rows (with sobol_indices);
//  - samples.csv: one row per run, the sweep.csv layout (io/sweep_csv.hpp);
//  - bands.csv: crank_deg and P5/P50/P95 of the friction and film traces;
//  - convergence.csv: the statistics of the first n base samples.
#include <string>
#include <vector>

#include "ringsim/inverse/uq.hpp"

namespace ringsim::io {

std::string UqJson(const inverse::UqStudy& study, const inverse::UqDesign& design, const inverse::UqResult& result);
std::string UqSamplesCsv(const inverse::UqDesign& design, const std::vector<inverse::SweepOutcome>& outcomes);
std::string UqBandsCsv(const inverse::UqResult& result);
std::string UqConvergenceCsv(const inverse::UqResult& result);
/// Renders every file, then writes each atomically into `dir`.
void WriteUqOutputs(const std::string& dir, const inverse::UqStudy& study, const inverse::UqDesign& design,
                    const std::vector<inverse::SweepOutcome>& outcomes, const inverse::UqResult& result);

}  // namespace ringsim::io
