// ToToml: a Problem back to a complete format-1 problem file (docs/formats.md).
// Every key of the selected models is written, defaults included, so a saved
// design does not change meaning when a default changes in a later version.
// Numbers are written in the shortest form that reads back to the same
// double in file units, so Load → ToToml → Parse reproduces the SI values
// to the last bit or two (one multiplication by the unit factor each way).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "ringsim/io/enum_names.hpp"
#include "ringsim/io/problem_loader.hpp"
#include "toml_section.hpp"

namespace ringsim::io {
namespace {

namespace fs = std::filesystem;
using detail::TomlString;
using detail::Unit;

// The shortest decimal that the loader turns back into exactly `si`
// ("1.7" rather than "1.6999999999999997" for 1.7e-9 1/Pa in 1/GPa), in its
// plainest spelling ("1500", not "1.5e+03"); otherwise 17 digits.
std::string FileNumber(double si, Unit unit) {
  const double file_value = (si - unit.offset) / unit.scale();
  for (int digits = 1; digits <= 17; ++digits) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*g", digits, file_value);
    const double candidate = std::strtod(buf, nullptr);
    if (detail::ToSi(buf, candidate, unit) != si) continue;
    const std::string plain = detail::FormatNumber(candidate);
    return detail::ToSi(plain, candidate, unit) == si ? plain : std::string(buf);
  }
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", file_value);
  return buf;
}

// FileNumber kept a TOML float ("10.0", not the integer "10").
std::string Float(double si, Unit unit) {
  std::string text = FileNumber(si, unit);
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

class Writer {
 public:
  explicit Writer(std::string relative_to) : relative_to_(std::move(relative_to)) {}

  void Section(std::string_view name) { out_ << "\n[" << name << "]\n"; }
  void Comment(std::string_view text) { out_ << "# " << text << "\n"; }
  // A floating-point value converted from SI to the key's file unit.
  void Si(std::string_view key, double si, Unit unit) { out_ << key << " = " << Float(si, unit) << "\n"; }
  // An array of floating-point values, each as Si writes one.
  void SiArray(std::string_view key, const std::vector<double>& si, Unit unit) {
    out_ << key << " = [";
    for (std::size_t i = 0; i < si.size(); ++i) out_ << (i ? ", " : "") << Float(si[i], unit);
    out_ << "]\n";
  }
  void Int(std::string_view key, long long v) { out_ << key << " = " << v << "\n"; }
  void Bool(std::string_view key, bool v) { out_ << key << " = " << (v ? "true" : "false") << "\n"; }
  void Str(std::string_view key, std::string_view v) { out_ << key << " = " << TomlString(v) << "\n"; }
  template <class E>
  void Enum(std::string_view key, E v) {
    Str(key, ToString(v));
  }
  void File(std::string_view key, const std::string& path, const char* what) {
    if (path.empty())
      throw std::invalid_argument(std::string("ToToml: the ") + what +
                                  " has no data file (Problem::data_files is empty); "
                                  "write the data to a CSV file and set its path first");
    std::string written = path;
    if (!relative_to_.empty()) {
      const fs::path rel =
          fs::path(path).lexically_relative(fs::absolute(relative_to_).lexically_normal());
      if (!rel.empty()) written = rel.generic_string();
    }
    Str(key, written);
  }
  std::string str() const { return out_.str(); }

 private:
  std::string relative_to_;
  std::ostringstream out_;
};

}  // namespace

std::string ToToml(const cycle::Problem& p, const std::string& relative_to) {
  using namespace detail;
  Writer w(relative_to);
  w.Comment("ringsim problem file, written by ringsim::io::ToToml (keys: docs/formats.md)");
  w.Int("format", kProblemFormat);
  w.Str("name", p.name);

  w.Section("engine");
  w.Si("bore_mm", p.engine.bore_m, kMilli);
  w.Si("stroke_mm", p.engine.stroke_m, kMilli);
  w.Si("conrod_mm", p.engine.conrod_m, kMilli);
  w.Si("speed_rpm", p.engine.speed_rpm, kSame);

  w.Section("cylinder_pressure");
  const auto& cp = p.cylinder_pressure;
  w.Enum("model", cp.source);
  switch (cp.source) {
    case cycle::CylinderPressureSource::kWiebe:
      w.Si("compression_ratio", cp.wiebe.compression_ratio, kSame);
      w.Si("polytropic_index", cp.wiebe.polytropic_index, kSame);
      w.Si("intake_pressure_bar", cp.wiebe.intake_pressure_Pa, kBar);
      w.Si("exhaust_pressure_bar", cp.wiebe.exhaust_pressure_Pa, kBar);
      w.Si("heat_release_J", cp.wiebe.heat_release_J, kSame);
      w.Si("combustion_start_deg", cp.wiebe.combustion_start_deg, kSame);
      w.Si("combustion_duration_deg", cp.wiebe.combustion_duration_deg, kSame);
      w.Si("wiebe_a", cp.wiebe.wiebe_a, kSame);
      w.Si("wiebe_m", cp.wiebe.wiebe_m, kSame);
      break;
    case cycle::CylinderPressureSource::kTrace:
      w.File("file", p.data_files.cylinder_pressure_trace, "cylinder pressure trace");
      break;
    case cycle::CylinderPressureSource::kConstant:
      w.Si("pressure_bar", cp.constant_Pa, kBar);
      break;
  }

  w.Section("below_ring");
  const auto& br = p.below_ring;
  w.Enum("model", br.model);
  switch (br.model) {
    case engine::BelowRingModel::kFraction:
      w.Si("fraction", br.fraction, kSame);
      w.Si("floor_bar", br.floor_Pa, kBar);
      break;
    case engine::BelowRingModel::kConstant:
      w.Si("pressure_bar", br.constant_Pa, kBar);
      break;
    case engine::BelowRingModel::kTrace:
      w.File("file", p.data_files.below_ring_trace, "below-ring pressure trace");
      break;
  }

  w.Section("ring");
  w.Si("face_width_mm", p.ring.face_width_m, kMilli);
  w.Si("radial_width_mm", p.ring.radial_width_m, kMilli);
  w.Si("youngs_modulus_GPa", p.ring.youngs_modulus_Pa, kGiga);
  w.Si("poisson_ratio", p.ring.poisson_ratio, kSame);
  w.Si("density_kg_m3", p.ring.density_kg_m3, kSame);
  w.Si("tangential_tension_N", p.ring.tangential_tension_N, kSame);
  w.Si("gap_width_mm", p.ring.gap_width_m, kMilli);
  w.Enum("model", p.ring.structure.model);

  w.Section("ring.profile");
  const auto& pr = p.ring.profile;
  w.Enum("type", pr.kind);
  switch (pr.kind) {
    case film::ProfileKind::kParabolic:
      w.Si("crown_height_um", pr.crown_height_m, kMicro);
      w.Si("offset_um", pr.offset_m, kMicro);
      break;
    case film::ProfileKind::kAsymmetric:
      w.Si("crown_height_top_um", pr.crown_height_top_m, kMicro);
      w.Si("crown_height_bottom_um", pr.crown_height_bottom_m, kMicro);
      w.Si("offset_um", pr.offset_m, kMicro);
      break;
    case film::ProfileKind::kTable:
      w.File("file", p.data_files.profile_table, "face profile table");
      break;
    case film::ProfileKind::kBernstein:
      w.SiArray("bernstein_um", pr.bernstein_m, kMicro);
      break;
  }

  w.Section("ring.structure");
  const auto& st = p.ring.structure;
  w.Int("elements", st.elements);
  w.Int("in_plane_modes", st.in_plane_modes);
  w.Int("out_of_plane_modes", st.out_of_plane_modes);
  w.Si("damping_ratio", st.damping_ratio, kSame);
  w.Enum("integrator", st.integrator);
  w.Si("coupling_tolerance_nm", st.coupling_tolerance_m, kNano);
  w.Int("max_coupling_iterations", st.max_coupling_iterations);
  w.Si("coupling_relaxation", st.coupling_relaxation, kSame);
  w.Si("twist_tolerance_urad", st.twist_tolerance_rad, kMicro);
  w.Bool("static_correction", st.static_correction);
  w.Enum("groove", st.groove);
  // 0: the documented defaults, which follow the ring's radial width.
  if (st.flank_contact_width_m > 0.0) w.Si("flank_contact_width_mm", st.flank_contact_width_m, kMilli);
  if (st.flank_stiffness_Pa_per_m > 0.0) w.Si("flank_stiffness_Pa_per_m", st.flank_stiffness_Pa_per_m, kSame);

  w.Section("liner");
  w.Si("temperature_tdc_C", p.liner.temperature_tdc_K, kCelsius);
  w.Si("temperature_bdc_C", p.liner.temperature_bdc_K, kCelsius);
  w.Si("youngs_modulus_GPa", p.contact.liner_modulus_Pa, kGiga);
  w.Si("poisson_ratio", p.contact.liner_poisson, kSame);

  w.Section("contact");
  const auto& c = p.contact;
  w.Enum("model", c.enabled ? ContactModel::kGreenwoodTripp : ContactModel::kNone);
  w.Si("liner_rq_um", c.liner_rq_m, kMicro);
  w.Si("ring_rq_um", c.ring_rq_m, kMicro);
  w.Si("zeta_kappa_sigma", c.zeta_kappa_sigma, kSame);
  w.Si("sigma_over_kappa", c.sigma_over_kappa, kSame);
  w.Enum("functions", c.functions);
  w.Enum("convention", c.convention);
  w.Si("eyring_stress_MPa", c.eyring_stress_Pa, kMega);
  w.Si("boundary_shear_coefficient", c.boundary_shear_coefficient, kSame);

  w.Section("oil");
  const auto& o = p.oil;
  w.Enum("viscosity_model", o.viscosity_model);
  w.Enum("temperature_law", o.temperature_law);
  w.Si("kinematic_viscosity_40C_cSt", o.kinematic_viscosity_40C_m2_s, kMicro);
  w.Si("kinematic_viscosity_100C_cSt", o.kinematic_viscosity_100C_m2_s, kMicro);
  if (o.viscosity_model == lubricant::ViscosityModel::kIsoviscous && o.isoviscous_Pa_s > 0.0)
    w.Si("dynamic_viscosity_mPa_s", o.isoviscous_Pa_s, kMilli);
  if (o.temperature_law == lubricant::TemperatureLaw::kVogel) w.Si("vogel_theta3_K", o.vogel_theta3_K, kSame);
  w.Enum("density_model", o.density_model);
  w.Si("density_kg_m3", o.density_kg_m3, kSame);
  if (o.density_model == lubricant::DensityModel::kDowsonHigginson) {
    w.Si("density_reference_C", o.density_reference_K, kCelsius);
    w.Si("thermal_expansion_per_K", o.thermal_expansion_1_K, kSame);
    w.Si("dowson_higginson_a_per_GPa", o.dh_a_1_Pa, kPerGiga);
    w.Si("dowson_higginson_b_per_GPa", o.dh_b_1_Pa, kPerGiga);
  }
  w.Si("pressure_viscosity_per_GPa", o.pressure_viscosity_1_Pa, kPerGiga);
  w.Bool("shear_thinning", o.shear_thinning);
  w.Si("cross_beta", o.cross_beta_s, kSame);
  w.Si("cross_k", o.cross_k, kSame);
  w.Si("second_newtonian_ratio", o.second_newtonian_ratio, kSame);

  if (!p.bore.round()) {
    w.Section("bore");
    if (!p.bore.orders.empty()) {
      w.SiArray("distortion_orders", std::vector<double>(p.bore.orders.begin(), p.bore.orders.end()), kSame);
      w.SiArray("distortion_cos_um", p.bore.cos_m, kMicro);
      w.SiArray("distortion_sin_um", p.bore.sin_m, kMicro);
    }
    if (!p.bore.table_phi_rad.empty()) w.File("file", p.data_files.bore_table, "bore distortion table");
  }

  w.Section("solver");
  const auto& r = p.reynolds;
  w.Enum("method", r.method);
  w.Enum("cavitation", r.cavitation);
  w.Enum("inlet", r.inlet);
  w.Enum("supply", r.supply);
  w.Si("supply_film_um", r.supply_film_m, kMicro);
  w.Int("nodes", r.nodes);
  w.Enum("conjunction", p.film.dimension);
  if (p.film.dimension == cycle::FilmDimension::k2D) {
    w.Int("phi_nodes", p.film.phi_nodes);
    w.Enum("linear_solver_2d", p.film.linear_solver);
  }
  w.Si("cavitation_pressure_kPa", r.cavitation_pressure_Pa, kKilo);
  w.Si("tolerance", r.tolerance, kSame);
  w.Int("max_iterations", r.max_iterations);
  w.Si("sor_relaxation", r.sor_relaxation, kSame);
  w.Si("sor_tolerance", r.sor_tolerance, kSame);
  w.Int("sor_max_sweeps", r.sor_max_sweeps);
  const auto& cy = p.cycle;
  w.Si("crank_step_deg", cy.crank_step_deg, kSame);
  w.Enum("mode", cy.squeeze ? CycleMode::kTransient : CycleMode::kQuasiStatic);
  w.Si("initial_film_um", cy.initial_film_m, kMicro);
  w.Int("max_cycles", cy.max_cycles);
  w.Si("periodic_tolerance_nm", cy.periodic_tolerance_m, kNano);
  w.Si("load_tolerance", cy.load_tolerance, kSame);
  w.Int("max_balance_iterations", cy.max_balance_iterations);
  return w.str();
}

}  // namespace ringsim::io
