#pragma once
// File names of the study-section enums ([optimisation], [calibration], [uq]), in the one table of
// io/enum_names.hpp (kept in its own header so the design study adds to the
// table without editing it).
#include "ringsim/inverse/calibration.hpp"
#include "ringsim/inverse/design_study.hpp"
#include "ringsim/inverse/uq.hpp"
#include "ringsim/io/enum_names.hpp"

namespace ringsim::io {

template <>
struct EnumNames<inverse::DesignObjective> {
  using E = inverse::DesignObjective;
  static constexpr std::array<EnumEntry<E>, 2> entries{
      {{E::kMeanPower, "mean_power_W"}, {E::kFmep, "fmep_Pa"}}};
};
template <>
struct EnumNames<inverse::DesignQuantity> {
  using E = inverse::DesignQuantity;
  static constexpr std::array<EnumEntry<E>, 5> entries{{{E::kFilmMin, "h_min_um"},
                                                        {E::kAsperityLoadMax, "asperity_load_max_N"},
                                                        {E::kOilFlowMax, "oil_flow_max_g_s"},
                                                        {E::kOilFlowMean, "oil_flow_mean_g_s"},
                                                        {E::kTension, "tangential_tension_N"}}};
};
template <>
struct EnumNames<inverse::FilmAggregate> {
  using E = inverse::FilmAggregate;
  static constexpr std::array<EnumEntry<E>, 3> entries{
      {{E::kAuto, "auto"}, {E::kMin, "min"}, {E::kKs, "ks"}}};
};
template <>
struct EnumNames<inverse::FiniteDifference> {
  using E = inverse::FiniteDifference;
  static constexpr std::array<EnumEntry<E>, 2> entries{
      {{E::kForward, "forward"}, {E::kCentral, "central"}}};
};

// [calibration] loss = …
template <>
struct EnumNames<inverse::RobustLoss> {
  using E = inverse::RobustLoss;
  static constexpr std::array<EnumEntry<E>, 4> entries{
      {{E::kNone, "none"}, {E::kHuber, "huber"}, {E::kCauchy, "cauchy"}, {E::kSoftL1, "soft_l1"}}};
};

// [calibration] trust_region = …
template <>
struct EnumNames<inverse::TrustRegion> {
  using E = inverse::TrustRegion;
  static constexpr std::array<EnumEntry<E>, 2> entries{
      {{E::kLevenbergMarquardt, "levenberg_marquardt"}, {E::kDogleg, "dogleg"}}};
};

// [uq] sampler = …
template <>
struct EnumNames<inverse::Sampler> {
  using E = inverse::Sampler;
  static constexpr std::array<EnumEntry<E>, 3> entries{
      {{E::kMonteCarlo, "monte_carlo"}, {E::kLatinHypercube, "latin_hypercube"}, {E::kSobol, "sobol"}}};
};

// [[uq.input]] distribution = …
template <>
struct EnumNames<inverse::DistributionKind> {
  using E = inverse::DistributionKind;
  static constexpr std::array<EnumEntry<E>, 4> entries{{{E::kNormal, "normal"},
                                                        {E::kLognormal, "lognormal"},
                                                        {E::kUniform, "uniform"},
                                                        {E::kTriangular, "triangular"}}};
};

}  // namespace ringsim::io
