#pragma once
// The [study] section of a problem file (docs/formats.md): the ring models
// and engine speeds of the seed's rigid-vs-elastic study (`ringsim study`).
// The problem loader skips the section; this reads and checks it, every
// rejection an InputError `file:line: study.key: reason`.
#include "ringsim/inverse/ring_model_study.hpp"
#include "ringsim/io/problem_document.hpp"

namespace ringsim::io {

/// Reads and checks the section against `document`: every (model, speed)
/// run must build (e.g. the elastic ring needs [solver] conjunction = "2d").
inverse::RingModelStudy ReadRingModelStudySection(const ProblemDocument& document);

}  // namespace ringsim::io
