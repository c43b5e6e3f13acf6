#pragma once
// Internal to the lubricant module: e^y without a libm call, for the film
// solver's per-node viscosity (docs/theory.md, Lubricant, "Evaluation").
//
// y = (64 m + j) ln2/64 + r with k = 64 m + j = round(64 y/ln2), so
// |r| ≤ ln2/128; r is formed in two parts (ln2 split so that k·ln2_hi/64
// is exact for |k| < 2^21, as Cody & Waite 1980), e^r by its Taylor series
// to r^5 (remainder ≤ 4e-17 relative), 2^(j/64) from a 64-entry table and
// 2^m put into the exponent bits. Relative error ≤ 3e-16; the short
// polynomial keeps the dependency chain (the latency per node) short.
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

namespace ringsim::lubricant::detail {

inline const std::array<double, 64>& Exp2Sixty4ths() {
  static const std::array<double, 64> table = [] {
    std::array<double, 64> t{};
    for (int j = 0; j < 64; ++j) t[j] = std::exp2(j / 64.0);
    return t;
  }();
  return table;
}

/// e^y for y ∈ [−700, 700] (the caller clamps): normal results only.
inline double ExpKernel(double y, const std::array<double, 64>& exp2_table) {
  constexpr double k64OverLn2 = 92.33248261689366;                  // 64/ln2
  constexpr double kLn2Hi64 = 6.93147180369123816490e-01 / 64.0;    // 0x3FE62E42FEE00000 / 64
  constexpr double kLn2Lo64 = 1.90821492927058770002e-10 / 64.0;
  constexpr double kRound = 6755399441055744.0;                      // 1.5·2^52: round to nearest
  const double kd = (y * k64OverLn2 + kRound) - kRound;
  const double r = (y - kd * kLn2Hi64) - kd * kLn2Lo64;
  const double e = 1.0 + r * (1.0 + r * (0.5 + r * (1.0 / 6.0 + r * (1.0 / 24.0 + r * (1.0 / 120.0)))));
  const auto k = static_cast<std::int64_t>(kd);
  const double two_m = std::bit_cast<double>(static_cast<std::uint64_t>((k >> 6) + 1023) << 52);
  return exp2_table[k & 63] * e * two_m;
}

}  // namespace ringsim::lubricant::detail
