#pragma once
// A design study bound to its problem document: design values → the problem
// at each operating point → cycle simulations → objective and constraints
// (docs/theory.md, "Design optimisation"). The evaluation is the ModelFunction
// the NLopt wrapper minimises; a SolverError (or a design the model rejects)
// makes a failed evaluation, never an exception.
#include <string>
#include <vector>

#include "ringsim/cycle/cycle_result.hpp"
#include "ringsim/inverse/design_study.hpp"
#include "ringsim/inverse/optimiser.hpp"
#include "ringsim/inverse/parameter_set.hpp"
#include "ringsim/io/problem_document.hpp"

namespace ringsim::inverse {

/// Cycle outputs of one operating point, in the units of the quantity names.
struct PointMetrics {
  bool failed = false;
  std::string failure;
  double mean_power_W = 0.0;
  double fmep_Pa = 0.0;
  double h_min_um = 0.0;
  double asperity_load_max_N = 0.0;
  double oil_flow_max_g_s = 0.0;
  double oil_flow_mean_g_s = 0.0;
  double tangential_tension_N = 0.0;
  /// h_m(θ) of every crank step [µm], for the KS aggregate.
  std::vector<double> film_um;
  double seconds = 0.0;  ///< wall time of building and simulating [s]
  cycle::CycleResult result;  ///< kept only when asked
  double Value(DesignQuantity q) const;
  double Objective(DesignObjective o) const;
};

/// One bound at one operating point (or an aggregate over all of them).
struct ConstraintInstance {
  std::string name;  ///< "h_min_um>=0.08@1500rpm", "h_min_um>=0.08@KS"
  DesignQuantity quantity = DesignQuantity::kFilmMin;
  BoundKind bound = BoundKind::kMin;
  double limit = 0.0;
  /// Operating point index k ≥ 0; a KS aggregate is −1 (over every point)
  /// or −2 − k (over the points of point k only).
  int point = -1;
};

struct DesignEvaluation {
  std::vector<double> design;  ///< file units
  std::vector<PointMetrics> points;
  bool failed = false;
  std::string failure;
  double objective = 0.0;                 ///< Σ w_k · objective_k, in Unit(objective)
  double weighted_power_W = 0.0;          ///< Σ w_k · mean power_k [W]
  std::vector<double> constraint_values;  ///< per instance, in its quantity's unit
  std::vector<double> g;                  ///< normalised, ≤ 0 when satisfied
  bool feasible = false;
};

class DesignProblem {
 public:
  /// Validates the study against the document (variables are numeric keys
  /// with finite bounds; overrides build; constraint points exist); throws
  /// InputError naming the key and the rule.
  DesignProblem(io::ProblemDocument document, DesignStudy study);

  const io::ProblemDocument& document() const { return document_; }
  const DesignStudy& study() const { return study_; }
  const ParameterSet& parameters() const { return parameters_; }
  const std::vector<ConstraintInstance>& constraints() const { return constraints_; }
  bool uses_ks() const { return uses_ks_; }

  /// The problem document with the design applied (no operating-point edits):
  /// what optimum.toml holds.
  io::ProblemDocument DesignDocument(const std::vector<double>& design) const;
  /// The document of operating point `k` at `design`.
  io::ProblemDocument PointDocument(const std::vector<double>& design, std::size_t k) const;

  /// Simulates every operating point (in parallel threads when allowed).
  DesignEvaluation Evaluate(const std::vector<double>& design, bool keep_results = false) const;
  /// g from the metrics (KS or per-point bounds), in normalised units.
  void Constrain(DesignEvaluation* e) const;

 private:
  io::ProblemDocument document_;
  DesignStudy study_;
  ParameterSet parameters_;
  std::vector<ConstraintInstance> constraints_;
  bool uses_ks_ = false;
};

}  // namespace ringsim::inverse
