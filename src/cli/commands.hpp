#pragma once
// The subcommands of the `ringsim` program; each returns the exit code.
// Exit codes: 0 ok, 1 usage, 2 input error (file:line: key: reason),
// 3 solver failure (names crank angle, iteration, residual), 4 output error.
#include <string>

namespace ringsim::cli {

struct SimulateArgs {
  std::string problem;
  std::string out_dir;  ///< "" → out/<problem name>
  bool json = false;
  bool quiet = false;
};
int RunSimulate(const SimulateArgs& args);

struct ConjunctionArgs {
  std::string problem;
  double h_min_um = 1.0;
  double speed_m_s = 1.0;
  double crank_deg = -1.0;  ///< < 0: edges at the cavitation pressure, liner TDC temperature
  bool json = false;
};
int RunConjunction(const ConjunctionArgs& args);

int RunCheck(const std::string& problem, bool quiet);

struct OptimiseArgs {
  std::string problem;
  std::string out_dir;  ///< "" → out/<problem name>_optimisation
  bool json = false;
  bool quiet = false;
};
int RunOptimise(const OptimiseArgs& args);

}  // namespace ringsim::cli
