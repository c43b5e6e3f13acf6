// The runs of a UQ study: unit points mapped to the inputs (see inverse/uq.hpp).
#include <cassert>

#include "ringsim/inverse/sampling.hpp"
#include "ringsim/inverse/uq.hpp"

namespace ringsim::inverse {

bool UqOptions::IsValid(std::string* why) const {
  const char* broken = nullptr;
  if (samples < 2) broken = "samples must be >= 2";
  else if (bootstrap < 10) broken = "bootstrap must be >= 10";
  else if (!(confidence > 0.0 && confidence < 1.0)) broken = "confidence must be in (0, 1)";
  else if (threads < 0) broken = "threads must be >= 0 (0 = all cores)";
  if (broken && why) *why = broken;
  return !broken;
}

std::vector<std::string> UqStudy::paths() const {
  std::vector<std::string> out = calibrated.paths;
  for (const auto& in : inputs) out.push_back(in.path);
  return out;
}

std::string BlockName(int block) {
  if (block == 0) return "A";
  if (block == 1) return "B";
  return "AB" + std::to_string(block - 1);
}

namespace {

// One point of the unit cube (the k independent coordinates) → input values.
// The calibrated block is mean + L z with z_i = Φ⁻¹(u_i): the correlated
// normal by its Cholesky factor; the rest through their own inverse CDFs.
std::vector<double> MapPoint(const UqStudy& study, const Eigen::MatrixXd& lower, const double* u) {
  const std::size_t m = study.calibrated.paths.size();
  std::vector<double> x;
  x.reserve(study.dimension());
  if (m) {
    Eigen::VectorXd z(static_cast<Eigen::Index>(m));
    for (std::size_t i = 0; i < m; ++i) z(static_cast<Eigen::Index>(i)) = NormalQuantile(u[i]);
    const Eigen::VectorXd v = study.calibrated.mean + lower * z;
    for (std::size_t i = 0; i < m; ++i) x.push_back(v(static_cast<Eigen::Index>(i)));
  }
  for (std::size_t i = 0; i < study.inputs.size(); ++i) x.push_back(study.inputs[i].distribution.Quantile(u[m + i]));
  return x;
}

}  // namespace

UqDesign BuildUqDesign(const UqStudy& study) {
  UqDesign design;
  design.paths = study.paths();
  const int n = study.options.samples;
  const int k = static_cast<int>(study.dimension());
  design.base_samples = n;
  design.blocks = study.options.sobol_indices ? k + 2 : 1;
  Eigen::MatrixXd lower;
  if (!study.calibrated.paths.empty()) {
    const bool ok = CholeskyFactor(study.calibrated.covariance, &lower);
    assert(ok && "the section loader checks the covariance");
    (void)ok;
  }
  // Saltelli (2002; 2010 §3): A and B are two independent halves of one
  // 2k-dimensional point set, so for QMC they inherit its uniformity.
  const auto unit = UnitSamples(study.options.sampler, n, study.options.sobol_indices ? 2 * k : k,
                                study.options.seed);
  design.runs.resize(static_cast<std::size_t>(design.blocks * n));
  for (int j = 0; j < n; ++j) {
    const std::vector<double>& a = unit[static_cast<std::size_t>(j)];
    design.runs[static_cast<std::size_t>(j)] = MapPoint(study, lower, a.data());
    if (!study.options.sobol_indices) continue;
    design.runs[static_cast<std::size_t>(n + j)] = MapPoint(study, lower, a.data() + k);
    for (int i = 0; i < k; ++i) {
      // A_B^(i): A's row with its i-th coordinate taken from B.
      std::vector<double> ab(a.begin(), a.begin() + k);
      ab[static_cast<std::size_t>(i)] = a[static_cast<std::size_t>(k + i)];
      design.runs[static_cast<std::size_t>((2 + i) * n + j)] = MapPoint(study, lower, ab.data());
    }
  }
  return design;
}

}  // namespace ringsim::inverse
