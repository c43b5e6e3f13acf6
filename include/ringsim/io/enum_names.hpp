#pragma once
// The one place where enums that appear in problem files get their names
// (DESIGN.md: "Enums that appear in files have to/from-string functions in
// one place"). The loader, ToToml and docs/formats.md all use these tables.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "ringsim/contact/contact.hpp"
#include "ringsim/cycle/problem.hpp"
#include "ringsim/engine/engine.hpp"
#include "ringsim/film/profile.hpp"
#include "ringsim/lubricant/lubricant.hpp"
#include "ringsim/reynolds/options.hpp"
#include "ringsim/ring/structure_spec.hpp"

namespace ringsim::io {

/// [contact] model: the file-level name of ContactSpec::enabled.
enum class ContactModel { kGreenwoodTripp, kNone };
/// [solver] mode: the file-level name of CycleOptions::squeeze.
enum class CycleMode { kTransient, kQuasiStatic };

/// Specialised for every enum that appears in a problem file: `entries` maps
/// each enumerator to its file name, in the order the docs list them.
template <class E>
struct EnumNames;

template <class E>
using EnumEntry = std::pair<E, std::string_view>;

template <>
struct EnumNames<cycle::CylinderPressureSource> {
  using E = cycle::CylinderPressureSource;
  static constexpr std::array<EnumEntry<E>, 3> entries{
      {{E::kWiebe, "wiebe"}, {E::kTrace, "trace"}, {E::kConstant, "constant"}}};
};
template <>
struct EnumNames<engine::BelowRingModel> {
  using E = engine::BelowRingModel;
  static constexpr std::array<EnumEntry<E>, 3> entries{
      {{E::kFraction, "fraction"}, {E::kTrace, "trace"}, {E::kConstant, "constant"}}};
};
template <>
struct EnumNames<film::ProfileKind> {
  using E = film::ProfileKind;
  static constexpr std::array<EnumEntry<E>, 4> entries{{{E::kParabolic, "parabolic"},
                                                        {E::kAsymmetric, "asymmetric"},
                                                        {E::kTable, "table"},
                                                        {E::kBernstein, "bernstein"}}};
};
template <>
struct EnumNames<ContactModel> {
  using E = ContactModel;
  static constexpr std::array<EnumEntry<E>, 2> entries{
      {{E::kGreenwoodTripp, "greenwood_tripp"}, {E::kNone, "none"}}};
};
template <>
struct EnumNames<contact::GtFunctions> {
  using E = contact::GtFunctions;
  static constexpr std::array<EnumEntry<E>, 2> entries{
      {{E::kExact, "exact"}, {E::kSeedPolynomial, "seed_polynomial"}}};
};
template <>
struct EnumNames<contact::GtConvention> {
  using E = contact::GtConvention;
  static constexpr std::array<EnumEntry<E>, 2> entries{
      {{E::kGreenwoodTripp, "greenwood_tripp"}, {E::kSeed, "seed"}}};
};
template <>
struct EnumNames<lubricant::ViscosityModel> {
  using E = lubricant::ViscosityModel;
  static constexpr std::array<EnumEntry<E>, 3> entries{
      {{E::kHoupert, "houpert"}, {E::kBarus, "barus"}, {E::kIsoviscous, "isoviscous"}}};
};
template <>
struct EnumNames<lubricant::TemperatureLaw> {
  using E = lubricant::TemperatureLaw;
  static constexpr std::array<EnumEntry<E>, 2> entries{
      {{E::kWalther, "walther"}, {E::kVogel, "vogel"}}};
};
template <>
struct EnumNames<lubricant::DensityModel> {
  using E = lubricant::DensityModel;
  static constexpr std::array<EnumEntry<E>, 2> entries{
      {{E::kDowsonHigginson, "dowson_higginson"}, {E::kConstant, "constant"}}};
};
template <>
struct EnumNames<reynolds::Method> {
  using E = reynolds::Method;
  static constexpr std::array<EnumEntry<E>, 2> entries{{{E::kLcp, "lcp"}, {E::kSor, "sor"}}};
};
template <>
struct EnumNames<reynolds::Cavitation> {
  using E = reynolds::Cavitation;
  static constexpr std::array<EnumEntry<E>, 2> entries{
      {{E::kSwiftStieber, "swift_stieber"}, {E::kJfo, "jfo"}}};
};
template <>
struct EnumNames<cycle::FilmDimension> {
  using E = cycle::FilmDimension;
  static constexpr std::array<EnumEntry<E>, 2> entries{{{E::k1D, "1d"}, {E::k2D, "2d"}}};
};
template <>
struct EnumNames<reynolds::LinearSolver2D> {
  using E = reynolds::LinearSolver2D;
  static constexpr std::array<EnumEntry<E>, 2> entries{
      {{E::kLineBicgstab, "line_bicgstab"}, {E::kDirect, "direct"}}};
};
template <>
struct EnumNames<reynolds::Supply> {
  using E = reynolds::Supply;
  static constexpr std::array<EnumEntry<E>, 2> entries{{{E::kConstant, "constant"}, {E::kLiner, "liner"}}};
};
template <>
struct EnumNames<reynolds::Inlet> {
  using E = reynolds::Inlet;
  static constexpr std::array<EnumEntry<E>, 2> entries{{{E::kFlooded, "flooded"}, {E::kStarved, "starved"}}};
};
template <>
struct EnumNames<CycleMode> {
  using E = CycleMode;
  static constexpr std::array<EnumEntry<E>, 2> entries{
      {{E::kTransient, "transient"}, {E::kQuasiStatic, "quasi_static"}}};
};

template <>
struct EnumNames<ring::RingModel> {
  using E = ring::RingModel;
  static constexpr std::array<EnumEntry<E>, 2> entries{{{E::kRigid, "rigid"}, {E::kElastic, "elastic"}}};
};
template <>
struct EnumNames<ring::RingIntegrator> {
  using E = ring::RingIntegrator;
  static constexpr std::array<EnumEntry<E>, 2> entries{
      {{E::kNewmark, "newmark"}, {E::kQuasiStatic, "quasi_static"}}};
};

template <>
struct EnumNames<ring::GrooveModel> {
  using E = ring::GrooveModel;
  static constexpr std::array<EnumEntry<E>, 2> entries{{{E::kFlanks, "flanks"}, {E::kNone, "none"}}};
};

/// The file name of an enumerator ("" for a value outside the table).
template <class E>
constexpr std::string_view ToString(E value) {
  for (const auto& [e, name] : EnumNames<E>::entries)
    if (e == value) return name;
  return {};
}

/// The enumerator named `name` (exact, case-sensitive), or nullopt.
template <class E>
constexpr std::optional<E> FromString(std::string_view name) {
  for (const auto& [e, n] : EnumNames<E>::entries)
    if (n == name) return e;
  return std::nullopt;
}

/// The allowed names for messages and docs: "\"a\", \"b\", \"c\"".
template <class E>
std::string AllowedNames() {
  std::string out;
  for (const auto& entry : EnumNames<E>::entries) {
    if (!out.empty()) out += ", ";
    out += '"';
    out += entry.second;
    out += '"';
  }
  return out;
}

}  // namespace ringsim::io
