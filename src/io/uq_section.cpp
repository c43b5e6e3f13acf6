// [uq] section loader (see header; keys in docs/formats.md).
#include "ringsim/io/uq_section.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>

#include "ringsim/common/input_error.hpp"
#include "ringsim/io/calibration_reader.hpp"
#include "ringsim/io/design_enum_names.hpp"
#include "study_section.hpp"

namespace ringsim::io {
namespace {

using detail::Section;

// The keys of each distribution; any other parameter key is an error, so a
// `std` on a uniform input (a likely slip) is not silently ignored.
inverse::Distribution ReadDistribution(const Section& s) {
  inverse::Distribution d;
  if (!s.Has("distribution")) s.Fail("distribution", "missing required key (" + AllowedNames<inverse::DistributionKind>() + ")");
  s.ReadEnum("distribution", &d.kind);
  auto only = [&](std::initializer_list<std::string_view> used) {
    for (const char* key : {"mean", "std", "lower", "mode", "upper"})
      if (s.Has(key) && std::find(used.begin(), used.end(), key) == used.end())
        s.Fail(key, "is not a parameter of a " + s.Written("distribution") + " distribution");
  };
  switch (d.kind) {
    case inverse::DistributionKind::kNormal:
    case inverse::DistributionKind::kLognormal:
      only({"mean", "std"});
      d.a = s.RequireNumber("mean");
      d.b = s.RequireNumber("std", detail::kPositive);
      if (d.kind == inverse::DistributionKind::kLognormal && !(d.a > 0.0))
        s.Fail("mean", s.Written("mean") + " must be > 0 (the mean of a lognormal quantity)");
      break;
    case inverse::DistributionKind::kUniform:
      only({"lower", "upper"});
      d.a = s.RequireNumber("lower");
      d.b = s.RequireNumber("upper");
      if (!(d.a < d.b)) s.Fail("lower", s.Written("lower") + " must be below upper = " + s.Written("upper"));
      break;
    case inverse::DistributionKind::kTriangular:
      only({"lower", "mode", "upper"});
      d.a = s.RequireNumber("lower");
      d.b = s.RequireNumber("mode");
      d.c = s.RequireNumber("upper");
      if (!(d.a < d.c)) s.Fail("lower", s.Written("lower") + " must be below upper = " + s.Written("upper"));
      if (!(d.a <= d.b && d.b <= d.c))
        s.Fail("mode", s.Written("mode") + " must be in [lower, upper] = [" + s.Written("lower") + ", " +
                           s.Written("upper") + "]");
      break;
  }
  std::string why;
  if (!d.IsValid(&why)) s.Fail("distribution", why);
  return d;
}

void ReadCalibration(const Section& uq, const ProblemDocument& document, inverse::UqStudy* study) {
  const auto file = uq.String("from_calibration");
  if (!file) return;
  std::filesystem::path p(*file);
  if (p.is_relative() && !document.base_dir().empty()) p = std::filesystem::path(document.base_dir()) / p;
  try {
    study->calibrated = ReadCalibrationNormal(p.string());
  } catch (const InputError& e) {
    uq.Fail("from_calibration", e.what());
  }
  for (const auto& path : study->calibrated.paths) {
    try {
      (void)document.Number(path);
    } catch (const InputError& e) {
      uq.Fail("from_calibration", "its parameter \"" + path + "\" " + e.reason());
    }
  }
}

}  // namespace

inverse::UqStudy ReadUqSection(const ProblemDocument& document) {
  const std::string& file = document.file_label();
  const toml::table root = detail::ParseRoot(document);
  const detail::Document doc{file, document.text()};
  const Section top(doc, &root, "", 0);
  const Section uq = top.Sub("uq");
  if (!uq.present()) throw InputError(file, 0, "uq", "the problem has no [uq] section (docs/formats.md)");
  uq.CheckKeys({"sampler", "seed", "samples", "sobol_indices", "bootstrap", "confidence", "threads",
                "from_calibration", "input"});
  inverse::UqStudy study;
  inverse::UqOptions& o = study.options;
  uq.ReadEnum("sampler", &o.sampler);
  if (const auto seed = uq.Integer("seed", 0)) o.seed = static_cast<unsigned long>(*seed);
  uq.ReadInt("samples", 2, &o.samples);
  uq.ReadBool("sobol_indices", &o.sobol_indices);
  uq.ReadInt("bootstrap", 10, &o.bootstrap);
  if (const auto c = uq.Number("confidence", detail::Range{0.0, 1.0, true, true})) o.confidence = *c;
  uq.ReadInt("threads", 0, &o.threads);
  ReadCalibration(uq, document, &study);

  const auto entries = detail::ArrayOfTables(doc, uq, root.get("uq")->as_table(), "input");
  for (const auto& e : entries) {
    e.section.CheckKeys({"path", "distribution", "mean", "std", "lower", "mode", "upper"});
    inverse::UqInput in;
    in.path = detail::ReadParameterPath(e.section, document, "sampled");
    const auto paths = study.paths();
    if (std::find(paths.begin(), paths.end(), in.path) != paths.end())
      e.section.Fail("path", "\"" + in.path + "\" is sampled twice" +
                                 (std::find(study.calibrated.paths.begin(), study.calibrated.paths.end(), in.path) !=
                                          study.calibrated.paths.end()
                                      ? " (it is a parameter of from_calibration)"
                                      : ""));
    in.distribution = ReadDistribution(e.section);
    study.inputs.push_back(in);
  }
  if (study.dimension() == 0)
    uq.Fail("input", "needs [[uq.input]] blocks or from_calibration = \"…/calibration.json\"");
  std::string why;
  if (!o.IsValid(&why)) throw InputError(file, uq.line(), "uq", why);

  // The problem at the inputs' means must build: a distribution centred
  // outside a rule of the model is a mistake in the file, not a failed sample.
  std::vector<inverse::FreeParameter> freed;
  std::vector<double> means;
  for (std::size_t i = 0; i < study.calibrated.paths.size(); ++i) {
    freed.push_back({});
    freed.back().path = study.calibrated.paths[i];
    means.push_back(study.calibrated.mean(static_cast<Eigen::Index>(i)));
  }
  for (const auto& in : study.inputs) {
    freed.push_back({});
    freed.back().path = in.path;
    means.push_back(in.distribution.Mean());
  }
  try {
    (void)inverse::ParameterSet(freed, document).Apply(document, means).Build();
  } catch (const InputError& e) {
    throw InputError(file, uq.line(), "uq", "the problem does not build with every input at its mean: " + e.key() +
                                               ": " + e.reason());
  }
  return study;
}

}  // namespace ringsim::io
