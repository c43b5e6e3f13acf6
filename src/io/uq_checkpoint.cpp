// The UQ checkpoint: JSON lines (see header).
#include "ringsim/io/uq_checkpoint.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "ringsim/common/input_error.hpp"

namespace ringsim::io {

std::string UqCheckpointHeader(const inverse::UqDesign& design) {
  const nlohmann::json h = {{"ringsim_uq_checkpoint", 1},
                            {"paths", design.paths},
                            {"samples", design.base_samples},
                            {"runs", design.runs.size()}};
  return h.dump() + "\n";
}

std::string UqCheckpointLine(const inverse::UqDesign& design, int index, const inverse::SweepOutcome& o) {
  nlohmann::json j = {{"index", index},
                      {"inputs", design.runs.at(static_cast<std::size_t>(index))},
                      {"ok", o.ok},
                      {"message", o.message},
                      {"outputs", inverse::SweepOutputValues(o)}};
  if (index < design.base_samples && o.ok) {
    j["crank_deg"] = o.crank_deg;
    j["friction_N"] = o.friction_N;
    j["h_min_um"] = o.h_min_trace_um;
  }
  // dump() escapes control characters, so a line break in a message stays
  // inside its line.
  return j.dump() + "\n";
}

namespace {

inverse::SweepOutcome Decode(const nlohmann::json& j) {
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
  if (j.contains("crank_deg")) {
    o.crank_deg = j["crank_deg"].get<std::vector<double>>();
    o.friction_N = j.at("friction_N").get<std::vector<double>>();
    o.h_min_trace_um = j.at("h_min_um").get<std::vector<double>>();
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
    const std::string line = text.substr(at, end - at);
    at = end + 1;
    int index = -1;
    inverse::SweepOutcome o;
    try {
      const nlohmann::json j = nlohmann::json::parse(line);
      index = j.at("index").get<int>();
      if (index < 0 || static_cast<std::size_t>(index) >= design.runs.size())
        throw InputError(path, line_no, "index", "not a run of this study");
      // A run must carry the inputs it was run with: an edited [uq] makes a
      // stale checkpoint, which must not slip into the results.
      if (j.at("inputs").get<std::vector<double>>() != design.runs[static_cast<std::size_t>(index)])
        throw InputError(path, line_no, "inputs",
                         "differ from run " + std::to_string(index) + " of this study; remove the checkpoint");
      o = Decode(j);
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
