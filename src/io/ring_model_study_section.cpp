// [study] section loader (see header; keys in docs/formats.md).
#include "ringsim/io/ring_model_study_section.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <string>

#include "ringsim/common/input_error.hpp"
#include "study_section.hpp"

namespace ringsim::io {
namespace {

using detail::Document;
using detail::Section;

struct Element {
  const toml::node* node;
  std::string name;  ///< "study.key[i]", 0-based as ProblemDocument paths address elements
  int line;
};

// The elements of array `key`: absent → empty (the caller keeps its default);
// present but not an array, or empty, is an error naming the key.
std::vector<Element> ArrayElements(const Section& s, const toml::table* table, std::string_view key,
                                   const char* what) {
  std::vector<Element> out;
  const toml::node* node = table->get(key);
  if (!node) return out;
  const toml::array* array = node->as_array();
  if (!array) s.Fail(key, std::string("expected an array of ") + what + ", got " + s.Written(key));
  if (array->empty()) s.Fail(key, std::string("is empty; list at least one of the ") + what);
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& e = (*array)[i];
    const int line = e.source().begin.line ? static_cast<int>(e.source().begin.line) : s.LineOf(key);
    out.push_back(Element{&e, s.Path(key) + "[" + std::to_string(i) + "]", line});
  }
  return out;
}

}  // namespace

inverse::RingModelStudy ReadRingModelStudySection(const ProblemDocument& document) {
  const std::string& file = document.file_label();
  const toml::table root = detail::ParseRoot(document);
  const Document doc{file, document.text()};
  const Section top(doc, &root, "", 0);
  const Section s = top.Sub("study");
  if (!s.present())
    throw InputError(file, 0, "study", "the problem has no [study] section (docs/formats.md)");
  s.CheckKeys({"models", "speeds_rpm", "threads", "trace_window_deg"});
  const toml::table* table = root.get("study")->as_table();

  inverse::RingModelStudy study;
  s.ReadInt("threads", 0, &study.options.threads);
  if (const auto w = s.Number("trace_window_deg", detail::Range{0.0, 360.0, true, false}))
    study.options.trace_window_deg = *w;

  const auto models = ArrayElements(s, table, "models", "ring models (\"rigid\", \"elastic\")");
  if (!models.empty()) study.models.clear();
  for (const Element& e : models) {
    const std::string written = s.WrittenNode(*e.node);
    const auto* name = e.node->as_string();
    if (!name) throw InputError(file, e.line, e.name, "expected a model name (a string), got " + written);
    const auto model = FromString<ring::RingModel>(name->get());
    if (!model)
      throw InputError(file, e.line, e.name,
                       "unknown model " + written + "; allowed values are " + AllowedNames<ring::RingModel>());
    for (ring::RingModel m : study.models)
      if (m == *model) throw InputError(file, e.line, e.name, written + " is listed twice");
    study.models.push_back(*model);
  }

  const auto speeds = ArrayElements(s, table, "speeds_rpm", "engine speeds [rpm]");
  if (!speeds.empty()) study.speeds_rpm.clear();
  for (const Element& e : speeds) {
    const std::string written = s.WrittenNode(*e.node);
    double v = 0.0;
    if (const auto* i = e.node->as_integer())
      v = static_cast<double>(i->get());
    else if (const auto* f = e.node->as_floating_point())
      v = f->get();
    else
      throw InputError(file, e.line, e.name, "expected a speed in rpm (a number), got " + written);
    if (!(std::isfinite(v) && v > 0.0)) throw InputError(file, e.line, e.name, written + " must be > 0");
    for (double w : study.speeds_rpm)
      if (w == v) throw InputError(file, e.line, e.name, written + " is listed twice");
    study.speeds_rpm.push_back(v);
  }

  std::string why;
  if (!study.IsValid(&why)) throw InputError(file, s.line(), "study", why);

  // Every run must build, so a model the problem cannot run (the elastic
  // ring on the 1D film) fails here, before hours of the other runs.
  for (std::size_t m = 0; m < study.models.size(); ++m)
    for (std::size_t k = 0; k < study.speeds_rpm.size(); ++k) {
      try {
        (void)inverse::StudyRunDocument(document, study.models[m], study.speeds_rpm[k]).Build();
      } catch (const InputError& e) {
        const std::string model(ToString(study.models[m]));
        const std::string run = "the " + model + " run at " + detail::FormatNumber(study.speeds_rpm[k]) +
                                " rpm does not build: ";
        const bool by_model = !models.empty() && e.key().rfind("ring", 0) == 0;
        const bool by_speed = !speeds.empty() && e.key() == "engine.speed_rpm";
        if (by_speed) throw InputError(file, speeds[k].line, speeds[k].name, run + e.what());
        if (by_model) throw InputError(file, models[m].line, models[m].name, run + e.what());
        throw InputError(file, s.line(), "study", run + e.what());
      }
    }
  return study;
}

}  // namespace ringsim::io
