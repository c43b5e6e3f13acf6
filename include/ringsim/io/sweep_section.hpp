#pragma once
// The [sweep] section of a problem file (docs/formats.md): a full-factorial
// grid of [[sweep.axis]] or a list of [[sweep.point]]. The problem loader
// skips the section; this reads and expands it, with every rejection an
// InputError `file:line: sweep.key: reason`.
#include "ringsim/inverse/sweep.hpp"
#include "ringsim/io/problem_document.hpp"

namespace ringsim::io {

/// Reads and checks the section against `document` (paths are real-valued
/// keys of the problem; each listed point builds).
inverse::SweepStudy ReadSweepSection(const ProblemDocument& document);

}  // namespace ringsim::io
