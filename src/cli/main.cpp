// ringsim: the command-line front end, a thin user of ringsim_core.
#include <CLI/CLI.hpp>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ringsim — piston compression ring / cylinder liner tribology simulator"};
  app.require_subcommand(1);

  ringsim::cli::SimulateArgs sim;
  auto* simulate = app.add_subcommand("simulate", "Run the engine cycle to periodicity; write cycle.csv and summary.json");
  simulate->add_option("problem", sim.problem, "Problem file (TOML)")->required();
  simulate->add_option("-o,--output", sim.out_dir, "Output folder (default out/<problem name>)");
  simulate->add_flag("--json", sim.json, "Print the summary as one JSON object on stdout");
  simulate->add_flag("-q,--quiet", sim.quiet, "No progress on stderr");

  ringsim::cli::ConjunctionArgs conj;
  auto* conjunction = app.add_subcommand("conjunction", "Solve one steady conjunction at a fixed minimum film (no load balance)");
  conjunction->add_option("problem", conj.problem, "Problem file (TOML)")->required();
  conjunction->add_option("--h-min-um", conj.h_min_um, "Minimum film thickness [um]")->required()->check(CLI::PositiveNumber);
  conjunction->add_option("--speed-m-s", conj.speed_m_s, "Sliding speed U of the liner relative to the ring [m/s]; entrainment is U/2")->required();
  conjunction->add_option("--crank-deg", conj.crank_deg, "Take edge pressures and liner temperature at this crank angle [deg] (default: ambient edges, TDC temperature)")->check(CLI::Range(0.0, 720.0));
  conjunction->add_flag("--json", conj.json, "Print one JSON object on stdout");

  std::string check_problem;
  bool check_quiet = false;
  auto* check = app.add_subcommand("check", "Validate a problem file only");
  check->add_option("problem", check_problem, "Problem file (TOML)")->required();
  check->add_flag("-q,--quiet", check_quiet, "Print nothing when the file is valid");

  ringsim::cli::OptimiseArgs opt;
  auto* optimise = app.add_subcommand("optimise", "Optimise the design of the [optimisation] section; write optimum.toml, history.csv, optimisation.json");
  optimise->add_option("problem", opt.problem, "Problem file (TOML) with an [optimisation] section")->required();
  optimise->add_option("-o,--output", opt.out_dir, "Output folder (default out/<problem name>_optimisation)");
  optimise->add_flag("--json", opt.json, "Print optimisation.json on stdout");
  optimise->add_flag("-q,--quiet", opt.quiet, "No progress on stderr");

  CLI11_PARSE(app, argc, argv);
  if (simulate->parsed()) return ringsim::cli::RunSimulate(sim);
  if (conjunction->parsed()) return ringsim::cli::RunConjunction(conj);
  if (optimise->parsed()) return ringsim::cli::RunOptimise(opt);
  if (check->parsed()) return ringsim::cli::RunCheck(check_problem, check_quiet);
  return 1;
}
