// calibration.json → the normal of its estimate (see header).
#include "ringsim/io/calibration_reader.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "ringsim/common/input_error.hpp"
#include "ringsim/inverse/sampling.hpp"

namespace ringsim::io {

inverse::CorrelatedNormal ReadCalibrationNormal(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot read the calibration result");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, 0, "", std::string("not valid JSON: ") + e.what());
  }
  auto fail = [&](const std::string& key, const std::string& why) -> void { throw InputError(path, 0, key, why); };
  if (!j.is_object() || !j.contains("parameter_order") || !j.contains("parameters") || !j.contains("covariance"))
    fail("", "not a calibration result (needs parameter_order, parameters and covariance)");
  const auto& order = j["parameter_order"];
  const auto& cov = j["covariance"];
  if (!order.is_array() || !cov.is_array() || cov.size() != order.size())
    fail("covariance", "expected a square matrix in parameter_order's order");
  std::vector<std::size_t> kept;
  inverse::CorrelatedNormal out;
  out.source = path;
  std::vector<double> mean;
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (!order[i].is_string()) fail("parameter_order", "expected names");
    const std::string name = order[i].get<std::string>();
    const auto& p = j["parameters"];
    if (!p.contains(name) || !p[name].is_object()) fail("parameters", "no entry for \"" + name + "\"");
    const auto& e = p[name];
    if (e.value("nuisance", false)) continue;
    if (!e.contains("value") || !e["value"].is_number()) fail("parameters." + name + ".value", "expected a number");
    kept.push_back(i);
    out.paths.push_back(name);
    mean.push_back(e["value"].get<double>());
  }
  if (kept.empty()) fail("parameters", "no fitted (non-nuisance) parameters");
  const auto m = static_cast<Eigen::Index>(kept.size());
  out.mean = Eigen::Map<const Eigen::VectorXd>(mean.data(), m);
  out.covariance.resize(m, m);
  for (Eigen::Index a = 0; a < m; ++a) {
    const auto& row = cov[kept[static_cast<std::size_t>(a)]];
    if (!row.is_array() || row.size() != order.size()) fail("covariance", "expected a square matrix");
    for (Eigen::Index b = 0; b < m; ++b) {
      const auto& v = row[kept[static_cast<std::size_t>(b)]];
      if (!v.is_number())
        fail("covariance", "no covariance for " + out.paths[static_cast<std::size_t>(a)] + " and " +
                               out.paths[static_cast<std::size_t>(b)] +
                               " (not identifiable in the fit); it cannot be sampled from this result");
      out.covariance(a, b) = v.get<double>();
    }
  }
  Eigen::MatrixXd lower;
  if (!inverse::CholeskyFactor(out.covariance, &lower))
    fail("covariance", "the block of the fitted parameters is not symmetric positive definite");
  return out;
}

}  // namespace ringsim::io
