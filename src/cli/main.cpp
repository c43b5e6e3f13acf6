// ringsim: the command-line front end, a thin user of ringsim_core.
#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "ringsim/common/fp_exceptions.hpp"

int main(int argc, char** argv) {
  ringsim::EnableFloatingPointExceptions();  // debug builds: trap NaN-making operations (issue 9)
  CLI::App app{"ringsim — piston compression ring / cylinder liner tribology simulator"};
  app.require_subcommand(1);
  app.footer("Exit codes: 0 ok, 1 usage, 2 input error, 3 solver failure, 4 output error, 130/143 stopped by "
             "SIGINT/SIGTERM: calibrate, optimise, sweep and uq finish the evaluations under way, keep their "
             "checkpoint in the output folder and continue with --resume (docs/reliability.md).");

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
  optimise->add_flag("--resume", opt.resume, "Continue an interrupted run from <output>/optimise.journal (same result as uninterrupted)");
  optimise->add_flag("--json", opt.json, "Print optimisation.json on stdout");
  optimise->add_flag("-q,--quiet", opt.quiet, "No progress on stderr");

  ringsim::cli::CalibrateArgs cal;
  auto* calibrate = app.add_subcommand("calibrate", "Fit the [calibration] parameters to measured friction traces; write calibration.json, fit_<trace>.csv, calibrated.toml");
  calibrate->add_option("problem", cal.problem, "Problem file (TOML) with a [calibration] section")->required();
  calibrate->add_option("-o,--output", cal.out_dir, "Output folder (default out/<problem name>_calibration)");
  calibrate->add_flag("--resume", cal.resume, "Continue an interrupted run from <output>/calibrate.journal (same result as uninterrupted)");
  calibrate->add_flag("--json", cal.json, "Print calibration.json on stdout");
  calibrate->add_flag("-q,--quiet", cal.quiet, "No iteration log on stderr");

  ringsim::cli::SynthesizeArgs syn;
  auto* synthesize = app.add_subcommand("synthesize", "Write a synthetic friction trace (the simulated friction plus seeded noise) in the measurement format");
  synthesize->add_option("problem", syn.problem, "Problem file (TOML) at the stated \"true\" parameters")->required();
  synthesize->add_option("-o,--output", syn.output, "Measurement CSV to write")->required();
  synthesize->add_option("--every-deg", syn.every_deg, "Sample spacing [deg], divides 720")->capture_default_str();
  synthesize->add_option("--noise-N", syn.noise_N, "Standard deviation of the Gaussian noise [N]")->capture_default_str();
  synthesize->add_option("--seed", syn.seed, "Noise seed")->capture_default_str();
  synthesize->add_option("--phase-deg", syn.phase_deg, "Rig phase error: the sample at theta is the model at theta + phase [deg]")->capture_default_str();
  synthesize->add_option("--offset-N", syn.offset_N, "Rig friction offset added to every sample [N]")->capture_default_str();
  synthesize->add_flag("--no-sigma", syn.no_sigma, "Leave out the sigma_N column");
  synthesize->add_option("--set", syn.set, "Override a problem key, PATH=VALUE (a TOML value, e.g. engine.speed_rpm=1000); repeatable");
  for (int i = 0; i < argc; ++i) syn.command_line += (i ? " " : "") + std::string(i ? argv[i] : "ringsim");

  ringsim::cli::SectionArgs sec;
  auto* section = app.add_subcommand("section", "Cross-section FE of the coated ring at one crank angle ([section]); write section.vtu, section.json");
  section->add_option("problem", sec.problem, "Problem file (TOML); [section] optional (defaults)")->required();
  section->add_option("--crank-deg", sec.crank_deg, "Crank angle of the simulated loads [deg] (default: [section] crank_deg)")->check(CLI::Range(0.0, 720.0));
  section->add_option("-o,--output", sec.out_dir, "Output folder (default out/<problem name>_section)");
  section->add_flag("--json", sec.json, "Print section.json on stdout");
  section->add_flag("-q,--quiet", sec.quiet, "No progress on stderr");

  ringsim::cli::SweepArgs swp;
  auto* sweep = app.add_subcommand("sweep", "Simulate every point of the [sweep] grid or list; write sweep.csv");
  sweep->add_option("problem", swp.problem, "Problem file (TOML) with a [sweep] section")->required();
  sweep->add_option("-o,--output", swp.out_dir, "Output folder (default out/<problem name>_sweep)");
  sweep->add_option("--threads", swp.threads, "Threads (default: [sweep] threads; 0 = all cores)")->check(CLI::NonNegativeNumber);
  sweep->add_flag("--resume", swp.resume, "Keep the finished points of <output>/sweep.partial.csv");
  sweep->add_flag("--json", swp.json, "Print a JSON summary on stdout");
  sweep->add_flag("-q,--quiet", swp.quiet, "No progress on stderr");

  ringsim::cli::ModesArgs mod;
  auto* modes = app.add_subcommand("modes", "Natural frequencies and mode shapes of the split ring ([ring.structure]); write modes.csv, modes.json");
  modes->add_option("problem", mod.problem, "Problem file (TOML); [ring.structure] optional (defaults)")->required();
  modes->add_option("-o,--output", mod.out_dir, "Output folder (default out/<problem name>_modes)");
  modes->add_flag("--json", mod.json, "Print modes.json on stdout");

  ringsim::cli::UqArgs uqa;
  auto* uq = app.add_subcommand("uq", "Propagate the [uq] input distributions through the cycle; write uq.json, samples.csv, bands.csv, convergence.csv");
  uq->add_option("problem", uqa.problem, "Problem file (TOML) with a [uq] section")->required();
  uq->add_option("-o,--output", uqa.out_dir, "Output folder (default out/<problem name>_uq)");
  uq->add_option("--threads", uqa.threads, "Threads per process (default: [uq] threads; 0 = all cores)")->check(CLI::NonNegativeNumber);
  uq->add_flag("--resume", uqa.resume, "Keep the finished runs of <output>/uq.partial*.jsonl");
  uq->add_flag("--json", uqa.json, "Print uq.json on stdout");
  uq->add_flag("-q,--quiet", uqa.quiet, "No progress on stderr");

  ringsim::cli::StudyArgs stu;
  auto* study = app.add_subcommand("study", "The [study] rigid-vs-elastic ring study over engine speeds (seed Tables 4-6); write study.json, tables, TDC friction traces, figures");
  study->add_option("problem", stu.problem, "Problem file (TOML) with a [study] section")->required();
  study->add_option("-o,--output", stu.out_dir, "Output folder (default out/<problem name>_study)");
  study->add_option("--threads", stu.threads, "Threads (default: [study] threads; 0 = all cores)")->check(CLI::NonNegativeNumber);
  study->add_flag("--no-plots", stu.no_plots, "Do not run tools/plot_study.py");
  study->add_flag("--json", stu.json, "Print study.json on stdout");
  study->add_flag("-q,--quiet", stu.quiet, "No progress on stderr");

  CLI11_PARSE(app, argc, argv);
  if (study->parsed()) return ringsim::cli::RunStudy(stu);
  if (uq->parsed()) return ringsim::cli::RunUq(uqa);
  if (modes->parsed()) return ringsim::cli::RunModes(mod);
  if (sweep->parsed()) return ringsim::cli::RunSweep(swp);
  if (section->parsed()) return ringsim::cli::RunSection(sec);
  if (calibrate->parsed()) return ringsim::cli::RunCalibrate(cal);
  if (synthesize->parsed()) return ringsim::cli::RunSynthesize(syn);
  if (simulate->parsed()) return ringsim::cli::RunSimulate(sim);
  if (conjunction->parsed()) return ringsim::cli::RunConjunction(conj);
  if (optimise->parsed()) return ringsim::cli::RunOptimise(opt);
  if (check->parsed()) return ringsim::cli::RunCheck(check_problem, check_quiet);
  return 1;
}
