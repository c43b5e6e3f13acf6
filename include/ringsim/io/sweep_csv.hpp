#pragma once
// The rows of sweep.csv (docs/formats.md): index, the swept values, the
// cycle outputs, status and message. A row is formatted once, as text, and
// the checkpoint (sweep.partial.csv) holds those same lines, so a resumed
// sweep writes byte-for-byte what an uninterrupted one would.
#include <map>
#include <string>

#include "ringsim/inverse/sweep.hpp"

namespace ringsim::io {

/// The header line (with '\n'): index, the paths, the outputs with units.
std::string SweepCsvHeader(const inverse::SweepStudy& study);
/// The row of point `index` (with '\n'); numbers read back exactly.
std::string SweepCsvRow(const inverse::SweepStudy& study, int index, const inverse::SweepOutcome& outcome);

/// The finished rows of a checkpoint, by index. A missing file is empty;
/// a file with another header (another sweep) is an InputError; a last line
/// cut short by a kill is ignored (that point is run again).
std::map<int, std::string> ReadSweepPartial(const std::string& path, const inverse::SweepStudy& study);

/// Whether row `line` (from SweepCsvRow) is a failed point.
bool SweepRowFailed(const std::string& line);

}  // namespace ringsim::io
