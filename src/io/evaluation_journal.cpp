// The evaluation journal (see header; format in docs/formats.md).
#include "ringsim/io/evaluation_journal.hpp"

#include <cctype>
#include <cerrno>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "ringsim/common/input_error.hpp"
#include "ringsim/io/problem_loader.hpp"
#include "toml_section.hpp"

namespace ringsim::io {
namespace {

namespace fs = std::filesystem;

constexpr const char* kMagic = "ringsim-journal 1";

std::string Hex64(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016" PRIx64, h);
  return buf;
}

// Splits at single spaces (the tokens never contain one).
std::vector<std::string_view> Tokens(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t at = 0;
  while (at <= s.size()) {
    const std::size_t end = s.find(' ', at);
    if (end == std::string_view::npos) {
      if (at < s.size()) out.push_back(s.substr(at));
      break;
    }
    if (end > at) out.push_back(s.substr(at, end - at));
    at = end + 1;
  }
  return out;
}

// Reads tokens in order; any failure makes ok false for good.
class Reader {
 public:
  explicit Reader(std::string_view s) : tokens_(Tokens(s)) {}
  bool ok() const { return ok_; }
  bool done() const { return at_ == tokens_.size(); }
  std::string_view Word() {
    if (at_ >= tokens_.size()) {
      ok_ = false;
      return {};
    }
    return tokens_[at_++];
  }
  double Double() {
    double v = 0.0;
    if (!DecodeDouble(Word(), &v)) ok_ = false;
    return v;
  }
  bool Bool() {
    const std::string_view w = Word();
    if (w != "0" && w != "1") ok_ = false;
    return w == "1";
  }
  std::size_t Count() {
    const std::string_view w = Word();
    std::size_t n = 0;
    if (w.empty() || w.size() > 9) ok_ = false;
    for (char c : w) {
      if (c < '0' || c > '9') ok_ = false;
      n = n * 10 + static_cast<std::size_t>(c - '0');
    }
    // A count can never exceed the tokens left (each item is ≥ 1 token).
    if (n > tokens_.size() - at_) ok_ = false;
    return ok_ ? n : 0;
  }
  std::vector<double> Doubles() {
    std::vector<double> v(Count());
    for (double& d : v) d = Double();
    return v;
  }
  std::string Text() { return DecodeText(Word()); }

 private:
  std::vector<std::string_view> tokens_;
  std::size_t at_ = 0;
  bool ok_ = true;
};

class Writer {
 public:
  Writer& Word(std::string_view w) {
    if (!s_.empty()) s_ += ' ';
    s_ += w;
    return *this;
  }
  Writer& Double(double v) { return Word(EncodeDouble(v)); }
  Writer& Bool(bool b) { return Word(b ? "1" : "0"); }
  Writer& Count(std::size_t n) { return Word(std::to_string(n)); }
  Writer& Doubles(const std::vector<double>& v) {
    Count(v.size());
    for (double d : v) Double(d);
    return *this;
  }
  Writer& Text(std::string_view t) { return Word(EncodeText(t)); }
  const std::string& str() const { return s_; }

