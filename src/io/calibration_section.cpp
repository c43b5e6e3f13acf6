// [calibration] section loader (see header; keys in docs/formats.md).
#include "ringsim/io/calibration_section.hpp"

#include <filesystem>
#include <set>

#include "ringsim/common/input_error.hpp"
#include "ringsim/io/design_enum_names.hpp"
#include "ringsim/io/measurement.hpp"
#include "study_section.hpp"

namespace ringsim::io {
namespace {

namespace fs = std::filesystem;
using detail::Range;
using detail::Section;
using detail::TableEntry;

constexpr Range kOpenUnit{0.0, 1.0, true, true};
constexpr Range kDifferenceStep{0.0, 0.1, true, true};
constexpr Range kPhaseLimit{0.0, 90.0, true, false};

std::string Resolve(const ProblemDocument& doc, const std::string& file) {
  fs::path p(file);
  if (p.is_relative() && !doc.base_dir().empty()) p = fs::path(doc.base_dir()) / p;
  return p.lexically_normal().string();
}

inverse::FreeParameter ReadParameter(const Section& s, const ProblemDocument& document) {
  s.CheckKeys({"path", "initial", "lower", "upper", "log_scale", "prior_mean", "prior_sigma"});
  inverse::FreeParameter p;
  p.path = detail::ReadParameterPath(s, document, "calibrated");
  detail::ReadBoundsAndStart(s, document, false, &p);
  const auto mean = s.Number("prior_mean");
  const auto sigma = s.Number("prior_sigma", detail::kPositive);
  if (mean.has_value() != sigma.has_value())
    s.Fail(mean ? "prior_mean" : "prior_sigma",
           "a Gaussian prior needs both prior_mean and prior_sigma");
  if (mean) p.prior = inverse::GaussianPrior{*mean, *sigma};
  return p;
}

inverse::CalibrationTrace ReadTrace(const TableEntry& entry, const ProblemDocument& document,
                                    const inverse::ParameterSet& parameters, std::size_t index,
                                    const std::set<std::string>& freed) {
  const Section& s = entry.section;
  s.CheckKeys({"name", "file", "problem", "set", "sigma_N", "fit_phase", "phase_limit_deg", "fit_offset"});
  const std::string name = s.String("name").value_or("trace" + std::to_string(index + 1));
  if (name.empty()) s.Fail("name", "must not be empty");
  // The operating point: the calibration's own problem, or another file.
  ProblemDocument point = document;
  if (auto other = s.String("problem")) point = ProblemDocument::Load(Resolve(document, *other));
  for (const auto& [path, literal] :
       detail::ReadOverrides(entry, point, freed, "is a calibrated parameter; a trace cannot set it"))
    point.SetLiteral(path, literal);
  // The freed parameters must mean the same in this operating point.
  try {
    (void)parameters.Apply(point, parameters.initial_values()).Build();
  } catch (const InputError& e) {
    s.Fail(s.Has("problem") ? "problem" : "name",
           "the calibrated parameters do not apply to this operating point: " + std::string(e.what()));
  }
  inverse::CalibrationTrace t{name, point, LoadFrictionTrace(Resolve(document, s.RequireString("file")))};
  if (auto v = s.Number("sigma_N", detail::kPositive)) t.sigma_N = *v;
  s.ReadBool("fit_phase", &t.fit_phase);
  if (auto v = s.Number("phase_limit_deg", kPhaseLimit)) t.phase_limit_deg = *v;
  s.ReadBool("fit_offset", &t.fit_offset);
  return t;
}

}  // namespace

CalibrationSetup ReadCalibrationSection(const ProblemDocument& document) {
  const std::string& file = document.file_label();
  const toml::table root = detail::ParseRoot(document);
  const detail::Document doc{file, document.text()};
  const Section top(doc, &root, "", 0);
  const Section cal = top.Sub("calibration");
  if (!cal.present())
    throw InputError(file, 0, "calibration", "the problem has no [calibration] section (docs/formats.md)");
  cal.CheckKeys({"trust_region", "loss", "loss_scale", "max_iterations", "function_tolerance", "gradient_tolerance",
                 "parameter_tolerance", "difference_step", "threads", "inner_load_tolerance",
                 "identifiability_threshold", "max_relative_std_error", "correlation_warning",
                 "parameter", "trace"});
  const toml::table* table = root.get("calibration")->as_table();

  inverse::CalibrationOptions o;
  cal.ReadEnum("trust_region", &o.trust_region);
  cal.ReadEnum("loss", &o.loss);
  if (auto v = cal.Number("loss_scale", detail::kPositive)) o.loss_scale = *v;
  cal.ReadInt("max_iterations", 1, &o.max_iterations);
  if (auto v = cal.Number("function_tolerance", kOpenUnit)) o.function_tolerance = *v;
  if (auto v = cal.Number("gradient_tolerance", kOpenUnit)) o.gradient_tolerance = *v;
  if (auto v = cal.Number("parameter_tolerance", kOpenUnit)) o.parameter_tolerance = *v;
  if (auto v = cal.Number("difference_step", kDifferenceStep)) o.difference_step = *v;
  cal.ReadInt("threads", 0, &o.threads);
  if (auto v = cal.Number("inner_load_tolerance", Range{0.0, 1e-3, true, true})) o.inner_load_tolerance = *v;
  if (auto v = cal.Number("identifiability_threshold", kOpenUnit)) o.identifiability_threshold = *v;
  if (auto v = cal.Number("max_relative_std_error", detail::kPositive)) o.max_relative_std_error = *v;
  if (auto v = cal.Number("correlation_warning", kOpenUnit)) o.correlation_warning = *v;

  std::vector<inverse::FreeParameter> free;
  std::set<std::string> freed;
  for (const TableEntry& e : detail::ArrayOfTables(doc, cal, table, "parameter")) {
    free.push_back(ReadParameter(e.section, document));
    if (!freed.insert(free.back().path).second)
      e.section.Fail("path", "\"" + free.back().path + "\" is freed twice");
  }
  if (free.empty())
    cal.Fail("parameter", "at least one [[calibration.parameter]] (path, and optionally initial, "
                          "lower, upper, log_scale, prior_mean, prior_sigma) is needed");

  CalibrationSetup setup{inverse::ParameterSet(std::move(free), document), {}, o};
  std::set<std::string> names;
  const auto traces = detail::ArrayOfTables(doc, cal, table, "trace");
  for (std::size_t i = 0; i < traces.size(); ++i) {
    setup.traces.push_back(ReadTrace(traces[i], document, setup.parameters, i, freed));
    if (!names.insert(setup.traces.back().name).second)
      traces[i].section.Fail("name", "\"" + setup.traces.back().name + "\" names two traces");
  }
  if (setup.traces.empty())
    cal.Fail("trace", "at least one [[calibration.trace]] (file = a measured friction trace) is needed");
  std::string why;
  if (!o.IsValid(&why)) throw InputError(file, cal.line(), "calibration", why);
  return setup;
}

}  // namespace ringsim::io
