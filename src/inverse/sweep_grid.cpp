// Sweep grids: linear and logarithmic axes, and their full-factorial product.
#include <algorithm>
#include <cmath>

#include "ringsim/inverse/sweep.hpp"

namespace ringsim::inverse {

bool SweepOptions::IsValid(std::string* why) const {
  if (threads < 0) {
    if (why) *why = "threads must be ≥ 0 (0 = all cores)";
    return false;
  }
  return true;
}

std::vector<double> Linspace(double lower, double upper, int count) {
  std::vector<double> out;
  for (int i = 0; i < count; ++i)
    // The end points exactly as written, so a CSV column shows the user's bounds.
    out.push_back(i == count - 1 && count > 1 ? upper
                                              : lower + (upper - lower) * i / std::max(1, count - 1));
  return out;
}

std::vector<double> Logspace(double lower, double upper, int count) {
  std::vector<double> out = Linspace(std::log(lower), std::log(upper), count);
  for (double& v : out) v = std::exp(v);
  if (!out.empty()) out.front() = lower;
  if (count > 1) out.back() = upper;
  return out;
}

std::vector<std::vector<double>> FullFactorial(const std::vector<std::vector<double>>& axes) {
  std::vector<std::vector<double>> out{{}};
  for (const auto& axis : axes) {
    std::vector<std::vector<double>> next;
    for (const auto& head : out)
      for (double v : axis) {
        next.push_back(head);
        next.back().push_back(v);
      }
    out = std::move(next);
  }
  return axes.empty() ? std::vector<std::vector<double>>{} : out;
}

}  // namespace ringsim::inverse
