// [optimisation] section loader (see header; keys in docs/formats.md).
#include "ringsim/io/optimisation_section.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <set>

#include "ringsim/common/input_error.hpp"
#include "ringsim/io/design_enum_names.hpp"
#include "study_section.hpp"

namespace ringsim::io {
namespace {

using detail::Document;
using detail::Range;
using detail::Section;

constexpr Range kOpenHalf{0.0, 0.5, true, true};  // (0, 0.5)

using Entry = detail::TableEntry;

inverse::FreeParameter ReadVariable(const Section& v, const ProblemDocument& document) {
  v.CheckKeys({"path", "lower", "upper", "initial", "log_scale"});
  inverse::FreeParameter p;
  p.path = detail::ReadParameterPath(v, document, "design variables");
  detail::ReadBoundsAndStart(v, document, true, &p);
  return p;
}

inverse::OperatingPoint ReadPoint(const Entry& entry,
                                  const ProblemDocument& document, std::size_t index,
                                  const std::set<std::string>& freed) {
  const Section& s = entry.section;
  s.CheckKeys({"name", "weight", "set"});
  inverse::OperatingPoint p;
  p.name = s.String("name").value_or("point" + std::to_string(index + 1));
  if (p.name.empty()) s.Fail("name", "must not be empty");
  p.weight = s.Number("weight", detail::kPositive).value_or(1.0);
  p.set = detail::ReadOverrides(entry, document, freed,
                                "is a design variable; an operating point cannot set it");
  return p;
}

inverse::DesignConstraint ReadConstraint(const Section& c, const std::set<std::string>& points) {
  c.CheckKeys({"quantity", "min", "max", "operating_point"});
  inverse::DesignConstraint out;
  const auto q = c.Enum<inverse::DesignQuantity>("quantity");
  if (!q) c.Fail("quantity", "missing required key; allowed values are " +
                                 AllowedNames<inverse::DesignQuantity>());
  out.quantity = *q;
  const auto lo = c.Number("min"), hi = c.Number("max");
  if (lo && hi) c.Fail("max", "give min or max, not both (one bound per [[optimisation.constraint]])");
  if (!lo && !hi) c.Fail("quantity", "needs a bound: min = … (quantity ≥ min) or max = … (quantity ≤ max)");
  out.bound = lo ? inverse::BoundKind::kMin : inverse::BoundKind::kMax;
  out.limit = lo ? *lo : *hi;
  if (out.quantity == inverse::DesignQuantity::kFilmMin && !(out.limit > 0.0))
    c.Fail(lo ? "min" : "max", c.Written(lo ? "min" : "max") + " must be > 0");
  if (auto p = c.String("operating_point")) {
    if (!points.count(*p)) {
      std::string names;
      for (const auto& n : points) names += (names.empty() ? "\"" : ", \"") + n + "\"";
      c.Fail("operating_point", "\"" + *p + "\" is not an operating point of the study (points: " +
                                    names + ")");
    }
    out.operating_point = *p;
  }
  return out;
}

}  // namespace

inverse::DesignStudy ReadOptimisationSection(const ProblemDocument& document) {
  const std::string& file = document.file_label();
  const toml::table root = detail::ParseRoot(document);
  const Document doc{file, document.text()};
  const Section top(doc, &root, "", 0);
  const Section opt = top.Sub("optimisation");
  if (!opt.present())
    throw InputError(file, 0, "optimisation",
                     "the problem has no [optimisation] section (docs/formats.md)");
  opt.CheckKeys({"algorithm", "local_algorithm", "objective", "max_evaluations", "max_total_evaluations",
                 "max_time_s", "xtol", "ftol_rel", "constraint_tolerance", "starts", "seed", "fd_step",
                 "fd_scheme", "fd_threads", "film_aggregate",
                 "ks_rho", "threads", "variable", "operating_point", "constraint"});
  const toml::table* table = root.get("optimisation")->as_table();

  inverse::DesignStudy study;
  inverse::OptimiserOptions& o = study.options.optimiser;
  for (const char* key : {"algorithm", "local_algorithm"}) {
    if (auto name = opt.String(key)) {
      if (!inverse::IsKnownAlgorithm(*name))
        opt.Fail(key, "unknown NLopt algorithm \"" + *name +
                          "\"; use an NLopt name such as \"LN_COBYLA\", \"LD_SLSQP\", \"LD_MMA\", "
                          "\"GN_ISRES\", \"GN_DIRECT_L\" or \"AUGLAG\"");
      (std::string_view(key) == "algorithm" ? o.algorithm : o.local_algorithm) = *name;
    }
  }
  if (o.local_algorithm.rfind("G", 0) == 0)
    opt.Fail("local_algorithm", opt.Written("local_algorithm") +
                                    " is global; the polish needs a local algorithm (LN_… or LD_…)");
  opt.ReadEnum("objective", &study.options.objective);
  opt.ReadInt("max_evaluations", 1, &o.max_evaluations);
  opt.ReadInt("max_total_evaluations", 0, &o.max_total_evaluations);
  if (auto t = opt.Number("max_time_s", detail::kNonNegative)) o.max_time_s = *t;
  if (auto t = opt.Number("xtol", detail::kNonNegative)) o.xtol = *t;
  if (auto t = opt.Number("ftol_rel", detail::kNonNegative)) o.ftol_rel = *t;
  if (auto t = opt.Number("constraint_tolerance", detail::kNonNegative)) o.constraint_tolerance = *t;
  opt.ReadInt("starts", 1, &o.starts);
  if (auto seed = opt.Integer("seed", 0)) o.seed = static_cast<unsigned long>(*seed);
  if (auto t = opt.Number("fd_step", kOpenHalf)) o.fd_step = *t;
  opt.ReadEnum("fd_scheme", &o.fd_scheme);
  opt.ReadInt("fd_threads", 0, &o.fd_threads);
  opt.ReadEnum("film_aggregate", &study.options.film_aggregate);
  if (auto t = opt.Number("ks_rho", detail::kPositive)) study.options.ks_rho = *t;
  opt.ReadInt("threads", 0, &study.options.threads);

  std::set<std::string> freed;
  for (const Entry& e : detail::ArrayOfTables(doc, opt, table, "variable")) {
    study.variables.push_back(ReadVariable(e.section, document));
    if (!freed.insert(study.variables.back().path).second)
      e.section.Fail("path", "\"" + study.variables.back().path + "\" is a design variable twice");
  }
  if (study.variables.empty())
    opt.Fail("variable", "at least one [[optimisation.variable]] (path, lower, upper) is needed");

  std::set<std::string> names;
  const auto points = detail::ArrayOfTables(doc, opt, table, "operating_point");
  for (std::size_t i = 0; i < points.size(); ++i) {
    study.points.push_back(ReadPoint(points[i], document, i, freed));
    if (!names.insert(study.points.back().name).second)
      points[i].section.Fail("name", "\"" + study.points.back().name + "\" names two operating points");
  }
  if (study.points.empty()) {
    study.points.push_back(inverse::OperatingPoint{"base", 1.0, {}});
    names.insert("base");
  }
  for (const Entry& e : detail::ArrayOfTables(doc, opt, table, "constraint"))
    study.constraints.push_back(ReadConstraint(e.section, names));

  std::string why;
  if (!study.options.IsValid(&why)) throw InputError(file, opt.line(), "optimisation", why);
  return study;
}

}  // namespace ringsim::io
