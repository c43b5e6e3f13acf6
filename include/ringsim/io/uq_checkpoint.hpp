#pragma once
// The checkpoint of `ringsim uq` (docs/formats.md, "UQ outputs"): one JSON
// line per finished run, in completion order, after a header line naming
// the study. Numbers are written in the shortest form that reads back to the
// same double, so a resumed study analyses exactly the outcomes an
// uninterrupted one would. Only base samples (block A) keep their traces:
// the bands are drawn from them.
#include <map>
#include <string>

#include "ringsim/inverse/uq.hpp"

namespace ringsim::io {

/// The header line (with '\n').
std::string UqCheckpointHeader(const inverse::UqDesign& design);
/// The line of run `index` (with '\n').
std::string UqCheckpointLine(const inverse::UqDesign& design, int index, const inverse::SweepOutcome& outcome);

/// The runs of a checkpoint file, by index. A missing or empty file is
/// empty; another study's header, or a run whose inputs differ from the
/// design's, is an InputError (file:line); a last line cut short by a kill
/// is ignored (that run is done again).
std::map<int, inverse::SweepOutcome> ReadUqCheckpoint(const std::string& path, const inverse::UqDesign& design);
/// The same from the text of a checkpoint (header and lines); `label`
/// names it in errors. What rank 0 decodes the other MPI ranks' runs with.
std::map<int, inverse::SweepOutcome> ParseUqCheckpoint(const std::string& text, const std::string& label,
                                                       const inverse::UqDesign& design);

}  // namespace ringsim::io
