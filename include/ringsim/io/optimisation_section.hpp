#pragma once
// The [optimisation] section of a problem file (docs/formats.md): design
// variables, operating points, objective, constraints and NLopt settings.
// The problem loader skips the section; this reads it, with every rejection
// an InputError `file:line: optimisation.key: reason`.
#include "ringsim/inverse/design_study.hpp"
#include "ringsim/io/problem_document.hpp"

namespace ringsim::io {

/// Reads and checks the section against `document` (variable paths are
/// numeric keys of the problem; operating-point overrides build).
inverse::DesignStudy ReadOptimisationSection(const ProblemDocument& document);

}  // namespace ringsim::io
