// Problem files, format 1 (docs/formats.md): TOML → cycle::Problem in SI.
// Defaults come from the default-constructed structs, never repeated here;
// this file only knows key names, file units and the rules each key obeys.
#include "ringsim/io/problem_loader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

#include "ringsim/common/input_error.hpp"
#include "ringsim/io/csv_table.hpp"
#include "ringsim/io/enum_names.hpp"
#include "ring_structure_section.hpp"
#include "toml_section.hpp"

namespace ringsim::io {
namespace {

namespace fs = std::filesystem;
using detail::Document;
using detail::FormatNumber;
using detail::Pretty;
using detail::Range;
using detail::Section;

constexpr double kCycleDeg = 720.0;  // SPEC §1

// Ranges specific to single keys (file units).
constexpr Range kSorRelaxation{0.0, 2.0, true, true};   // (0, 2), seed Eq. 19
constexpr Range kClosedCycleDeg{180.0, 540.0, false, true};  // combustion in the closed cycle

// Physical ranges (file units; docs/formats.md, "allowed"): generous, so
// that any engine from a model engine to a marine two-stroke fits, but
// finite, so that a slip of the exponent (face_width_mm = 1e306) is an
// input error and not a cycle of absurd numbers. Closed [lo, hi] unless noted.
constexpr Range Closed(double lo, double hi) { return Range{lo, hi, false, false}; }
constexpr Range kBoreMm = Closed(10.0, 1000.0);
constexpr Range kStrokeMm = Closed(5.0, 4000.0);
constexpr Range kConrodMm = Closed(5.0, 10000.0);
constexpr Range kSpeedRpm = Closed(1.0, 20000.0);
constexpr Range kCompressionRatio{1.0, 40.0, true, false};  // (1, 40]
constexpr Range kPolytropicIndex{1.0, 1.7, true, false};    // (1, 1.7]
constexpr Range kManifoldBar = Closed(0.05, 10.0);
constexpr Range kHeatReleaseJ = Closed(0.0, 1e7);
constexpr Range kBurnDurationDeg{0.0, 180.0, true, false};  // (0, 180]
constexpr Range kWiebeA{0.0, 20.0, true, false};            // (0, 20]
constexpr Range kWiebeM = Closed(0.0, 10.0);
constexpr Range kGasPressureBar{0.0, 500.0, true, false};   // (0, 500], absolute
constexpr Range kGaugeOrFloorBar = Closed(0.0, 500.0);
constexpr Range kFaceWidthMm = Closed(0.05, 50.0);
constexpr Range kRadialWidthMm = Closed(0.1, 100.0);
constexpr Range kModulusGPa = Closed(0.1, 1000.0);
constexpr Range kSolidDensity = Closed(100.0, 25000.0);
constexpr Range kTensionN = Closed(0.0, 50000.0);
constexpr Range kCrownUm = Closed(0.0, 1000.0);
constexpr Range kBernsteinUm = Closed(-1000.0, 1000.0);
constexpr Range kTemperatureC = Closed(-40.0, 350.0);
constexpr Range kRoughnessUm = Closed(0.0, 20.0);
constexpr Range kRoughnessGroup{0.0, 10.0, true, false};    // (0, 10]
constexpr Range kEyringMPa = Closed(0.0, 1000.0);
constexpr Range kBoundaryShear = Closed(0.0, 5.0);
constexpr Range kNu40cSt = Closed(1.0, 10000.0);
constexpr Range kNu100cSt = Closed(0.5, 1000.0);
constexpr Range kDynamicViscosityMPaS = Closed(0.1, 10000.0);
constexpr Range kOilDensity = Closed(500.0, 2000.0);
constexpr Range kThermalExpansion = Closed(0.0, 0.01);
constexpr Range kDowsonHigginson = Closed(0.0, 10.0);
constexpr Range kPressureViscosity = Closed(0.0, 100.0);
constexpr Range kCrossBeta = Closed(0.0, 1.0);
constexpr Range kCrossK{0.0, 2.0, true, false};             // (0, 2]
constexpr Range kSupplyFilmUm{0.0, 1000.0, true, false};    // (0, 1000]
constexpr Range kCavitationKPa = Closed(0.0, 1000.0);
constexpr Range kSolverTolerance{0.0, 0.1, true, false};    // (0, 0.1]
constexpr Range kCrankStepDeg = Closed(0.01, 90.0);
constexpr Range kPeriodicToleranceNm{0.0, 1e6, true, false};  // (0, 1 mm]
constexpr Range kLoadTolerance{0.0, 0.1, true, false};      // (0, 0.1]
constexpr double kMaxGasPressure_Pa = 500e5;                // as kGasPressureBar, for the traces

// A data file named in the problem: the label used in messages (relative to
// where the user works) and the absolute path stored for ToToml.
struct DataPath {
  std::string label;
  std::string absolute;
};

DataPath Resolve(const std::string& base_dir, const std::string& file) {
  fs::path p(file);
  if (p.is_relative() && !base_dir.empty()) p = fs::path(base_dir) / p;
  DataPath out;
  out.label = p.lexically_normal().string();
  out.absolute = fs::absolute(p).lexically_normal().string();
  return out;
}

std::string Quoted(std::string_view s) {
  std::string out(1, '"');  // built by appending: GCC 12 warns (-Wrestrict) on "lit" + string&&
  out += s;
  out += '"';
  return out;
}

template <class E>
std::string Current(std::string_view key, E value) {
  return std::string(key) + " = " + Quoted(ToString(value));
}

// Crank-angle CSV (SPEC §2): crank_deg plus one absolute pressure column.
CrankTrace ReadPressureTrace(const Section& sec, const std::string& base_dir,
                             std::string* absolute_path) {
  const DataPath path = Resolve(base_dir, sec.RequireString("file"));
  const CsvTable csv = CsvTable::Read(path.label);
  const std::vector<double>& crank = csv.Column("crank_deg");
  CsvTable::SiColumn p = csv.RequireSi(
      {{"pressure_Pa", 1.0}, {"pressure_kPa", 1e3}, {"pressure_bar", 1e5}, {"pressure_MPa", 1e6}});
  const std::vector<double>& written = csv.Column(p.name);
  for (std::size_t i = 0; i < csv.rows(); ++i) {
    if (i > 0 && !(crank[i] > crank[i - 1]))
      throw InputError(csv.file(), csv.line_of_row(i), "crank_deg",
                       FormatNumber(crank[i]) + " does not exceed the previous row's " +
                           FormatNumber(crank[i - 1]) + "; crank angles must be strictly increasing");
    if (!(p.values[i] > 0.0))
      throw InputError(csv.file(), csv.line_of_row(i), p.name,
                       FormatNumber(written[i]) + " must be > 0 (absolute pressure)");
    if (!(p.values[i] <= kMaxGasPressure_Pa))
      throw InputError(csv.file(), csv.line_of_row(i), p.name,
                       FormatNumber(written[i]) + " exceeds 500 bar (the plausible range of cylinder pressures)");
  }
  CrankTrace trace(crank, std::move(p.values));
  std::string why;
  if (!trace.IsValid(&why)) sec.Fail("file", path.label + ": " + why);
  *absolute_path = path.absolute;
  return trace;
}

// Measured face profile (SPEC §3): x across the face and s(x).
void ReadProfileTable(const Section& sec, double face_width_m, const std::string& base_dir,
                      film::ProfileSpec* profile, std::string* absolute_path) {
  const DataPath path = Resolve(base_dir, sec.RequireString("file"));
  const CsvTable csv = CsvTable::Read(path.label);
  CsvTable::SiColumn x = csv.RequireSi({{"x_mm", 1e-3}, {"x_um", 1e-6}, {"x_m", 1.0}});
  CsvTable::SiColumn s = csv.RequireSi({{"s_um", 1e-6}, {"s_nm", 1e-9}, {"s_mm", 1e-3}, {"s_m", 1.0}});
  for (std::size_t i = 0; i < csv.rows(); ++i) {
    if (i > 0 && !(x.values[i] > x.values[i - 1]))
      throw InputError(csv.file(), csv.line_of_row(i), x.name,
                       FormatNumber(csv.Column(x.name)[i]) + " does not exceed the previous row's " +
                           FormatNumber(csv.Column(x.name)[i - 1]) +
                           "; positions must be strictly increasing");
    if (!(s.values[i] >= 0.0))
      throw InputError(csv.file(), csv.line_of_row(i), s.name,
                       FormatNumber(csv.Column(s.name)[i]) +
                           " must be >= 0 (heights are measured from the profile minimum)");
  }
  const double half = 0.5 * face_width_m;
  const double slack = 1e-6 * face_width_m;  // rounding of the table ends (as ProfileSpec::IsValid)
  if (csv.rows() < 2 || x.values.front() > -half + slack || x.values.back() < half - slack)
    sec.Fail("file", path.label + ": the table spans x = " + Pretty(x.values.front() * 1e3) + " .. " +
                         Pretty(x.values.back() * 1e3) + " mm but must cover the face [-" +
                         Pretty(half * 1e3) + ", " + Pretty(half * 1e3) + "] mm");
  // Ends within rounding of ±b/2 are the face edges.
  if (std::abs(x.values.front() + half) <= slack) x.values.front() = -half;
  if (std::abs(x.values.back() - half) <= slack) x.values.back() = half;
  profile->table_x_m = std::move(x.values);
  profile->table_s_m = std::move(s.values);
  *absolute_path = path.absolute;
}

void ReadEngine(const Section& e, engine::EngineGeometry* g) {
  e.CheckKeys({"bore_mm", "stroke_mm", "conrod_mm", "speed_rpm"});
  e.RequireSi("bore_mm", detail::kMilli, kBoreMm, &g->bore_m);
  e.RequireSi("stroke_mm", detail::kMilli, kStrokeMm, &g->stroke_m);
  e.RequireSi("conrod_mm", detail::kMilli, kConrodMm, &g->conrod_m);
  e.RequireSi("speed_rpm", detail::kSame, kSpeedRpm, &g->speed_rpm);
  // √(1 − (r/l)² sin²θ) must stay real: l > r (SPEC §2).
  if (!(g->conrod_m > g->crank_radius_m()))
    e.Fail("conrod_mm", e.Written("conrod_mm") + " must exceed the crank radius " +
                            Pretty(*e.Number("stroke_mm") / 2.0) + " mm (half the stroke)");
}

void ReadCylinderPressure(const Section& c, const std::string& base_dir,
                          cycle::CylinderPressureSpec* cp, std::string* trace_file) {
  static constexpr std::string_view kWiebeKeys[] = {
      "compression_ratio",      "polytropic_index",     "intake_pressure_bar",
      "exhaust_pressure_bar",   "heat_release_J",       "combustion_start_deg",
      "combustion_duration_deg", "wiebe_a",             "wiebe_m"};
  c.CheckKeys({"model", "compression_ratio", "polytropic_index", "intake_pressure_bar",
               "exhaust_pressure_bar", "heat_release_J", "combustion_start_deg",
               "combustion_duration_deg", "wiebe_a", "wiebe_m", "file", "pressure_bar"});
  c.ReadEnum("model", &cp->source);
  using S = cycle::CylinderPressureSource;
  const std::string now = Current("model", cp->source);
  for (auto key : kWiebeKeys) c.OnlyWhen(key, cp->source == S::kWiebe, "model = \"wiebe\"", now);
  c.OnlyWhen("file", cp->source == S::kTrace, "model = \"trace\"", now);
  c.OnlyWhen("pressure_bar", cp->source == S::kConstant, "model = \"constant\"", now);

  engine::WiebeModel& w = cp->wiebe;
  switch (cp->source) {
    case S::kWiebe:
      c.ReadSi("compression_ratio", detail::kSame, kCompressionRatio, &w.compression_ratio);
      c.ReadSi("polytropic_index", detail::kSame, kPolytropicIndex, &w.polytropic_index);
      c.ReadSi("intake_pressure_bar", detail::kBar, kManifoldBar, &w.intake_pressure_Pa);
      c.ReadSi("exhaust_pressure_bar", detail::kBar, kManifoldBar, &w.exhaust_pressure_Pa);
      c.ReadSi("heat_release_J", detail::kSame, kHeatReleaseJ, &w.heat_release_J);
      c.ReadSi("combustion_start_deg", detail::kSame, kClosedCycleDeg, &w.combustion_start_deg);
      c.ReadSi("combustion_duration_deg", detail::kSame, kBurnDurationDeg, &w.combustion_duration_deg);
      c.ReadSi("wiebe_a", detail::kSame, kWiebeA, &w.wiebe_a);
      c.ReadSi("wiebe_m", detail::kSame, kWiebeM, &w.wiebe_m);
      break;
    case S::kTrace:
      cp->trace = ReadPressureTrace(c, base_dir, trace_file);
      break;
    case S::kConstant:
      c.RequireSi("pressure_bar", detail::kBar, kGasPressureBar, &cp->constant_Pa);
      break;
  }
}

void ReadBelowRing(const Section& b, const std::string& base_dir, engine::BelowRingPressure* br,
                   std::string* trace_file) {
  b.CheckKeys({"model", "fraction", "floor_bar", "pressure_bar", "file"});
  b.ReadEnum("model", &br->model);
  using M = engine::BelowRingModel;
  const std::string now = Current("model", br->model);
  b.OnlyWhen("fraction", br->model == M::kFraction, "model = \"fraction\"", now);
  b.OnlyWhen("floor_bar", br->model == M::kFraction, "model = \"fraction\"", now);
  b.OnlyWhen("pressure_bar", br->model == M::kConstant, "model = \"constant\"", now);
  b.OnlyWhen("file", br->model == M::kTrace, "model = \"trace\"", now);
  switch (br->model) {
    case M::kFraction:
      b.ReadSi("fraction", detail::kSame, detail::kUnitInterval, &br->fraction);
      b.ReadSi("floor_bar", detail::kBar, kGaugeOrFloorBar, &br->floor_Pa);
      break;
    case M::kConstant:
      b.RequireSi("pressure_bar", detail::kBar, kGaugeOrFloorBar, &br->constant_Pa);
      break;
    case M::kTrace:
      br->trace = ReadPressureTrace(b, base_dir, trace_file);
      break;
  }
}

void ReadRing(const Section& r, cycle::RingSpec* ring) {
  r.CheckKeys({"face_width_mm", "radial_width_mm", "youngs_modulus_GPa", "poisson_ratio",
               "density_kg_m3", "tangential_tension_N", "gap_width_mm", "model"},
              {"profile", "structure"});
  r.RequireSi("face_width_mm", detail::kMilli, kFaceWidthMm, &ring->face_width_m);
  r.ReadSi("radial_width_mm", detail::kMilli, kRadialWidthMm, &ring->radial_width_m);
  r.ReadSi("youngs_modulus_GPa", detail::kGiga, kModulusGPa, &ring->youngs_modulus_Pa);
  r.ReadSi("poisson_ratio", detail::kSame, detail::kPoisson, &ring->poisson_ratio);
  r.ReadSi("density_kg_m3", detail::kSame, kSolidDensity, &ring->density_kg_m3);
  r.RequireSi("tangential_tension_N", detail::kSame, kTensionN, &ring->tangential_tension_N);
  r.ReadSi("gap_width_mm", detail::kMilli, detail::kNonNegative, &ring->gap_width_m);
}

// [bore] (SPEC §6): distortion orders n with a_n, b_n, and/or a measured
// table of the radius deviation against φ.
void ReadBore(const Section& s, const std::string& base_dir, double bore_m, cycle::BoreSpec* bore,
              std::string* table_file) {
  if (!s.present()) return;
  s.CheckKeys({"distortion_orders", "distortion_cos_um", "distortion_sin_um", "file"});
  if (s.Has("distortion_orders")) {
    std::vector<double> orders;
    s.RequireSiArray("distortion_orders", detail::kSame, 1, &orders);
    for (std::size_t k = 0; k < orders.size(); ++k) {
      const double n = orders[k];
      if (n != std::round(n) || n < 2 || n > 8)
        s.Fail("distortion_orders", "entry " + std::to_string(k) + " = " + Pretty(n) +
                                        " must be a whole number in 2..8 (order 0 is a bore size change, "
                                        "order 1 an offset of the bore axis)");
      for (std::size_t j = 0; j < k; ++j)
        if (orders[j] == n) s.Fail("distortion_orders", "order " + Pretty(n) + " is given twice");
      bore->orders.push_back(static_cast<int>(n));
    }
    // Within 1 % of the bore, as a bore table's deviations: beyond that it is not a distortion.
    const double limit_um = std::round(bore_m * 1e7) / 1e3;  // 1 % of the bore in µm, to 1 nm
    const Range amplitude{-limit_um, limit_um, false, false};
    s.RequireSiArray("distortion_cos_um", detail::kMicro, 1, &bore->cos_m, amplitude);
    if (s.Has("distortion_sin_um"))
      s.RequireSiArray("distortion_sin_um", detail::kMicro, 1, &bore->sin_m, amplitude);
    else bore->sin_m.assign(bore->orders.size(), 0.0);
    for (const char* key : {"distortion_cos_um", "distortion_sin_um"}) {
      const auto& v = std::string_view(key) == "distortion_cos_um" ? bore->cos_m : bore->sin_m;
      if (v.size() != bore->orders.size())
        s.Fail(key, "has " + std::to_string(v.size()) + " values but distortion_orders has " +
                        std::to_string(bore->orders.size()) + " (one amplitude per order)");
    }
  } else {
    for (const char* key : {"distortion_cos_um", "distortion_sin_um"})
      if (s.Has(key)) s.Fail(key, "needs distortion_orders (the order n of each amplitude)");
  }
  if (s.Has("file")) {
    const DataPath path = Resolve(base_dir, s.RequireString("file"));
    const CsvTable csv = CsvTable::Read(path.label);
    CsvTable::SiColumn phi = csv.RequireSi({{"phi_deg", std::numbers::pi / 180.0}, {"phi_rad", 1.0}});
    CsvTable::SiColumn dev = csv.RequireSi({{"deviation_um", 1e-6}, {"deviation_mm", 1e-3}, {"deviation_m", 1.0}});
    for (std::size_t i = 0; i < csv.rows(); ++i) {
      if (!(phi.values[i] >= 0.0 && phi.values[i] < 2.0 * std::numbers::pi * (1.0 - 1e-12)))
        throw InputError(csv.file(), csv.line_of_row(i), phi.name,
                         FormatNumber(csv.Column(phi.name)[i]) + " must be in [0, 360) deg (φ from the gap centre)");
      if (i > 0 && !(phi.values[i] > phi.values[i - 1]))
        throw InputError(csv.file(), csv.line_of_row(i), phi.name,
                         FormatNumber(csv.Column(phi.name)[i]) + " does not exceed the previous row's " +
                             FormatNumber(csv.Column(phi.name)[i - 1]) + "; angles must be strictly increasing");
      if (std::abs(dev.values[i]) > 0.01 * bore_m)
        throw InputError(csv.file(), csv.line_of_row(i), dev.name,
                         FormatNumber(csv.Column(dev.name)[i]) + " exceeds 1 % of the bore: not a distortion");
    }
    if (csv.rows() < 2) s.Fail("file", path.label + ": the table needs at least 2 rows");
    bore->table_phi_rad = std::move(phi.values);
    bore->table_deviation_m = std::move(dev.values);
    *table_file = path.absolute;
  }
}

void ReadProfile(const Section& s, double face_width_m, const std::string& base_dir,
                 film::ProfileSpec* profile, std::string* table_file) {
  s.CheckKeys({"type", "crown_height_um", "offset_um", "crown_height_top_um",
               "crown_height_bottom_um", "file", "bernstein_um"});
  s.ReadEnum("type", &profile->kind);
  using K = film::ProfileKind;
  const std::string now = Current("type", profile->kind);
  s.OnlyWhen("crown_height_um", profile->kind == K::kParabolic, "type = \"parabolic\"", now);
  s.OnlyWhen("offset_um", profile->kind == K::kParabolic || profile->kind == K::kAsymmetric,
             "type = \"parabolic\" or \"asymmetric\"", now);
  s.OnlyWhen("bernstein_um", profile->kind == K::kBernstein, "type = \"bernstein\"", now);
  s.OnlyWhen("crown_height_top_um", profile->kind == K::kAsymmetric, "type = \"asymmetric\"", now);
  s.OnlyWhen("crown_height_bottom_um", profile->kind == K::kAsymmetric, "type = \"asymmetric\"", now);
  s.OnlyWhen("file", profile->kind == K::kTable, "type = \"table\"", now);
  switch (profile->kind) {
    case K::kParabolic:
      s.RequireSi("crown_height_um", detail::kMicro, kCrownUm, &profile->crown_height_m);
      break;
    case K::kAsymmetric:
      s.RequireSi("crown_height_top_um", detail::kMicro, kCrownUm, &profile->crown_height_top_m);
      s.RequireSi("crown_height_bottom_um", detail::kMicro, kCrownUm,
                  &profile->crown_height_bottom_m);
      break;
    case K::kTable:
      ReadProfileTable(s, face_width_m, base_dir, profile, table_file);
      break;
    case K::kBernstein:
      // Any finite coefficients: the profile is shifted to min 0 over the
      // face (FaceProfile), as a table is; a constant added to all of them
      // changes nothing.
      s.RequireSiArray("bernstein_um", detail::kMicro, 2, &profile->bernstein_m, kBernsteinUm);
      break;
  }
  if (s.ReadSi("offset_um", detail::kMicro, detail::kAnyValue, &profile->offset_m) &&
      !(std::abs(profile->offset_m) < 0.5 * face_width_m))
    s.Fail("offset_um", s.Written("offset_um") + " must satisfy |offset_um| < " +
                            Pretty(0.5 * face_width_m * 1e6) +
                            " (half the face width: the profile minimum lies on the face)");
}

void ReadLiner(const Section& l, cycle::LinerSpec* liner, contact::ContactSpec* contact) {
  l.CheckKeys({"temperature_tdc_C", "temperature_bdc_C", "youngs_modulus_GPa", "poisson_ratio"});
  l.ReadSi("temperature_tdc_C", detail::kCelsius, kTemperatureC, &liner->temperature_tdc_K);
  l.ReadSi("temperature_bdc_C", detail::kCelsius, kTemperatureC, &liner->temperature_bdc_K);
  l.ReadSi("youngs_modulus_GPa", detail::kGiga, kModulusGPa, &contact->liner_modulus_Pa);
  l.ReadSi("poisson_ratio", detail::kSame, detail::kPoisson, &contact->liner_poisson);
}

// Ra or Rq of one surface. Gaussian heights: Rq = √(π/2)·Ra, taken as
// 1.25 Ra, the factor of the ContactSpec defaults (SPEC §5, seed Table 2).
void ReadRoughness(const Section& c, std::string_view ra_key, std::string_view rq_key, double* rq_m) {
  if (c.Has(ra_key) && c.Has(rq_key))
    c.Fail(rq_key, "give either " + std::string(ra_key) + " or " + std::string(rq_key) + ", not both");
  // ≥ 0: one surface may be smooth; ContactSpec::IsValid requires the
  // composite roughness to be > 0 when contact is on.
  double ra_m = 0.0;
  if (c.ReadSi(ra_key, detail::kMicro, kRoughnessUm, &ra_m)) *rq_m = 1.25 * ra_m;
  c.ReadSi(rq_key, detail::kMicro, kRoughnessUm, rq_m);
}

void ReadContact(const Section& c, contact::ContactSpec* spec) {
  c.CheckKeys({"model", "liner_ra_um", "liner_rq_um", "ring_ra_um", "ring_rq_um", "zeta_kappa_sigma",
               "sigma_over_kappa", "functions", "convention", "eyring_stress_MPa",
               "boundary_shear_coefficient"});
  ContactModel model = spec->enabled ? ContactModel::kGreenwoodTripp : ContactModel::kNone;
  c.ReadEnum("model", &model);
  spec->enabled = model == ContactModel::kGreenwoodTripp;
  ReadRoughness(c, "liner_ra_um", "liner_rq_um", &spec->liner_rq_m);
  ReadRoughness(c, "ring_ra_um", "ring_rq_um", &spec->ring_rq_m);
  c.ReadSi("zeta_kappa_sigma", detail::kSame, kRoughnessGroup, &spec->zeta_kappa_sigma);
  c.ReadSi("sigma_over_kappa", detail::kSame, kRoughnessGroup, &spec->sigma_over_kappa);
  c.ReadEnum("functions", &spec->functions);
  c.ReadEnum("convention", &spec->convention);
  c.ReadSi("eyring_stress_MPa", detail::kMega, kEyringMPa, &spec->eyring_stress_Pa);
  c.ReadSi("boundary_shear_coefficient", detail::kSame, kBoundaryShear,
           &spec->boundary_shear_coefficient);
}

void ReadOil(const Section& o, const cycle::LinerSpec& liner, lubricant::OilSpec* oil) {
  o.CheckKeys({"viscosity_model", "temperature_law", "kinematic_viscosity_40C_cSt",
               "kinematic_viscosity_100C_cSt", "dynamic_viscosity_mPa_s", "vogel_theta3_K",
               "density_model", "density_kg_m3", "density_reference_C", "thermal_expansion_per_K",
               "dowson_higginson_a_per_GPa", "dowson_higginson_b_per_GPa",
               "pressure_viscosity_per_GPa", "shear_thinning", "cross_beta", "cross_k",
               "second_newtonian_ratio"});
  using lubricant::DensityModel;
  using lubricant::TemperatureLaw;
  using lubricant::ViscosityModel;
  o.ReadEnum("viscosity_model", &oil->viscosity_model);
  o.ReadEnum("temperature_law", &oil->temperature_law);
  o.ReadEnum("density_model", &oil->density_model);
  o.OnlyWhen("dynamic_viscosity_mPa_s", oil->viscosity_model == ViscosityModel::kIsoviscous,
             "viscosity_model = \"isoviscous\"", Current("viscosity_model", oil->viscosity_model));
  o.OnlyWhen("vogel_theta3_K", oil->temperature_law == TemperatureLaw::kVogel,
             "temperature_law = \"vogel\"", Current("temperature_law", oil->temperature_law));
  const bool dh = oil->density_model == DensityModel::kDowsonHigginson;
  const std::string density_now = Current("density_model", oil->density_model);
  for (auto key : {"density_reference_C", "thermal_expansion_per_K", "dowson_higginson_a_per_GPa",
                   "dowson_higginson_b_per_GPa"})
    o.OnlyWhen(key, dh, "density_model = \"dowson_higginson\"", density_now);

  o.RequireSi("kinematic_viscosity_40C_cSt", detail::kMicro, kNu40cSt,
              &oil->kinematic_viscosity_40C_m2_s);
  o.RequireSi("kinematic_viscosity_100C_cSt", detail::kMicro, kNu100cSt,
              &oil->kinematic_viscosity_100C_m2_s);
  if (!(oil->kinematic_viscosity_100C_m2_s < oil->kinematic_viscosity_40C_m2_s))
    o.Fail("kinematic_viscosity_100C_cSt",
           o.Written("kinematic_viscosity_100C_cSt") + " must be below kinematic_viscosity_40C_cSt = " +
               o.Written("kinematic_viscosity_40C_cSt") + " (viscosity falls with temperature)");
  o.ReadSi("dynamic_viscosity_mPa_s", detail::kMilli, kDynamicViscosityMPaS, &oil->isoviscous_Pa_s);
  if (o.ReadSi("vogel_theta3_K", detail::kSame, detail::kNonNegative, &oil->vogel_theta3_K)) {
    const double t_min = std::min({liner.temperature_tdc_K, liner.temperature_bdc_K, 313.15});
    if (!(oil->vogel_theta3_K < t_min))
      o.Fail("vogel_theta3_K", o.Written("vogel_theta3_K") + " must be below " + Pretty(t_min) +
                                   " K (40 °C and the liner temperatures): Vogel diverges at θ3");
  }
  o.ReadSi("density_kg_m3", detail::kSame, kOilDensity, &oil->density_kg_m3);
  o.ReadSi("density_reference_C", detail::kCelsius, kTemperatureC, &oil->density_reference_K);
  o.ReadSi("thermal_expansion_per_K", detail::kSame, kThermalExpansion, &oil->thermal_expansion_1_K);
  o.ReadSi("dowson_higginson_a_per_GPa", detail::kPerGiga, kDowsonHigginson, &oil->dh_a_1_Pa);
  o.ReadSi("dowson_higginson_b_per_GPa", detail::kPerGiga, kDowsonHigginson, &oil->dh_b_1_Pa);
  o.ReadSi("pressure_viscosity_per_GPa", detail::kPerGiga, kPressureViscosity,
           &oil->pressure_viscosity_1_Pa);
  o.ReadBool("shear_thinning", &oil->shear_thinning);
  o.ReadSi("cross_beta", detail::kSame, kCrossBeta, &oil->cross_beta_s);
  o.ReadSi("cross_k", detail::kSame, kCrossK, &oil->cross_k);
  o.ReadSi("second_newtonian_ratio", detail::kSame, detail::kUnitInterval, &oil->second_newtonian_ratio);
}

void ReadSolver(const Section& s, reynolds::ReynoldsOptions* r, cycle::CycleOptions* c,
                cycle::FilmModelSpec* film) {
  s.CheckKeys({"method", "cavitation", "inlet", "supply", "supply_film_um", "nodes", "conjunction", "phi_nodes",
               "linear_solver_2d", "cavitation_pressure_kPa", "tolerance", "max_iterations",
               "sor_relaxation", "sor_tolerance", "sor_max_sweeps", "crank_step_deg", "mode",
               "initial_film_um", "max_cycles", "periodic_tolerance_nm", "load_tolerance",
               "max_balance_iterations"});
  s.ReadEnum("method", &r->method);
  s.ReadEnum("cavitation", &r->cavitation);
  if (r->cavitation == reynolds::Cavitation::kJfo && r->method != reynolds::Method::kLcp)
    s.Fail(s.Has("cavitation") ? "cavitation" : "method",
           "cavitation = \"jfo\" needs method = \"lcp\" (the SOR baseline solves Swift-Stieber only)");
  s.ReadEnum("inlet", &r->inlet);
  s.ReadSi("supply_film_um", detail::kMicro, kSupplyFilmUm, &r->supply_film_m);
  s.ReadEnum("supply", &r->supply);
  if (r->supply == reynolds::Supply::kLiner && r->inlet != reynolds::Inlet::kStarved)
    s.Fail("supply", "supply = \"liner\" needs inlet = \"starved\" (a flooded inlet has no supply film)");
  if (r->inlet == reynolds::Inlet::kStarved && r->cavitation != reynolds::Cavitation::kJfo)
    s.Fail("inlet", "inlet = \"starved\" needs cavitation = \"jfo\" (a starved inlet is a mass balance)");
  s.ReadInt("nodes", 5, 100000, &r->nodes);
  s.ReadEnum("conjunction", &film->dimension);
  const bool two_d = film->dimension == cycle::FilmDimension::k2D;
  s.OnlyWhen("phi_nodes", two_d, "conjunction = \"2d\"", "conjunction = \"1d\"");
  s.OnlyWhen("linear_solver_2d", two_d, "conjunction = \"2d\"", "conjunction = \"1d\"");
  s.ReadInt("phi_nodes", 8, 10000, &film->phi_nodes);
  s.ReadEnum("linear_solver_2d", &film->linear_solver);
  s.ReadSi("cavitation_pressure_kPa", detail::kKilo, kCavitationKPa, &r->cavitation_pressure_Pa);
  s.ReadSi("tolerance", detail::kSame, kSolverTolerance, &r->tolerance);
  s.ReadInt("max_iterations", 1, 1000000, &r->max_iterations);
  s.ReadSi("sor_relaxation", detail::kSame, kSorRelaxation, &r->sor_relaxation);
  s.ReadSi("sor_tolerance", detail::kSame, kSolverTolerance, &r->sor_tolerance);
  s.ReadInt("sor_max_sweeps", 1, 100000000, &r->sor_max_sweeps);

  if (s.ReadSi("crank_step_deg", detail::kSame, kCrankStepDeg, &c->crank_step_deg)) {
    const double steps = kCycleDeg / c->crank_step_deg;
    if (c->crank_step_deg > kCycleDeg || std::abs(steps - std::round(steps)) > 1e-9 * steps)
      s.Fail("crank_step_deg", s.Written("crank_step_deg") + " must divide 720 (720/" +
                                   s.Written("crank_step_deg") + " = " + Pretty(steps) +
                                   " is not a whole number of steps)");
  }
  CycleMode mode = c->squeeze ? CycleMode::kTransient : CycleMode::kQuasiStatic;
  s.ReadEnum("mode", &mode);
  c->squeeze = mode == CycleMode::kTransient;
  if (s.ReadSi("initial_film_um", detail::kMicro, detail::kPositive, &c->initial_film_m) &&
      !(c->initial_film_m >= c->min_film_m && c->initial_film_m <= c->max_film_m))
    s.Fail("initial_film_um", s.Written("initial_film_um") + " must be in [" +
                                  Pretty(c->min_film_m * 1e6) + ", " +
                                  Pretty(c->max_film_m * 1e6) + "] (the film search range)");
  s.ReadInt("max_cycles", 1, 1000, &c->max_cycles);
  s.ReadSi("periodic_tolerance_nm", detail::kNano, kPeriodicToleranceNm, &c->periodic_tolerance_m);
  s.ReadSi("load_tolerance", detail::kSame, kLoadTolerance, &c->load_tolerance);
  s.ReadInt("max_balance_iterations", 1, 10000, &c->max_balance_iterations);
}

}  // namespace

cycle::Problem ParseProblem(std::string_view toml_text, const std::string& file_label,
                            const std::string& base_dir) {
  const toml::table root = detail::ParseToml(toml_text, file_label);

  const Document doc{file_label, toml_text};
  const Section top(doc, &root, "", 0);

  // The format decides the schema, so it is checked before anything else.
  const auto format = top.Integer("format", std::numeric_limits<std::int64_t>::min());
  if (!format)
    top.Fail("format", "missing required key; this version reads format = " +
                           std::to_string(kProblemFormat));
  if (*format != kProblemFormat)
    top.Fail("format", top.Written("format") + " is not supported; this version reads format = " +
                           std::to_string(kProblemFormat));
  // [calibration] and [optimisation] describe studies of the problem, and
  // [sweep] a parameter sweep, [section] the ring cross-section FE, [study] the rigid-vs-elastic
  // study; their own loaders read them
  // (io/calibration_section.cpp, io/section_loader.cpp, …).
  top.CheckKeys({"format", "name"}, {"engine", "cylinder_pressure", "below_ring", "ring", "liner",
                                     "contact", "oil", "bore", "solver", "calibration", "optimisation", "section", "sweep",
                                     "uq", "study"});

  cycle::Problem p;
  p.source_file = file_label;
  p.name = top.String("name").value_or(fs::path(file_label).stem().string());
  // The contact model takes the ring material from [ring] (docs/formats.md).
  ReadEngine(top.Sub("engine"), &p.engine);
  ReadCylinderPressure(top.Sub("cylinder_pressure"), base_dir, &p.cylinder_pressure,
                       &p.data_files.cylinder_pressure_trace);
  ReadBelowRing(top.Sub("below_ring"), base_dir, &p.below_ring, &p.data_files.below_ring_trace);
  const Section ring = top.Sub("ring");
  ReadRing(ring, &p.ring);
  ReadProfile(ring.Sub("profile"), p.ring.face_width_m, base_dir, &p.ring.profile,
              &p.data_files.profile_table);
  detail::ReadRingStructure(ring, p.ring.radial_width_m, &p.ring.structure);
  ReadLiner(top.Sub("liner"), &p.liner, &p.contact);
  p.contact.ring_modulus_Pa = p.ring.youngs_modulus_Pa;
  p.contact.ring_poisson = p.ring.poisson_ratio;
  ReadContact(top.Sub("contact"), &p.contact);
  ReadOil(top.Sub("oil"), p.liner, &p.oil);
  ReadBore(top.Sub("bore"), base_dir, p.engine.bore_m, &p.bore, &p.data_files.bore_table);
  ReadSolver(top.Sub("solver"), &p.reynolds, &p.cycle, &p.film);
  if (!p.cycle.squeeze && !p.contact.enabled) top.Sub("solver").Fail("mode", cycle::kQuasiStaticNeedsContact);
  if (p.ring.structure.model == ring::RingModel::kElastic) {
    // SPEC §6: the elastic ring's Δ(φ) needs the film around the circumference.
    if (p.film.dimension != cycle::FilmDimension::k2D)
      ring.Fail("model", "model = \"elastic\" needs [solver] conjunction = \"2d\" (the 1D film has no "
                         "circumference for the ring to bend along)");
  }

  // Safety net: the modules' own rules (a rule the loader lacks shows here).
  std::string why;
  if (!p.IsValid(&why)) throw InputError(file_label, 0, "", why);
  return p;
}

cycle::Problem LoadProblem(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path, 0, "", "is a folder, not a problem file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open problem file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, "", "error while reading problem file");
  return ParseProblem(text.str(), path, fs::path(path).parent_path().string());
}

}  // namespace ringsim::io
