#pragma once
// Private to src/io: [ring] model and the optional [ring.structure] table
// (docs/formats.md, "[ring.structure]") → ring::RingStructureSpec.
#include "ringsim/ring/structure_spec.hpp"
#include "toml_section.hpp"

namespace ringsim::io::detail {

/// Reads `model` of `ring` (the [ring] section) and its sub-table `structure`.
/// Unknown keys, wrong types and out-of-range values are InputErrors;
/// `radial_width_m` ([ring] radial_width_mm, SI) bounds the flank contact width.
void ReadRingStructure(const Section& ring, double radial_width_m, ring::RingStructureSpec* spec);

}  // namespace ringsim::io::detail
