// ParameterSet: problem-file keys freed for the inverse tools (see header).
#include "ringsim/inverse/parameter_set.hpp"

#include <cmath>
#include <set>

#include "ringsim/common/input_error.hpp"
#include "ringsim/common/validation.hpp"

namespace ringsim::inverse {
using validation::FormatNumber;
}

namespace ringsim::inverse {

bool FreeParameter::IsValid(std::string* why) const {
  auto fail = [&](const std::string& reason) {
    if (why) *why = (path.empty() ? std::string("parameter") : path) + ": " + reason;
    return false;
  };
  if (path.empty()) return fail("the path (problem-file key) is empty");
  if (std::isnan(lower) || std::isnan(upper) || !(lower < upper))
    return fail("lower = " + FormatNumber(lower) + " must be below upper = " + FormatNumber(upper));
  if (!std::isnan(initial) && !(initial >= lower && initial <= upper))
    return fail("initial = " + FormatNumber(initial) + " is outside the bounds [" +
                FormatNumber(lower) + ", " + FormatNumber(upper) + "]");
  if (log_scale && lower < 0.0)
    return fail("log_scale needs positive values, but lower = " + FormatNumber(lower));
  if (log_scale && !std::isnan(initial) && !(initial > 0.0))
    return fail("log_scale needs positive values, but initial = " + FormatNumber(initial));
  if (prior && !(prior->sigma > 0.0 && std::isfinite(prior->sigma)))
    return fail("prior sigma = " + FormatNumber(prior->sigma) + " must be > 0 and finite");
  if (prior && !std::isfinite(prior->mean))
    return fail("prior mean = " + FormatNumber(prior->mean) + " must be finite");
  return true;
}

ParameterSet::ParameterSet(std::vector<FreeParameter> parameters,
                           const io::ProblemDocument& reference)
    : parameters_(std::move(parameters)) {
  const std::string& file = reference.file_label();
  std::set<std::string> seen;
  for (FreeParameter& p : parameters_) {
    std::string why;
    if (!p.IsValid(&why)) throw InputError(file, 0, p.path, why.substr(p.path.size() + 2));
    if (!seen.insert(p.path).second)
      throw InputError(file, 0, p.path, "is freed twice; each key can be freed once");
    const double current = reference.Number(p.path);  // throws for an unknown key
    if (reference.IsInteger(p.path))
      throw InputError(file, 0, p.path,
                       "is an integer key; only real-valued keys can be freed");
    if (std::isnan(p.initial)) p.initial = current;
    if (!(p.initial >= p.lower && p.initial <= p.upper))
      throw InputError(file, 0, p.path,
                       "the problem's value " + FormatNumber(p.initial) + " is outside the bounds [" +
                           FormatNumber(p.lower) + ", " + FormatNumber(p.upper) + "]; give an initial value");
    if (p.log_scale && !(p.initial > 0.0))
      throw InputError(file, 0, p.path,
                       "log_scale needs a positive value, but it starts at " + FormatNumber(p.initial));
  }
}

std::vector<std::string> ParameterSet::names() const {
  std::vector<std::string> out;
  for (const auto& p : parameters_) out.push_back(p.path);
  return out;
}

std::vector<double> ParameterSet::initial_values() const {
  std::vector<double> out;
  for (const auto& p : parameters_) out.push_back(p.initial);
  return out;
}

double ParameterSet::ToInternal(std::size_t i, double value) const {
  return parameters_[i].log_scale ? std::log(value) : value;
}

double ParameterSet::FromInternal(std::size_t i, double internal) const {
  return parameters_[i].log_scale ? std::exp(internal) : internal;
}

double ParameterSet::ValuePerInternal(std::size_t i, double internal) const {
  return parameters_[i].log_scale ? std::exp(internal) : 1.0;
}

std::vector<double> ParameterSet::ToInternal(const std::vector<double>& values) const {
  std::vector<double> out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) out[i] = ToInternal(i, values[i]);
  return out;
}

std::vector<double> ParameterSet::FromInternal(const std::vector<double>& internal) const {
  std::vector<double> out(internal.size());
  for (std::size_t i = 0; i < internal.size(); ++i) out[i] = FromInternal(i, internal[i]);
  return out;
}

double ParameterSet::InternalLower(std::size_t i) const {
  const FreeParameter& p = parameters_[i];
  if (p.log_scale) return p.lower > 0.0 ? std::log(p.lower) : -std::numeric_limits<double>::infinity();
  return p.lower;
}

double ParameterSet::InternalUpper(std::size_t i) const {
  const FreeParameter& p = parameters_[i];
  return p.log_scale ? std::log(p.upper) : p.upper;  // log(+inf) = +inf
}

io::ProblemDocument ParameterSet::Apply(const io::ProblemDocument& document,
                                        const std::vector<double>& values) const {
  io::ProblemDocument out = document;
  for (std::size_t i = 0; i < parameters_.size(); ++i) out.SetNumber(parameters_[i].path, values.at(i));
  return out;
}

}  // namespace ringsim::inverse
