// `ringsim synthesize PROBLEM -o FILE`: a synthetic friction trace for twin
// experiments and the shipped measurements/ (labelled synthetic, with the
// command that made it).
#include <cstdio>

#include "commands.hpp"
#include "guarded.hpp"
#include "ringsim/inverse/synthetic_trace.hpp"
#include "ringsim/io/atomic_file.hpp"
#include "ringsim/io/measurement.hpp"
#include "ringsim/io/problem_document.hpp"

namespace ringsim::cli {

int RunSynthesize(const SynthesizeArgs& args) {
  return Guarded([&] {
    io::ProblemDocument document = io::ProblemDocument::Load(args.problem);
    for (const std::string& kv : args.set) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == kv.size()) {
        std::fprintf(stderr, "ringsim synthesize: --set %s: expected PATH=VALUE, e.g. engine.speed_rpm=1000\n",
                     kv.c_str());
        return 1;
      }
      document.SetLiteral(kv.substr(0, eq), kv.substr(eq + 1));
    }
    const cycle::Problem problem = document.Build();
    inverse::SyntheticTraceOptions o;
    o.every_deg = args.every_deg;
    o.noise_N = args.noise_N;
    o.seed = args.seed;
    o.phase_deg = args.phase_deg;
    o.offset_N = args.offset_N;
    o.write_sigma = !args.no_sigma;
    std::string why;
    if (!o.IsValid(&why)) {
      std::fprintf(stderr, "ringsim synthesize: %s\n", why.c_str());
      return 1;
    }
    const io::FrictionTrace trace = inverse::SyntheticTrace(problem, o);
    io::WriteFileAtomically(
        args.output,
        io::FrictionTraceCsv(trace, {"SYNTHETIC: simulated friction of " + args.problem + " plus Gaussian noise.",
                                     "Made by: " + args.command_line}));
    std::printf("%s: %zu samples of %s at %g rpm, noise %g N (seed %lu)\n", args.output.c_str(),
                trace.crank_deg.size(), problem.name.c_str(), problem.engine.speed_rpm, o.noise_N, o.seed);
    return 0;
  });
}

}  // namespace ringsim::cli