 private:
  std::string s_;
};

// A TOML node in one canonical spelling (keys sorted, numbers exact), with
// the thread counts left out: the settings of a run, not of its layout.
void Canonical(const toml::node& node, std::string* out) {
  switch (node.type()) {
    case toml::node_type::table: {
      *out += '{';
      for (auto&& [key, value] : *node.as_table()) {
        if (key.str() == "threads" || key.str() == "fd_threads") continue;
        *out += EncodeText(key.str());
        *out += '=';
        Canonical(value, out);
        *out += ';';
      }
      *out += '}';
      break;
    }
    case toml::node_type::array: {
      *out += '[';
      for (auto&& element : *node.as_array()) {
        Canonical(element, out);
        *out += ',';
      }
      *out += ']';
      break;
    }
    case toml::node_type::string: *out += "s" + EncodeText(node.as_string()->get()); break;
    case toml::node_type::integer: *out += "i" + std::to_string(node.as_integer()->get()); break;
    case toml::node_type::floating_point: *out += "f" + EncodeDouble(node.as_floating_point()->get()); break;
    case toml::node_type::boolean: *out += node.as_boolean()->get() ? "T" : "F"; break;
    default: *out += "o" + std::to_string(static_cast<int>(node.type()));  // dates, times: never in these sections
  }
}

std::string SectionText(const ProblemDocument& document, const char* section) {
  const toml::table table = detail::ParseToml(document.text(), document.file_label());
  std::string out;
  if (const toml::node* n = table.get(section)) Canonical(*n, &out);
  return out;
}

std::string FileBytes(const std::string& path) {
  if (path.empty()) return {};
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return path + "\n" + s.str();
}

// A problem as the loader reads it: every key (defaults included, comments
// and layout not), and the bytes of the data files it reads.
std::string ProblemText(const ProblemDocument& document) {
  const cycle::Problem p = document.Build();
  std::string out;
  try {
    out = ToToml(p);
  } catch (const std::invalid_argument&) {
    out = document.text();  // a table not from a file: the text itself
  }
  out += FileBytes(p.data_files.cylinder_pressure_trace);
  out += FileBytes(p.data_files.below_ring_trace);
  out += FileBytes(p.data_files.profile_table);
  out += FileBytes(p.data_files.bore_table);
  return out;
}

void AppendHashed(std::uint64_t* h, std::string_view part) {
  *h = Fnv1a(part, *h);
  *h = Fnv1a("\x1f", *h);  // a separator: ("ab","c") ≠ ("a","bc")
}

}  // namespace

std::uint64_t Fnv1a(std::string_view bytes, std::uint64_t seed) {
  std::uint64_t h = seed;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string EncodeDouble(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

bool DecodeDouble(std::string_view token, double* v) {
  if (token.empty() || token.size() > 60) return false;
  const std::string s(token);
  errno = 0;
  char* end = nullptr;
  const double d = std::strtod(s.c_str(), &end);
  // ERANGE on a subnormal is not an error here: a hex float's bits are exact.
  if (end != s.c_str() + s.size()) return false;
  *v = d;
  return true;
}

std::string EncodeText(std::string_view text) {
  if (text.empty()) return "%";
  std::string out;
  for (unsigned char c : text) {
    if (c <= ' ' || c == '%' || c == 0x7f) {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string DecodeText(std::string_view token) {
  if (token == "%") return {};
  std::string out;
  for (std::size_t i = 0; i < token.size(); ++i) {
    if (token[i] == '%' && i + 2 < token.size() && std::isxdigit(static_cast<unsigned char>(token[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(token[i + 2]))) {
      const std::string hex(token.substr(i + 1, 2));
      out += static_cast<char>(std::strtol(hex.c_str(), nullptr, 16));
      i += 2;
    } else {
      out += token[i];
    }
  }
  return out;
}

JournalIdentity CalibrationJournalIdentity(const ProblemDocument& document, const CalibrationSetup& setup) {
  JournalIdentity id;
  id.kind = "calibrate";
  std::uint64_t h = Fnv1a("calibrate");
  AppendHashed(&h, ProblemText(document));
  for (const inverse::CalibrationTrace& t : setup.traces) {
    AppendHashed(&h, t.name);
    AppendHashed(&h, ProblemText(t.problem));
    Writer w;
    w.Doubles(t.measured.crank_deg).Doubles(t.measured.friction_N).Doubles(t.measured.sigma_N);
    AppendHashed(&h, w.str());
  }
  id.problem = Hex64(h);
  id.options = Hex64(Fnv1a(SectionText(document, "calibration"), Fnv1a("calibration")));
  return id;
}

JournalIdentity OptimisationJournalIdentity(const inverse::DesignProblem& problem) {
  JournalIdentity id;
  id.kind = "optimise";
  std::uint64_t h = Fnv1a("optimise");
  const std::vector<double> start = problem.parameters().initial_values();
  for (std::size_t k = 0; k < problem.study().points.size(); ++k)
    AppendHashed(&h, ProblemText(problem.PointDocument(start, k)));
  id.problem = Hex64(h);
  id.options = Hex64(Fnv1a(SectionText(problem.document(), "optimisation"), Fnv1a("optimisation")));
  return id;
}

std::string CalibrationJournalKey(std::size_t trace, const std::vector<double>& x) {
  Writer w;
  w.Word("t" + std::to_string(trace)).Doubles(x);
  return w.str();
}

std::string CalibrationJournalOutcome(const inverse::CalibrationSimulation& s) {
  Writer w;
  w.Double(s.seconds);
  if (s.failed) w.Word("failed").Text(s.failure);
  else w.Word("ok").Doubles(s.crank_deg).Doubles(s.friction_N);
  return w.str();
}

bool DecodeCalibrationOutcome(std::string_view outcome, inverse::CalibrationSimulation* s) {
  Reader r(outcome);
  s->seconds = r.Double();
  const std::string_view status = r.Word();
  s->failed = status == "failed";
  s->failure.clear();
  s->crank_deg.clear();
  s->friction_N.clear();
  if (s->failed) {
    s->failure = r.Text();
  } else {
    if (status != "ok") return false;
    s->crank_deg = r.Doubles();
    s->friction_N = r.Doubles();
    if (s->crank_deg.size() != s->friction_N.size()) return false;
  }
  return r.ok() && r.done();
}

std::string DesignJournalKey(const std::vector<double>& x) {
  Writer w;
  w.Word("x").Doubles(x);
  return w.str();
}

std::string DesignJournalOutcome(const inverse::DesignEvaluation& e, double seconds) {
  Writer w;
  w.Double(seconds).Bool(e.failed).Text(e.failure).Double(e.objective).Double(e.weighted_power_W);
  w.Bool(e.feasible).Doubles(e.design).Doubles(e.constraint_values).Doubles(e.g);
  w.Count(e.points.size());
  for (const inverse::PointMetrics& m : e.points) {
    w.Bool(m.failed).Text(m.failure).Double(m.mean_power_W).Double(m.fmep_Pa).Double(m.h_min_um);
    w.Double(m.asperity_load_max_N).Double(m.oil_flow_max_g_s).Double(m.oil_flow_mean_g_s);
    w.Double(m.tangential_tension_N).Double(m.seconds).Doubles(m.film_um);
  }
  return w.str();
}

bool DecodeDesignOutcome(std::string_view outcome, inverse::DesignEvaluation* e, double* seconds) {
  Reader r(outcome);
  *e = inverse::DesignEvaluation{};
  *seconds = r.Double();
  e->failed = r.Bool();
  e->failure = r.Text();
  e->objective = r.Double();
  e->weighted_power_W = r.Double();
  e->feasible = r.Bool();
  e->design = r.Doubles();
  e->constraint_values = r.Doubles();
  e->g = r.Doubles();
  e->points.resize(r.Count());
  for (inverse::PointMetrics& m : e->points) {
    m.failed = r.Bool();
    m.failure = r.Text();
    m.mean_power_W = r.Double();
    m.fmep_Pa = r.Double();
    m.h_min_um = r.Double();
    m.asperity_load_max_N = r.Double();
    m.oil_flow_max_g_s = r.Double();
    m.oil_flow_mean_g_s = r.Double();
    m.tangential_tension_N = r.Double();
    m.seconds = r.Double();
    m.film_um = r.Doubles();
  }
  return r.ok() && r.done();
}

EvaluationJournal::EvaluationJournal(std::string path, JournalIdentity identity, bool resume)
    : path_(std::move(path)) {
  const std::string header = std::string(kMagic) + "\nkind " + identity.kind + "\nproblem " + identity.problem +
                             "\noptions " + identity.options + "\n";
  std::error_code ec;
  std::string text;
  if (resume && fs::exists(path_, ec)) {
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw std::runtime_error(path_ + ": cannot read the journal");
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // An empty file is a journal killed before its header: start afresh.
  if (!text.empty()) {
    std::size_t at = 0;
    int line_no = 0;
    auto next_line = [&](std::string* line) {
      const std::size_t end = text.find('\n', at);
      if (end == std::string::npos) return false;
      *line = text.substr(at, end - at);
      at = end + 1;
      ++line_no;
      return true;
    };
    const char* const again = "; run without --resume to start afresh";
    std::string line;
    if (!next_line(&line) || line != kMagic)
      throw InputError(path_, 1, "", std::string("not a ringsim evaluation journal") + again);
    if (!next_line(&line) || line != "kind " + identity.kind)
      throw InputError(path_, 2, "kind",
                       "the journal is of another command (" + line + ", not " + identity.kind + ")" + again);
    if (!next_line(&line) || line != "problem " + identity.problem)
      throw InputError(path_, 3, "problem",
                       "the journal was written for another problem (the model inputs, their data files or the "
                       "measured traces differ)" + std::string(again));
    if (!next_line(&line) || line != "options " + identity.options)
      throw InputError(path_, 4, "options",
                       "the journal was written with other settings of the [" +
                           std::string(identity.kind == "calibrate" ? "calibration" : "optimisation") +
                           "] section" + again);
    for (;;) {
      const std::uintmax_t offset = at;
      if (!next_line(&line)) break;  // none left, or the last cut short by a kill
      const std::size_t t1 = line.find('\t');
      const std::size_t t2 = t1 == std::string::npos ? t1 : line.find('\t', t1 + 1);
      if (t2 == std::string::npos || line.size() - t2 - 1 != 16 ||
          Hex64(Fnv1a(std::string_view(line).substr(0, t2))) != line.substr(t2 + 1)) {
        at = offset;
        break;  // damaged: it and what follows are not used
      }
      lines_.push_back(Line{line.substr(0, t1), line.substr(t1 + 1, t2 - t1 - 1), offset});
    }
    recorded_ = lines_.size();
    if (at < text.size()) {
      // Drop the unusable tail now, so new lines follow the good ones.
      fs::resize_file(path_, at, ec);
      if (ec) throw std::runtime_error(path_ + ": cannot truncate the journal: " + ec.message());
    }
    OpenForAppend();
    return;
  }
  const fs::path target(path_);
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  out_.open(path_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error(path_ + ": cannot write the journal");
  out_ << header;
  out_.flush();
  if (!out_) throw std::runtime_error(path_ + ": cannot write the journal");
}

void EvaluationJournal::OpenForAppend() {
  out_.open(path_, std::ios::binary | std::ios::app);
  if (!out_) throw std::runtime_error(path_ + ": cannot append to the journal");
}

void EvaluationJournal::DropFrom(std::size_t line) {
  if (line >= lines_.size()) return;
  out_.close();
  std::error_code ec;
  fs::resize_file(path_, lines_[line].offset, ec);
  if (ec) throw std::runtime_error(path_ + ": cannot truncate the journal: " + ec.message());
  lines_.resize(line);
  diverged_ = true;
  OpenForAppend();
}

bool EvaluationJournal::Next(std::string_view key, std::string* outcome) {
  if (cursor_ >= lines_.size()) return false;
  if (lines_[cursor_].key != key) {
    DropFrom(cursor_);
    return false;
  }
  *outcome = std::move(lines_[cursor_].outcome);
  lines_[cursor_].outcome.clear();
  ++cursor_;
  return true;
}

void EvaluationJournal::Append(std::string_view key, std::string_view outcome) {
  DropFrom(cursor_);  // a line not asked for first: the rest no longer applies
  std::string line(key);
  line += '\t';
  line += outcome;
  const std::string sum = Hex64(Fnv1a(line));
  line += '\t';
  line += sum;
  line += '\n';
  out_.write(line.data(), static_cast<std::streamsize>(line.size()));
  out_.flush();
  if (!out_) throw std::runtime_error(path_ + ": cannot append to the journal");
}

void EvaluationJournal::Retire() {
  out_.close();
  std::error_code ec;
  fs::remove(path_, ec);
}

}  // namespace ringsim::io
