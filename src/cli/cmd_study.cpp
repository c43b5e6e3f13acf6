// `ringsim study PROBLEM`: the seed's rigid-vs-elastic study ([study]): every
// (model, speed) cycle, then study.json, Tables 4–6, the TDC friction traces
// and, when python3 with matplotlib is there, the figures (tools/plot_study.py).
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "guarded.hpp"
#include "ringsim/inverse/ring_model_study.hpp"
#include "ringsim/io/enum_names.hpp"
#include "ringsim/io/problem_document.hpp"
#include "ringsim/io/ring_model_study_section.hpp"
#include "ringsim/io/ring_model_study_writer.hpp"

namespace ringsim::cli {

namespace {

namespace fs = std::filesystem;

std::string RunName(const inverse::RingModelRun& r) {
  char rpm[32];
  std::snprintf(rpm, sizeof rpm, "%g", r.speed_rpm);
  return std::string(io::ToString(r.model)) + " at " + rpm + " rpm";
}

/// `s` quoted for /bin/sh.
std::string ShellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// tools/plot_study.py: $RINGSIM_TOOLS_DIR, the source tree this program was
/// built from, or ../tools next to the program; "" when none has it.
std::string FindPlotScript() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("RINGSIM_TOOLS_DIR")) dirs.emplace_back(env);
#ifdef RINGSIM_TOOLS_DIR
  dirs.emplace_back(RINGSIM_TOOLS_DIR);
#endif
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(self.parent_path().parent_path() / "tools");
  for (const auto& d : dirs)
    if (fs::is_regular_file(d / "plot_study.py", ec)) return (d / "plot_study.py").string();
  return "";
}

/// The interpreter: $RINGSIM_PYTHON, else Debian's /usr/bin/python3 (where
/// python3-matplotlib installs; a python3 earlier on PATH, e.g. pyenv's,
/// may lack it), else python3 on PATH.
std::string Python() {
  if (const char* env = std::getenv("RINGSIM_PYTHON")) return env;
  std::error_code ec;
  if (fs::exists("/usr/bin/python3", ec)) return "/usr/bin/python3";
  return "python3";
}

/// Draws the figures; returns "" when they were written, else why not.
std::string Plot(const std::string& dir, bool quiet) {
  const std::string script = FindPlotScript();
  if (script.empty()) return "tools/plot_study.py not found (set RINGSIM_TOOLS_DIR)";
  const std::string python = Python();
  const std::string cmd = ShellQuoted(python) + " " + ShellQuoted(script) + " " + ShellQuoted(dir) +
                          " >/dev/null" + (quiet ? " 2>/dev/null" : "");
  const int status = std::system(cmd.c_str());
  if (status == 0) return "";
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code == 127) return python + " not found (set RINGSIM_PYTHON)";
  return python + " " + script + " exited with " + std::to_string(code) +
         " (it needs python3-matplotlib; draw them later with: python3 tools/plot_study.py " + dir + ")";
}

void PrintRuns(const inverse::RingModelStudyResult& result) {
  std::printf("%-20s %-13s %7s %14s %10s %12s %10s %8s\n", "run", "termination", "cycles", "mean_power_W",
              "fmep_Pa", "coupling_it", "max_w_um", "time_s");
  for (const auto& r : result.runs) {
    const auto& s = r.summary;
    const char* termination = s.termination == cycle::CycleTermination::kPeriodic      ? "periodic"
                              : s.termination == cycle::CycleTermination::kQuasiStatic ? "quasi_static"
                                                                                       : "NOT PERIODIC";
    std::printf("%-20s %-13s %7d %14.3f %10.1f %12.2f %10.4f %8.1f\n", RunName(r).c_str(), termination,
                s.cycles_to_periodic, s.cycle_mean_power_W, s.fmep_Pa, s.mean_coupling_iterations,
                r.ring_deflection_max_um, s.wall_time_s);
  }
}

}  // namespace

int RunStudy(const StudyArgs& args) {
  return Guarded([&] {
    const io::ProblemDocument document = io::ProblemDocument::Load(args.problem);
    inverse::RingModelStudy study = io::ReadRingModelStudySection(document);
    if (args.threads >= 0) study.options.threads = args.threads;
    const std::string name = document.Build().name;
    const std::string dir = args.out_dir.empty() ? "out/" + name + "_study" : args.out_dir;

    const inverse::RingModelStudyResult result =
        inverse::RunRingModelStudy(document, study, [&](const inverse::RingModelRun& r, int finished, int total) {
          if (args.quiet) return;
          if (r.ok)
            std::fprintf(stderr, "run %s done (%d/%d, %.1f s)\n", RunName(r).c_str(), finished, total,
                         r.summary.wall_time_s);
          else if (r.cancelled)
            std::fprintf(stderr, "run %s stopped (%d/%d): another run failed\n", RunName(r).c_str(), finished,
                         total);
          else
            std::fprintf(stderr, "run %s FAILED (%d/%d): %s\n", RunName(r).c_str(), finished, total,
                         r.message.c_str());
        });
    if (const inverse::RingModelRun* bad = result.FirstFailure()) {
      // A study is complete or nothing: name the run and where it failed.
      std::string also;
      for (const auto& r : result.runs)
        if (!r.ok && &r != bad)
          also += (also.empty() ? "" : ", ") + RunName(r) + (r.cancelled ? " (stopped)" : " (failed)");
      throw SolverError("study run " + RunName(*bad) + " failed: " + bad->message +
                        (also.empty() ? "" : "; not finished either: " + also) + "; no study outputs written");
    }

    const std::vector<std::string> files = io::WriteRingModelStudy(dir, name, study, result);
    const std::string plot = args.no_plots ? "--no-plots" : Plot(dir, args.quiet || args.json);
    std::vector<std::string> not_periodic;
    for (const auto& r : result.runs)
      if (r.summary.termination == cycle::CycleTermination::kNotPeriodic) not_periodic.push_back(RunName(r));

    if (args.json) {
      std::fputs(io::RingModelStudyJson(name, study, result).c_str(), stdout);
      if (!plot.empty() && !args.no_plots && !args.quiet) std::fprintf(stderr, "figures not drawn: %s\n", plot.c_str());
    } else {
      std::printf("%s -> %s: %zu runs in %.1f s\n", args.problem.c_str(), dir.c_str(), result.runs.size(),
                  result.wall_time_s);
      PrintRuns(result);
      const std::string md = io::StudyTablesMarkdown(name, study, result);
      std::fputs(md.substr(md.find("\n\n") + 2).c_str(), stdout);  // without the title line
      std::printf("\nfiles:");
      for (const auto& f : files) std::printf(" %s", f.c_str());
      std::printf("\n");
      if (plot.empty())
        std::printf("figures: %s/fig5_film.png, fig6_7_friction_tdc.png, fig8_friction_power.png, "
                    "fig9_oil_flow.png\n",
                    dir.c_str());
      else
        std::printf("figures not drawn: %s\n", plot.c_str());
    }
    if (!not_periodic.empty()) {
      std::string list;
      for (const auto& n : not_periodic) list += (list.empty() ? "" : ", ") + n;
      std::fprintf(stderr, "warning: not periodic: %s (outputs written; see runs in study.json)\n", list.c_str());
      return 3;
    }
    return 0;
  });
}

}  // namespace ringsim::cli
