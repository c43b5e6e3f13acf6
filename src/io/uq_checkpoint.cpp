// The UQ checkpoint: JSON lines (see header).
#include "ringsim/io/uq_checkpoint.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string_view>
#include <nlohmann/json.hpp>

#include "ringsim/common/input_error.hpp"

namespace ringsim::io {

namespace {

// A trace as 16 hex digits per value: the IEEE-754 bit pattern, most
// significant digit first. Exact by construction and about ten times faster
// to write and read than decimal shortest-round-trip text, which made the
// traces the bulk of the MPI gather's cost (issue 8: < 1 % of a sample).
// They end the line, after the rest of its object (UqCheckpointLine).
std::string EncodeTrace(const std::vector<double>& values) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out(16 * values.size(), '0');
  char* at = out.data();
  for (const double v : values) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    for (int d = 15; d >= 0; --d, bits >>= 4) at[d] = kDigits[bits & 0xF];
    at += 16;
  }
  return out;
}

int HexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  throw std::runtime_error(std::string("a trace holds '") + c + "', not a hex digit");
}

std::vector<double> DecodeTrace(std::string_view text) {
  if (text.size() % 16 != 0) throw std::runtime_error("a trace's length is not a multiple of 16 hex digits");
  std::vector<double> values(text.size() / 16);
  const char* at = text.data();
  for (double& v : values) {
    std::uint64_t bits = 0;
    for (int d = 0; d < 16; ++d) bits = (bits << 4) | static_cast<std::uint64_t>(HexDigit(at[d]));
    std::memcpy(&v, &bits, sizeof v);
    at += 16;
  }
  return values;
}

// The names of the traces, in the order they end a base sample's line.
constexpr const char* kTraceKeys[] = {"crank_deg", "friction_N", "h_min_um"};

// Splits a line into its JSON object less the traces, and the traces
// (none when the line has none): the inverse of UqCheckpointLine's splice.
std::string SplitTraces(std::string_view line, std::vector<std::vector<double>>& traces) {
  traces.clear();
  const std::string first = std::string(",\"") + kTraceKeys[0] + "\":\"";
  const std::size_t start = line.find(first);
  if (start == std::string_view::npos) return std::string(line);
  std::size_t at = start;
  for (const char* key : kTraceKeys) {
    const std::string opening = std::string(",\"") + key + "\":\"";
    if (line.compare(at, opening.size(), opening) != 0)
      throw std::runtime_error(std::string("expected the trace \"") + key + "\" here");
    at += opening.size();
    const std::size_t end = line.find('"', at);
    if (end == std::string_view::npos) throw std::runtime_error(std::string("the trace \"") + key + "\" is cut short");
    traces.push_back(DecodeTrace(line.substr(at, end - at)));
    at = end + 1;
  }
  if (line.substr(at) != "}") throw std::runtime_error("text after the traces");
  return std::string(line.substr(0, start)) + "}";
}

}  // namespace

std::string UqCheckpointHeader(const inverse::UqDesign& design) {
  const nlohmann::json h = {{"ringsim_uq_checkpoint", 2},
                            {"paths", design.paths},
                            {"samples", design.base_samples},
                            {"runs", design.runs.size()}};
  return h.dump() + "\n";
}

std::string UqCheckpointLine(const inverse::UqDesign& design, int index, const inverse::SweepOutcome& o) {
  const nlohmann::json j = {{"index", index},
                            {"inputs", design.runs.at(static_cast<std::size_t>(index))},
                            {"ok", o.ok},
                            {"message", o.message},
                            {"outputs", inverse::SweepOutputValues(o)}};
  // dump() escapes control characters, so a line break in a message stays
  // inside its line.
  std::string line = j.dump();
  if (index < design.base_samples && o.ok) {
    // The traces are spliced in after the rest, not passed through the JSON
    // library: hex digits need no escaping, and its per-character string
    // handling was most of the gather's cost. The line stays one JSON object.
    line.pop_back();  // its closing brace
    const std::vector<double>* traces[] = {&o.crank_deg, &o.friction_N, &o.h_min_trace_um};
    for (int t = 0; t < 3; ++t) line += std::string(",\"") + kTraceKeys[t] + "\":\"" + EncodeTrace(*traces[t]) + "\"";
    line += '}';
  }
  return line + "\n";
}

namespace {

inverse::SweepOutcome Decode(const nlohmann::json& j, std::vector<std::vector<double>>& traces) {
  inverse::SweepOutcome o;
  o.ok = j.at("ok").get<bool>();
  o.message = j.at("message").get<std::string>();
  const auto v = j.at("outputs").get<std::vector<double>>();
  if (v.size() != inverse::SweepOutputNames().size()) throw std::runtime_error("wrong number of outputs");
  // SweepOutputValues order.
  o.cycle_mean_power_W = v[0];
  o.fmep_Pa = v[1];
  for (std::size_t s = 0; s < o.h_min_um.size(); ++s) o.h_min_um[s] = v[2 + s];
  o.asperity_load_max_N = v[6];
  o.oil_flow_max_g_s = v[7];
  if (!traces.empty()) {
    o.crank_deg = std::move(traces[0]);
    o.friction_N = std::move(traces[1]);
    o.h_min_trace_um = std::move(traces[2]);
  }
  return o;
}

}  // namespace

std::map<int, inverse::SweepOutcome> ReadUqCheckpoint(const std::string& path, const inverse::UqDesign& design) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return ParseUqCheckpoint(text, path, design);
}

std::map<int, inverse::SweepOutcome> ParseUqCheckpoint(const std::string& text, const std::string& path,
                                                       const inverse::UqDesign& design) {
  std::map<int, inverse::SweepOutcome> out;
  if (text.empty()) return out;
  const std::string header = UqCheckpointHeader(design);
  if (text.compare(0, header.size(), header) != 0)
    throw InputError(path, 1, "", "this checkpoint is of another study (its header differs); remove it or run "
                                  "without --resume");
  std::size_t at = header.size();
  int line_no = 1;
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    ++line_no;
    if (end == std::string::npos) break;  // cut short by a kill: run it again
    const std::string_view line = std::string_view(text).substr(at, end - at);
    at = end + 1;
    int index = -1;
    inverse::SweepOutcome o;
    try {
      std::vector<std::vector<double>> traces;
      const nlohmann::json j = nlohmann::json::parse(SplitTraces(line, traces));
      index = j.at("index").get<int>();
      if (index < 0 || static_cast<std::size_t>(index) >= design.runs.size())
        throw InputError(path, line_no, "index", "not a run of this study");
      // A run must carry the inputs it was run with: an edited [uq] makes a
      // stale checkpoint, which must not slip into the results.
      if (j.at("inputs").get<std::vector<double>>() != design.runs[static_cast<std::size_t>(index)])
        throw InputError(path, line_no, "inputs",
                         "differ from run " + std::to_string(index) + " of this study; remove the checkpoint");
      o = Decode(j, traces);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw InputError(path, line_no, "", std::string("not a checkpoint line: ") + e.what());
    }
    out[index] = std::move(o);
  }
  return out;
}

}  // namespace ringsim::io
