#pragma once
// Measured friction traces (floating-liner rigs) that the simulator is
// compared with and calibrated against. Format: measurements/README.md, "File
// format" — a CSV read by io::CsvTable with the columns crank_deg, friction_N
// and optionally sigma_N, and `# key = value` metadata above the header.
// Every rejection is an InputError(file, line, column, reason) naming the
// value and the rule, e.g.
//   rig.csv:14: crank_deg: 45 does not exceed the previous row's 90; crank
//   angles must be strictly increasing
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace ringsim::io {

/// One cycle-averaged friction trace as read from its file. Units are those of
/// the column names (crank °, N); crank angles follow SPEC §1 (0° = TDC at the
/// start of intake, 360° = firing TDC) and friction_N has the sign of the
/// simulator's friction_N (force on the ring, + toward BDC).
struct FrictionTrace {
  std::string source_file;        ///< path or label as given to the loader
  std::vector<double> crank_deg;  ///< strictly increasing, within [0, 720] [°]
  std::vector<double> friction_N; ///< friction force on the ring, + toward BDC [N]
  std::vector<double> sigma_N;    ///< standard deviation per sample, > 0 [N]; empty if the file has none
  /// `# key = value` lines above the header, values as written (trimmed).
  std::map<std::string, std::string> metadata;
};

/// Reads and validates a friction trace file; errors name `path` as given.
FrictionTrace LoadFrictionTrace(const std::string& path);

/// Parses and validates friction trace CSV text; `file_label` names it in
/// errors and becomes FrictionTrace::source_file.
FrictionTrace ParseFrictionTrace(std::string_view text, const std::string& file_label);

/// The trace as a measurement CSV (the format above): metadata as
/// `# key = value` lines (then `comment` lines, each prefixed "# "), the
/// header, one row per sample; numbers in the shortest exact form.
std::string FrictionTraceCsv(const FrictionTrace& trace, const std::vector<std::string>& comment = {});

}  // namespace ringsim::io
