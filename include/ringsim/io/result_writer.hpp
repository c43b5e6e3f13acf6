#pragma once
// Writers of simulation results: cycle.csv (one row per crank angle, units in
// the headers) and summary.json (per-stroke table, cycle integrals, run
// summary). Column and key names are documented in docs/formats.md.
#include <string>

#include "ringsim/cycle/cycle_result.hpp"
#include "ringsim/cycle/problem.hpp"

namespace ringsim::io {

std::string CycleCsv(const cycle::CycleResult& result);
/// The summary as a JSON document (snake_case keys, unit suffixes).
std::string SummaryJson(const cycle::Problem& problem, const cycle::CycleResult& result);
/// 2D film around the circumference, one row per (crank angle, column):
/// crank_deg, phi_deg, in_gap, h_min_um, film_load_N_per_mm. Empty (no
/// header) for a 1D result.
std::string CircumferentialCsv(const cycle::CycleResult& result);
/// Writes DIR/cycle.csv and DIR/summary.json atomically (and DIR/film_phi.csv
/// for a 2D film).
void WriteCycleOutputs(const std::string& dir, const cycle::Problem& problem,
                       const cycle::CycleResult& result);

}  // namespace ringsim::io
