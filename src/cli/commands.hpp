#pragma once
// The subcommands of the `ringsim` program; each returns the exit code.
// Exit codes: 0 ok, 1 usage, 2 input error (file:line: key: reason),
// 3 solver failure (names crank angle, iteration, residual), 4 output error,
// 130 / 143 stopped by SIGINT / SIGTERM with the checkpoint kept (calibrate,
// optimise, sweep, uq; interrupt.hpp): rerun with --resume.
#include <string>
#include <vector>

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
  bool resume = false;  ///< serve the evaluations of DIR/optimise.journal
  bool json = false;
  bool quiet = false;
};
int RunOptimise(const OptimiseArgs& args);

struct CalibrateArgs {
  std::string problem;
  std::string out_dir;  ///< "" → out/<problem name>_calibration
  bool resume = false;  ///< serve the simulations of DIR/calibrate.journal
  bool json = false;
  bool quiet = false;
};
int RunCalibrate(const CalibrateArgs& args);

/// `ringsim sweep`: the [sweep] grid or list of the problem.
struct SweepArgs {
  std::string problem;
  std::string out_dir;  ///< "" → out/<problem name>_sweep
  int threads = -1;     ///< < 0: [sweep] threads
  bool resume = false;  ///< skip the points of DIR/sweep.partial.csv
  bool json = false;
  bool quiet = false;
};
int RunSweep(const SweepArgs& args);

/// `ringsim uq`: the [uq] uncertainty study of the problem.
struct UqArgs {
  std::string problem;
  std::string out_dir;  ///< "" → out/<problem name>_uq
  int threads = -1;     ///< < 0: [uq] threads (under mpirun: 1 per rank when [uq] says 0)
  bool resume = false;  ///< keep the runs of DIR/uq.partial*.jsonl
  bool json = false;
  bool quiet = false;
};
int RunUq(const UqArgs& args);

/// `ringsim synthesize`: a synthetic friction trace (inverse::SyntheticTrace).
struct SynthesizeArgs {
  std::string problem;
  std::string output;       ///< CSV file to write
  double every_deg = 2.0;
  double noise_N = 0.0;
  unsigned long seed = 1;
  double phase_deg = 0.0;
  double offset_N = 0.0;
  bool no_sigma = false;
  std::vector<std::string> set;  ///< "path=literal" overrides of the problem (the "true" values)
  std::string command_line;  ///< recorded in the file's comments
};
int RunSynthesize(const SynthesizeArgs& args);

/// `ringsim section`: cross-section FE of the ring ([section] of the problem).
struct SectionArgs {
  std::string problem;
  double crank_deg = -1.0;  ///< < 0: [section] crank_deg
  std::string out_dir;      ///< "" → out/<problem name>_section
  bool json = false;
  bool quiet = false;
};
int RunSection(const SectionArgs& args);

/// `ringsim modes`: frequencies and mode shapes of the split ring ([ring.structure]).
struct ModesArgs {
  std::string problem;
  std::string out_dir;  ///< "" → out/<problem name>_modes
  bool json = false;
};
int RunModes(const ModesArgs& args);

/// `ringsim study`: the [study] rigid-vs-elastic study of the problem (seed Tables 4–6).
struct StudyArgs {
  std::string problem;
  std::string out_dir;    ///< "" → out/<problem name>_study
  int threads = -1;       ///< < 0: [study] threads
  bool no_plots = false;  ///< skip tools/plot_study.py
  bool json = false;
  bool quiet = false;
};
int RunStudy(const StudyArgs& args);

}  // namespace ringsim::cli
