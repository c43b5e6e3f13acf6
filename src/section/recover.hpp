#pragma once
// Private to src/section: strains and stresses from the nodal displacements,
// and the reported extrema (docs/theory.md, "Stress recovery").
#include "ringsim/section/section.hpp"

namespace ringsim::section::detail {

/// Fills strain, stress, von Mises and the extrema of `res` from its
/// displacements.
void Recover(const SectionModel& model, SectionResult& res);

}  // namespace ringsim::section::detail
