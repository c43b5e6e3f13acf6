// Design values → operating-point problems → cycles → objective and
// constraints (docs/theory.md, "Design optimisation").
#include "ringsim/inverse/design_problem.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <thread>

#include "ringsim/common/input_error.hpp"
#include "ringsim/common/validation.hpp"
#include "ringsim/cycle/simulator.hpp"

namespace ringsim::inverse {
namespace {

using validation::FormatNumber;

double Scale(double limit) { return limit != 0.0 ? std::abs(limit) : 1.0; }

bool Satisfied(BoundKind b, double value, double limit) {
  return b == BoundKind::kMin ? value >= limit : value <= limit;
}

std::string BoundText(const DesignConstraint& c) {
  return std::string(ToString(c.quantity)) + (c.bound == BoundKind::kMin ? ">=" : "<=") +
         FormatNumber(c.limit);
}

PointMetrics Simulate(const io::ProblemDocument& doc, bool keep) {
  PointMetrics m;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const cycle::Problem problem = doc.Build();
    cycle::CycleResult r = cycle::SimulateCycle(problem);
    m.mean_power_W = r.summary.cycle_mean_power_W;
    m.fmep_Pa = r.summary.fmep_Pa;
    m.tangential_tension_N = problem.ring.tangential_tension_N;
    m.h_min_um = std::numeric_limits<double>::infinity();
    double flow_sum = 0.0;
    m.film_um.reserve(r.steps.size());
    for (const cycle::CrankStepResult& s : r.steps) {
      m.film_um.push_back(s.h_min_m * 1e6);
      m.h_min_um = std::min(m.h_min_um, s.h_min_m * 1e6);
      m.asperity_load_max_N = std::max(m.asperity_load_max_N, s.asperity_load_N);
      m.oil_flow_max_g_s = std::max(m.oil_flow_max_g_s, std::abs(s.oil_flow_kg_s) * 1e3);
      flow_sum += std::abs(s.oil_flow_kg_s) * 1e3;
    }
    // Equal crank steps are equal time steps: the arithmetic mean is the cycle mean.
    m.oil_flow_mean_g_s = r.steps.empty() ? 0.0 : flow_sum / static_cast<double>(r.steps.size());
    if (!std::isfinite(m.mean_power_W) || !std::isfinite(m.h_min_um)) {
      m.failed = true;
      m.failure = "the cycle returned non-finite outputs";
    }
    if (keep) m.result = std::move(r);
  } catch (const SolverError& e) {
    m.failed = true;
    m.failure = std::string("solver error: ") + e.what();
  } catch (const InputError& e) {
    // A design inside the bounds that breaks a rule of the model (e.g. an
    // offset beyond the face): infeasible, reported, not fatal.
    m.failed = true;
    m.failure = e.what();
  }
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return m;
}

}  // namespace

double PointMetrics::Value(DesignQuantity q) const {
  switch (q) {
    case DesignQuantity::kFilmMin: return h_min_um;
    case DesignQuantity::kAsperityLoadMax: return asperity_load_max_N;
    case DesignQuantity::kOilFlowMax: return oil_flow_max_g_s;
    case DesignQuantity::kOilFlowMean: return oil_flow_mean_g_s;
    case DesignQuantity::kTension: return tangential_tension_N;
  }
  return 0.0;
}

double PointMetrics::Objective(DesignObjective o) const {
  return o == DesignObjective::kFmep ? fmep_Pa : mean_power_W;
}

DesignProblem::DesignProblem(io::ProblemDocument document, DesignStudy study)
    : document_(std::move(document)), study_(std::move(study)) {
  const std::string& file = document_.file_label();
  std::string why;
  if (!study_.options.IsValid(&why)) throw InputError(file, 0, "optimisation", why);
  if (study_.variables.empty())
    throw InputError(file, 0, "optimisation.variable", "at least one design variable is needed");
  for (const FreeParameter& v : study_.variables)
    if (!std::isfinite(v.lower) || !std::isfinite(v.upper))
      throw InputError(file, 0, v.path, "a design variable needs finite lower and upper bounds");
  parameters_ = ParameterSet(study_.variables, document_);

  if (study_.points.empty()) study_.points.push_back(OperatingPoint{"base", 1.0, {}});
  std::set<std::string> names, freed;
  for (const FreeParameter& v : study_.variables) freed.insert(v.path);
  for (const OperatingPoint& p : study_.points) {
    if (p.name.empty()) throw InputError(file, 0, "optimisation.operating_point", "a point needs a name");
    if (!names.insert(p.name).second)
      throw InputError(file, 0, "optimisation.operating_point",
                       "the name \"" + p.name + "\" is used twice");
    if (!(p.weight > 0.0) || !std::isfinite(p.weight))
      throw InputError(file, 0, "optimisation.operating_point",
                       p.name + ": weight = " + FormatNumber(p.weight) + " must be > 0");
    for (const auto& [path, literal] : p.set)
      if (freed.count(path))
        throw InputError(file, 0, path,
                         "is a design variable; operating point \"" + p.name + "\" cannot set it");
  }
  const std::vector<double> start = parameters_.initial_values();
  for (std::size_t k = 0; k < study_.points.size(); ++k) (void)PointDocument(start, k).Build();

  const auto& o = study_.options;
  const bool polish = o.optimiser.algorithm.rfind("G", 0) == 0 ||
                      o.optimiser.algorithm.find("AUGLAG") != std::string::npos;
  const bool gradient = IsGradientAlgorithm(o.optimiser.algorithm) ||
                        (polish && IsGradientAlgorithm(o.optimiser.local_algorithm));
  uses_ks_ = o.film_aggregate == FilmAggregate::kKs ||
             (o.film_aggregate == FilmAggregate::kAuto && gradient);

  for (const DesignConstraint& c : study_.constraints) {
    int only = -1;
    if (!c.operating_point.empty()) {
      for (std::size_t k = 0; k < study_.points.size(); ++k)
        if (study_.points[k].name == c.operating_point) only = static_cast<int>(k);
      if (only < 0)
        throw InputError(file, 0, "optimisation.constraint",
                         "operating_point = \"" + c.operating_point + "\" is not a point of the study");
    }
    if (c.quantity == DesignQuantity::kFilmMin && !(c.limit > 0.0))
      throw InputError(file, 0, "optimisation.constraint",
                       "h_min_um limit = " + FormatNumber(c.limit) + " must be > 0");
    if (uses_ks_ && c.quantity == DesignQuantity::kFilmMin && c.bound == BoundKind::kMin) {
      ConstraintInstance ci{BoundText(c) + "@" + (only < 0 ? "all" : c.operating_point) + "(KS)",
                            c.quantity, c.bound, c.limit, -1 - (only < 0 ? 0 : only + 1)};
      constraints_.push_back(ci);
      continue;
    }
    for (std::size_t k = 0; k < study_.points.size(); ++k) {
      if (only >= 0 && static_cast<int>(k) != only) continue;
      constraints_.push_back(ConstraintInstance{BoundText(c) + "@" + study_.points[k].name,
                                                c.quantity, c.bound, c.limit, static_cast<int>(k)});
    }
  }
}

