#pragma once
// The [uq] section of a problem file (docs/formats.md): sampler, seed,
// samples, Sobol' indices, and the inputs: [[uq.input]] distributions and/or
// `from_calibration`, the normal of a calibration result. The problem loader
// skips the section; this reads and checks it, every rejection an InputError
// `file:line: uq.key: reason`.
#include "ringsim/inverse/uq.hpp"
#include "ringsim/io/problem_document.hpp"

namespace ringsim::io {

/// Reads and checks the section against `document`: paths are real-valued
/// keys of the problem, each once; the problem builds with every input at
/// its mean. `from_calibration` is relative to the problem file's folder.
inverse::UqStudy ReadUqSection(const ProblemDocument& document);

}  // namespace ringsim::io
