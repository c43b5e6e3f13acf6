// [sweep] section loader (see header; keys in docs/formats.md).
#include "ringsim/io/sweep_section.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>

#include "ringsim/common/input_error.hpp"
#include "study_section.hpp"

namespace ringsim::io {
namespace {

using detail::Document;
using detail::Section;
using Entry = detail::TableEntry;

// A grid is built in memory before the first run: beyond this many points a
// typo (count = 1e9) would exhaust memory instead of reporting the mistake.
constexpr std::int64_t kMaxSweepPoints = 1'000'000;

// One axis: explicit values, or lower/upper/count spaced linearly or in log.
std::vector<double> ReadAxisValues(const Entry& entry) {
  const Section& s = entry.section;
  const bool listed = s.Has("values");
  if (listed && (s.Has("lower") || s.Has("upper") || s.Has("count") || s.Has("log_scale")))
    s.Fail("values", "give values = […] or lower, upper, count (and log_scale), not both");
  if (listed) {
    const toml::array* array = entry.table->get("values")->as_array();
    if (!array || array->empty()) s.Fail("values", "expected a non-empty array of numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < array->size(); ++i) {
      const auto v = (*array)[i].value<double>();
      if (!v || !std::isfinite(*v))
        s.Fail("values", "element " + std::to_string(i) + " is not a finite number");
      out.push_back(*v);
    }
    return out;
  }
  if (!s.Has("lower") && !s.Has("upper"))
    s.Fail("path", "needs values = […] or lower, upper and count");
  const double lower = s.RequireNumber("lower");
  const double upper = s.RequireNumber("upper");
  if (!(lower < upper))
    s.Fail("lower", s.Written("lower") + " must be below upper = " + detail::FormatNumber(upper));
  const auto count = s.Integer("count", 1);
  if (!count) s.Fail("count", "missing required key (the number of values, ≥ 1)");
  if (*count > kMaxSweepPoints)
    s.Fail("count", s.Written("count") + " must be <= " + std::to_string(kMaxSweepPoints) +
                        " (the most points a sweep runs)");
  bool log_scale = false;
  s.ReadBool("log_scale", &log_scale);
  if (log_scale && !(lower > 0.0)) s.Fail("log_scale", "needs lower > 0, but lower = " + s.Written("lower"));
  return log_scale ? inverse::Logspace(lower, upper, static_cast<int>(*count))
                   : inverse::Linspace(lower, upper, static_cast<int>(*count));
}

// A listed point's values by path; paths it leaves out keep the problem's value.
std::vector<std::pair<std::string, double>> ReadPoint(const Entry& entry, const ProblemDocument& document) {
  const Section& s = entry.section;
  s.CheckKeys({"set"});
  if (!s.Has("set")) s.Fail("set", "missing required key: set = { \"path\" = value, … }");
  const Section set = s.Sub("set");
  std::vector<std::pair<std::string, double>> out;
  // ReadOverrides checks that the point builds, so a typo fails here, not mid-sweep.
  for (const auto& [path, literal] : detail::ReadOverrides(entry, document, {}, "")) {
    try {
      (void)document.Number(path);
    } catch (const InputError& e) {
      set.Fail(path, e.reason());
    }
    if (document.IsInteger(path)) set.Fail(path, "is an integer key; only real-valued keys can be swept");
    out.emplace_back(path, *set.Number(path));
  }
  return out;
}

}  // namespace

inverse::SweepStudy ReadSweepSection(const ProblemDocument& document) {
  const std::string& file = document.file_label();
  const toml::table root = detail::ParseRoot(document);
  const Document doc{file, document.text()};
  const Section top(doc, &root, "", 0);
  const Section sweep = top.Sub("sweep");
  if (!sweep.present())
    throw InputError(file, 0, "sweep", "the problem has no [sweep] section (docs/formats.md)");
  sweep.CheckKeys({"threads", "axis", "point"});
  const toml::table* table = root.get("sweep")->as_table();

  inverse::SweepStudy study;
  sweep.ReadInt("threads", 0, &study.options.threads);
  const auto axes = detail::ArrayOfTables(doc, sweep, table, "axis");
  const auto points = detail::ArrayOfTables(doc, sweep, table, "point");
  if (!axes.empty() && !points.empty())
    sweep.Fail("point", "give [[sweep.axis]] (a grid) or [[sweep.point]] (a list), not both");
  if (axes.empty() && points.empty())
    sweep.Fail("axis", "needs [[sweep.axis]] blocks (a grid) or [[sweep.point]] blocks (a list)");

  if (!axes.empty()) {
    std::vector<std::vector<double>> values;
    for (const Entry& e : axes) {
      e.section.CheckKeys({"path", "values", "lower", "upper", "count", "log_scale"});
      const std::string path = detail::ReadParameterPath(e.section, document, "swept");
      if (std::find(study.paths.begin(), study.paths.end(), path) != study.paths.end())
        e.section.Fail("path", "\"" + path + "\" is an axis twice");
      study.paths.push_back(path);
      values.push_back(ReadAxisValues(e));
    }
    double grid_points = 1.0;  // a double: the product of the counts may overflow an integer
    std::string product;
    for (const auto& axis : values) {
      grid_points *= static_cast<double>(axis.size());
      product += (product.empty() ? "" : " × ") + std::to_string(axis.size());
    }
    if (grid_points > static_cast<double>(kMaxSweepPoints))
      sweep.Fail("axis", "the grid has " + product + " points; at most " + std::to_string(kMaxSweepPoints) +
                             " (the most points a sweep runs)");
    study.points = inverse::FullFactorial(values);
  } else {
    std::vector<std::vector<std::pair<std::string, double>>> listed;
    for (const Entry& e : points) {
      listed.push_back(ReadPoint(e, document));
      for (const auto& [path, v] : listed.back())
        if (std::find(study.paths.begin(), study.paths.end(), path) == study.paths.end())
          study.paths.push_back(path);
    }
    // Columns are the union of the points' paths; a point that leaves one
    // out runs at the problem's own value, written so each row is complete.
    for (const auto& p : listed) {
      std::vector<double> row;
      for (const auto& path : study.paths) {
        const auto it = std::find_if(p.begin(), p.end(), [&](const auto& kv) { return kv.first == path; });
        row.push_back(it != p.end() ? it->second : document.Number(path));
      }
      study.points.push_back(std::move(row));
    }
  }
  std::string why;
  if (!study.options.IsValid(&why)) throw InputError(file, sweep.line(), "sweep", why);
  return study;
}

}  // namespace ringsim::io