io::ProblemDocument DesignProblem::DesignDocument(const std::vector<double>& design) const {
  return parameters_.Apply(document_, design);
}

io::ProblemDocument DesignProblem::PointDocument(const std::vector<double>& design,
                                                 std::size_t k) const {
  io::ProblemDocument doc = DesignDocument(design);
  for (const auto& [path, literal] : study_.points.at(k).set) doc.SetLiteral(path, literal);
  return doc;
}

DesignEvaluation DesignProblem::Evaluate(const std::vector<double>& design, bool keep_results) const {
  DesignEvaluation e;
  e.design = design;
  const std::size_t n = study_.points.size();
  e.points.resize(n);
  std::vector<io::ProblemDocument> docs;
  docs.reserve(n);
  try {
    for (std::size_t k = 0; k < n; ++k) docs.push_back(PointDocument(design, k));
  } catch (const InputError& err) {  // e.g. a value the document cannot hold
    e.failed = true;
    e.failure = err.what();
    Constrain(&e);
    return e;
  }
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t threads =
      std::min<std::size_t>(n, study_.options.threads > 0 ? static_cast<std::size_t>(study_.options.threads) : cores);
  if (threads <= 1) {
    for (std::size_t k = 0; k < n; ++k) e.points[k] = Simulate(docs[k], keep_results);
  } else {
    // Operating points are independent cycles of immutable problems.
    std::atomic<std::size_t> next{0};
    std::vector<std::thread> pool;
    for (std::size_t t = 0; t < threads; ++t)
      pool.emplace_back([&] {
        for (std::size_t k = next++; k < n; k = next++) e.points[k] = Simulate(docs[k], keep_results);
      });
    for (auto& th : pool) th.join();
  }
  for (std::size_t k = 0; k < n; ++k) {
    const PointMetrics& m = e.points[k];
    if (m.failed && !e.failed) {
      e.failed = true;
      e.failure = study_.points[k].name + ": " + m.failure;
    }
    e.objective += study_.points[k].weight * m.Objective(study_.options.objective);
    e.weighted_power_W += study_.points[k].weight * m.mean_power_W;
  }
  Constrain(&e);
  return e;
}

void DesignProblem::Constrain(DesignEvaluation* e) const {
  const std::size_t m = constraints_.size();
  e->constraint_values.assign(m, std::numeric_limits<double>::quiet_NaN());
  e->g.assign(m, 1.0);
  e->feasible = !e->failed;
  if (e->failed) return;
  for (std::size_t i = 0; i < m; ++i) {
    const ConstraintInstance& c = constraints_[i];
    if (c.point >= 0) {
      const double v = e->points[static_cast<std::size_t>(c.point)].Value(c.quantity);
      e->constraint_values[i] = v;
      e->g[i] = (c.bound == BoundKind::kMin ? c.limit - v : v - c.limit) / Scale(c.limit);
    } else {
      // Kreisselmeier–Steinhauser over every crank step of the covered
      // points: KS(m) = M + ln Σ exp(ρ(m_j − M))/ρ ≥ max_j m_j, smooth in the
      // design while the arg-min of h_m jumps between crank angles
      // (docs/theory.md, "KS aggregate"). M = max m_j keeps exp() ≤ 1.
      const int only = -c.point - 2;  // −1 → all points
      double worst = -std::numeric_limits<double>::infinity(), value = worst;
      value = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < e->points.size(); ++k) {
        if (only >= 0 && static_cast<int>(k) != only) continue;
        value = std::min(value, e->points[k].h_min_um);
        worst = std::max(worst, (c.limit - e->points[k].h_min_um) / c.limit);
      }
      const double rho = study_.options.ks_rho;
      double sum = 0.0;
      for (std::size_t k = 0; k < e->points.size(); ++k) {
        if (only >= 0 && static_cast<int>(k) != only) continue;
        for (double h : e->points[k].film_um) sum += std::exp(rho * ((c.limit - h) / c.limit - worst));
      }
      e->constraint_values[i] = value;
      e->g[i] = worst + std::log(sum) / rho;
    }
    if (!Satisfied(c.bound, e->constraint_values[i], c.limit)) e->feasible = false;
  }
}

}  // namespace ringsim::inverse
