#include <cstdio>
#include <string>

#include "commands.hpp"
#include "guarded.hpp"
#include "ringsim/cycle/simulator.hpp"
#include "ringsim/io/problem_loader.hpp"
#include "ringsim/io/result_writer.hpp"

namespace ringsim::cli {

namespace {
void PrintStrokeTable(const cycle::CycleResult& r) {
  // The layout of the seed's Tables 4–6: one row per stroke.
  std::printf("%-12s %12s %12s %16s %18s\n", "stroke", "h_min_um", "h_max_um", "power_max_W",
              "oil_flow_max_g_s");
  for (const auto& s : r.strokes)
    std::printf("%-12s %12.4f %12.4f %16.3f %18.5f\n", s.name.c_str(), s.h_min_m * 1e6,
                s.h_max_m * 1e6, s.power_max_W, s.oil_flow_max_kg_s * 1e3);
  const auto& m = r.summary;
  std::printf("cycle mean friction power %.3f W, ring FMEP %.1f Pa (%.4f bar), energy %.4f J/cycle\n",
              m.cycle_mean_power_W, m.fmep_Pa, m.fmep_Pa * 1e-5, m.energy_per_cycle_J);
  std::printf("%s; %.2f Reynolds solves per crank step; max balance residual %.2e; %.3f s\n",
              m.message.c_str(), m.mean_reynolds_solves, m.max_balance_residual, m.wall_time_s);
  if (m.mean_coupling_iterations > 0.0)
    std::printf("elastic ring: %.2f film-ring coupling iterations per crank step (at most %d)\n",
                m.mean_coupling_iterations, m.max_coupling_iterations);
}
}  // namespace

int RunSimulate(const SimulateArgs& args) {
  return Guarded([&] {
    const cycle::Problem problem = io::LoadProblem(args.problem);
    cycle::RunOptions run;
    if (!args.quiet) {
      run.progress = [](int cycle, double fraction) {
        std::fprintf(stderr, "\rcycle %d: %5.1f %%", cycle, 100.0 * fraction);
        std::fflush(stderr);
      };
    }
    const cycle::CycleResult result = cycle::SimulateCycle(problem, run);
    if (!args.quiet) std::fprintf(stderr, "\r%-40s\r", "");
    for (const std::string& w : result.summary.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    const std::string dir = args.out_dir.empty() ? "out/" + problem.name : args.out_dir;
    io::WriteCycleOutputs(dir, problem, result);
    if (args.json) {
      std::fputs(io::SummaryJson(problem, result).c_str(), stdout);
    } else {
      std::printf("%s at %.0f rpm -> %s/cycle.csv, %s/summary.json%s\n", problem.name.c_str(),
                  problem.engine.speed_rpm, dir.c_str(), dir.c_str(),
                  result.circumferential.phi_rad.empty() ? "" : (", " + dir + "/film_phi.csv").c_str());
      PrintStrokeTable(result);
    }
    return result.summary.termination == cycle::CycleTermination::kNotPeriodic ? 3 : 0;
  });
}

}  // namespace ringsim::cli
