#pragma once
// Outputs of `ringsim study` (docs/formats.md, "Ring-model study outputs"):
// study.json, the seed's Tables 4–6 as CSV and Markdown, and the friction
// traces around firing TDC (seed Figures 6 and 7) as CSV, from which
// tools/plot_study.py draws the figures.
#include <string>
#include <vector>

#include "ringsim/inverse/ring_model_study.hpp"

namespace ringsim::io {

/// The quantities of the seed's Tables 4–6, one table each.
enum class StudyQuantity { kFilm, kFrictionPower, kOilFlow };
inline constexpr StudyQuantity kStudyQuantities[] = {StudyQuantity::kFilm, StudyQuantity::kFrictionPower,
                                                     StudyQuantity::kOilFlow};

struct StudyQuantityInfo {
  int seed_table;        ///< 4, 5, 6
  const char* file;      ///< "table4_film.csv", …
  const char* json_key;  ///< the StrokeFigures key in study.json: "h_min_um", …
  const char* unit;      ///< column-header unit suffix: "um", "W", "g_s"
  const char* title;     ///< "minimum film h_m [µm]", …
};
const StudyQuantityInfo& Info(StudyQuantity q);

/// The figure of stroke `k` of a run for quantity `q`.
double StrokeValue(const inverse::StrokeFigures& f, StudyQuantity q);

/// study.json: problem, models, speeds_rpm, strokes, trace_window_deg,
/// results → model → rpm → stroke → {h_min_um, h_max_um, power_max_W,
/// oil_flow_max_g_s}, differences_pct (both models only) → rpm → stroke →
/// the same keys, runs (per run: model, speed_rpm, termination, message,
/// cycles_to_periodic, cycle_mean_power_W, fmep_Pa, max_balance_residual,
/// coupling iterations, ring_deflection_max_um, film_variation_max_um).
/// No timings, so two runs of one study compare byte for byte. Every run
/// must be ok.
std::string RingModelStudyJson(const std::string& problem_name, const inverse::RingModelStudy& study,
                               const inverse::RingModelStudyResult& result);

/// One of Tables 4–6: header `stroke,<model>_<rpm>rpm_<unit>,…` with, when
/// both models ran, `difference_<rpm>rpm_pct` after each speed's pair; one
/// row per stroke.
std::string StudyTableCsv(const inverse::RingModelStudy& study, const inverse::RingModelStudyResult& result,
                          StudyQuantity q);

/// Tables 4–6 as Markdown (tables.md), laid out like the seed's.
std::string StudyTablesMarkdown(const std::string& problem_name, const inverse::RingModelStudy& study,
                                const inverse::RingModelStudyResult& result);

/// friction_tdc.csv: `model,speed_rpm,crank_deg,friction_N,friction_viscous_N,
/// friction_boundary_N,power_W,h_min_um,asperity_load_N`, the steps within
/// trace_window_deg of 360°, run by run.
std::string StudyTdcTracesCsv(const inverse::RingModelStudy& study, const inverse::RingModelStudyResult& result);

/// Writes the three tables' CSV, tables.md, friction_tdc.csv and, last,
/// study.json into `dir`, each atomically; returns their paths. Every run
/// must be ok (a failed study writes nothing: the caller checks first).
std::vector<std::string> WriteRingModelStudy(const std::string& dir, const std::string& problem_name,
                                             const inverse::RingModelStudy& study,
                                             const inverse::RingModelStudyResult& result);

}  // namespace ringsim::io
