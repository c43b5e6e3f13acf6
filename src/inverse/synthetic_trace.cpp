// Synthetic friction traces (see header).
#include "ringsim/inverse/synthetic_trace.hpp"

#include <cmath>
#include <random>

#include "ringsim/common/input_error.hpp"
#include "ringsim/common/validation.hpp"
#include "ringsim/cycle/simulator.hpp"

namespace ringsim::inverse {
namespace {

// Standard normal deviates by Box–Muller from mt19937_64, whose sequence the
// C++ standard fixes (std::normal_distribution's is implementation-defined).
class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : engine_(seed) {}
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    constexpr double kTwoPi = 6.283185307179586;
    const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
    const double u2 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;          // [0, 1)
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(kTwoPi * u2);
    has_spare_ = true;
    return r * std::cos(kTwoPi * u2);
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace

bool SyntheticTraceOptions::IsValid(std::string* why) const {
  using validation::RejectField;
  const double steps = 720.0 / every_deg;
  if (!(every_deg > 0.0 && every_deg <= 360.0) || std::abs(steps - std::round(steps)) > 1e-9 * steps)
    return RejectField(why, "every_deg", every_deg, "must divide 720");
  if (!(noise_N >= 0.0 && std::isfinite(noise_N))) return RejectField(why, "noise_N", noise_N, "must be >= 0");
  if (!std::isfinite(phase_deg) || std::abs(phase_deg) > 90.0)
    return RejectField(why, "phase_deg", phase_deg, "must be in [-90, 90]");
  if (!std::isfinite(offset_N)) return RejectField(why, "offset_N", offset_N, "must be finite");
  return true;
}

io::FrictionTrace SyntheticTrace(const cycle::Problem& problem, const SyntheticTraceOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("", 0, "synthetic trace", why);
  const cycle::CycleResult result = cycle::SimulateCycle(problem);
  std::vector<double> angle, friction;
  for (const auto& s : result.steps) {
    angle.push_back(s.crank_deg);
    friction.push_back(s.friction_N);
  }
  const CrankTrace model(std::move(angle), std::move(friction));

  io::FrictionTrace out;
  out.source_file = "synthetic";
  Gaussian noise(options.seed);
  const int samples = static_cast<int>(std::lround(720.0 / options.every_deg));
  for (int i = 0; i < samples; ++i) {
    const double theta = i * options.every_deg;
    out.crank_deg.push_back(theta);
    out.friction_N.push_back(model.At(theta + options.phase_deg) + options.offset_N +
                             options.noise_N * noise());
    if (options.write_sigma && options.noise_N > 0.0) out.sigma_N.push_back(options.noise_N);
  }
  out.metadata["source"] = "synthetic";
  out.metadata["problem"] = problem.name;
  out.metadata["speed_rpm"] = validation::FormatNumber(problem.engine.speed_rpm);
  out.metadata["noise_N"] = validation::FormatNumber(options.noise_N);
  out.metadata["seed"] = std::to_string(options.seed);
  out.metadata["phase_deg"] = validation::FormatNumber(options.phase_deg);
  out.metadata["offset_N"] = validation::FormatNumber(options.offset_N);
  return out;
}

}  // namespace ringsim::inverse
