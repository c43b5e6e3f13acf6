#pragma once
// The [section] table of a problem file (docs/formats.md, "Cross-section
// analysis"): coating, materials, mesh, groove support and the load case of
// the ring cross-section FE (section module). The problem loader skips the
// table; ReadSectionSetup reads it, each rejection an InputError
// `file:line: section.key: reason`.
#include <string>

#include "ringsim/cycle/problem.hpp"
#include "ringsim/io/enum_names.hpp"
#include "ringsim/io/problem_document.hpp"
#include "ringsim/section/section.hpp"

namespace ringsim::io {

/// Where the face pressures come from: the simulated cycle at a crank angle
/// (gas, film and asperity pressure), or uniform pressures given in the file.
enum class SectionLoadSource { kSimulated, kPressures };

struct SectionSetup {
  section::SectionSpec spec;  ///< geometry from [engine] and [ring], the rest from [section]
  SectionLoadSource load = SectionLoadSource::kSimulated;
  double crank_deg = 345.0;        ///< crank angle of the simulated loads [°]
  bool tension_preload = true;     ///< add the ring tension as p_e on the back face
  section::SupportType support = section::SupportType::kHinge;
  double support_width_m = 0.0;    ///< groove-land contact from the back face [m] (default: radial width)
  bool lift_off = true;            ///< frictionless support as unilateral contact
  // load = "pressures": gauge pressures [Pa].
  double top_Pa = 0.0, back_Pa = 0.0, running_Pa = 0.0;
};

/// Reads and checks [section] of `document` for the ring of `problem`.
/// A document without [section] gets the defaults.
SectionSetup ReadSectionSetup(const ProblemDocument& document, const cycle::Problem& problem);

template <>
struct EnumNames<section::ElementType> {
  using E = section::ElementType;
  static constexpr std::array<EnumEntry<E>, 2> entries{{{E::kQuad8, "quad8"}, {E::kQuad4, "quad4"}}};
};
template <>
struct EnumNames<section::SupportType> {
  using E = section::SupportType;
  static constexpr std::array<EnumEntry<E>, 2> entries{
      {{E::kFrictionless, "frictionless"}, {E::kHinge, "hinge"}}};
};
template <>
struct EnumNames<SectionLoadSource> {
  using E = SectionLoadSource;
  static constexpr std::array<EnumEntry<E>, 2> entries{
      {{E::kSimulated, "simulated"}, {E::kPressures, "pressures"}}};
};

}  // namespace ringsim::io
