#include "toml_section.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace ringsim::io::detail {
namespace {

const char* TypeName(toml::node_type t) {
  switch (t) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a floating-point number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "nothing";
  }
}

// The text of one line (1-based) of `text`, without the newline.
std::string_view LineText(std::string_view text, std::uint32_t line) {
  std::size_t pos = 0;
  for (std::uint32_t i = 1; i < line; ++i) {
    pos = text.find('\n', pos);
    if (pos == std::string_view::npos) return {};
    ++pos;
  }
  const auto eol = text.find('\n', pos);
  return text.substr(pos, eol == std::string_view::npos ? std::string_view::npos : eol - pos);
}

}  // namespace

std::string TomlString(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

toml::table ParseToml(std::string_view text, const std::string& file_label) {
#if TOML_EXCEPTIONS
  try {
    return toml::parse(text, std::string_view(file_label));
  } catch (const toml::parse_error& e) {
    throw InputError(file_label, static_cast<int>(e.source().begin.line), "",
                     "TOML syntax error: " + std::string(e.description()));
  }
#else
  toml::parse_result parsed = toml::parse(text, std::string_view(file_label));
  if (!parsed)
    throw InputError(file_label, static_cast<int>(parsed.error().source().begin.line), "",
                     "TOML syntax error: " + std::string(parsed.error().description()));
  return std::move(parsed).table();
#endif
}

std::string FormatNumber(double value) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  if (ec != std::errc()) return "?";
  return std::string(buf, end);
}

double Unit::scale() const { return std::pow(10.0, pow10); }

namespace {
// [sign] digits [. digits] [e [sign] digits]; splits off the exponent.
bool SplitDecimal(const std::string& s, std::string* mantissa, long* exponent) {
  std::size_t i = 0, digits = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
  }
  if (digits == 0) return false;
  *mantissa = s.substr(0, i);
  *exponent = 0;
  if (i == s.size()) return true;
  if (s[i] != 'e' && s[i] != 'E') return false;
  const std::string exp = s.substr(i + 1);
  if (exp.empty()) return false;
  char* end = nullptr;
  *exponent = std::strtol(exp.c_str(), &end, 10);
  return *end == '\0' && std::abs(*exponent) < 100000;
}
}  // namespace

double ToSi(std::string_view text, double value, Unit unit) {
  std::string s;
  for (char c : text)
    if (c != '_') s += c;  // TOML digit separators
  std::string mantissa;
  long exponent = 0;
  if (unit.offset == 0.0 && SplitDecimal(s, &mantissa, &exponent) &&
      std::strtod(s.c_str(), nullptr) == value) {
    const std::string shifted = mantissa + "e" + std::to_string(exponent + unit.pow10);
    return std::strtod(shifted.c_str(), nullptr);
  }
  return value * unit.scale() + unit.offset;
}

std::string Pretty(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", value);
  return buf;
}

bool Range::Contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::Describe() const {
  const bool has_lo = lo > -1e300, has_hi = hi < 1e300;
  if (has_lo && has_hi)
    return std::string("must be in ") + (lo_open ? "(" : "[") + FormatNumber(lo) + ", " +
           FormatNumber(hi) + (hi_open ? ")" : "]");
  if (has_lo) return std::string("must be ") + (lo_open ? "> " : ">= ") + FormatNumber(lo);
  if (has_hi) return std::string("must be ") + (hi_open ? "< " : "<= ") + FormatNumber(hi);
  return "must be finite";
}

Section::Section(const Document& doc, const toml::table* table, std::string name, int line)
    : doc_(doc), table_(table), name_(std::move(name)), line_(line) {}

const toml::node* Section::Node(std::string_view key) const {
  return table_ ? table_->get(key) : nullptr;
}

bool Section::Has(std::string_view key) const { return Node(key) != nullptr; }

std::string Section::Path(std::string_view key) const {
  return name_.empty() ? std::string(key) : name_ + "." + std::string(key);
}

int Section::LineOf(std::string_view key) const {
  if (const toml::node* n = Node(key)) return static_cast<int>(n->source().begin.line);
  return line_;
}

std::string Section::Written(std::string_view key) const {
  const toml::node* n = Node(key);
  return n ? WrittenNode(*n) : "";
}

std::string Section::WrittenNode(const toml::node& node) const {
  const toml::node* n = &node;
  const auto& src = n->source();
  if (src.begin.line == src.end.line && src.begin.line > 0 && src.end.column > src.begin.column) {
    const std::string_view line = LineText(doc_.text, src.begin.line);
    // Columns count code points: walk UTF-8 to the byte offsets.
    auto byte_of = [&line](std::uint32_t column) {
      std::size_t byte = 0;
      for (std::uint32_t c = 1; c < column && byte < line.size(); ++c) {
        ++byte;
        while (byte < line.size() && (static_cast<unsigned char>(line[byte]) & 0xC0) == 0x80) ++byte;
      }
      return byte;
    };
    const std::size_t begin = byte_of(src.begin.column), end = byte_of(src.end.column);
    if (end > begin && end <= line.size()) return std::string(line.substr(begin, end - begin));
  }
  std::ostringstream out;
  n->visit([&out](auto&& v) { out << v; });
  return out.str();
}

void Section::Fail(std::string_view key, const std::string& reason) const {
  throw InputError(doc_.file, LineOf(key), Path(key), reason);
}

void Section::WrongType(std::string_view key, const char* expected) const {
  const toml::node* n = Node(key);
  std::string got = TypeName(n->type());
  if (n->is_value()) got += " (" + Written(key) + ")";
  Fail(key, std::string("expected ") + expected + ", got " + got);
}

void Section::CheckKeys(std::initializer_list<std::string_view> keys,
                        std::initializer_list<std::string_view> subsections) const {
  if (!table_) return;
  auto list = [](std::initializer_list<std::string_view> names) {
    std::string out;
    for (auto n : names) out += (out.empty() ? "" : ", ") + std::string(n);
    return out;
  };
  for (auto&& [k, node] : *table_) {
    const std::string_view key = k.str();
    bool known_key = false, known_sub = false;
    for (auto a : keys) known_key |= (a == key);
    for (auto a : subsections) known_sub |= (a == key);
    if (known_key || known_sub) continue;
    const int line = static_cast<int>(k.source().begin.line ? k.source().begin.line
                                                           : node.source().begin.line);
    const std::string where = name_.empty() ? "at the top level" : "in [" + name_ + "]";
    if (node.is_table()) {
      std::string reason = "unknown section [" + Path(key) + "]; ";
      if (name_.empty())
        reason += "allowed sections are " + list(subsections);
      else if (subsections.size() != 0)
        reason += "allowed sub-sections of [" + name_ + "] are " + list(subsections);
      else
        reason += "[" + name_ + "] has no sub-sections (its keys are " + list(keys) + ")";
      throw InputError(doc_.file, line, Path(key), reason);
    }
    std::string reason = "unknown key " + where + "; allowed keys are " + list(keys);
    if (subsections.size() != 0) reason += " (and the sections " + list(subsections) + ")";
    throw InputError(doc_.file, line, Path(key), reason);
  }
}

Section Section::Sub(std::string_view name) const {
  const toml::node* n = Node(name);
  if (n && !n->is_table()) WrongType(name, "a table (a [section])");
  const int line = n ? static_cast<int>(n->source().begin.line) : 0;
  return Section(doc_, n ? n->as_table() : nullptr, Path(name), line);
}

void Section::OnlyWhen(std::string_view key, bool used, const std::string& condition,
                       const std::string& current) const {
  if (!used && Has(key))
    Fail(key, "key '" + std::string(key) + "' is only used when " + condition + " (here " +
                  current + ")");
}

std::optional<double> Section::Number(std::string_view key, const Range& range) const {
  const toml::node* n = Node(key);
  if (!n) return std::nullopt;
  double v = 0.0;
  if (const auto* i = n->as_integer())
    v = static_cast<double>(i->get());
  else if (const auto* f = n->as_floating_point())
    v = f->get();
  else
    WrongType(key, "a number");
  if (!std::isfinite(v)) Fail(key, Written(key) + " must be finite");
  if (!range.Contains(v)) Fail(key, Written(key) + " " + range.Describe());
  return v;
}

std::optional<std::int64_t> Section::Integer(std::string_view key, std::int64_t min) const {
  const toml::node* n = Node(key);
  if (!n) return std::nullopt;
  const auto* i = n->as_integer();
  if (!i) WrongType(key, "an integer");
  const std::int64_t v = i->get();
  if (v < min) Fail(key, Written(key) + " must be >= " + std::to_string(min));
  if (v > std::numeric_limits<int>::max())
    Fail(key, Written(key) + " must be <= " + std::to_string(std::numeric_limits<int>::max()));
  return v;
}

std::optional<std::int64_t> Section::Integer(std::string_view key, std::int64_t min,
                                             std::int64_t max) const {
  const toml::node* n = Node(key);
  if (!n) return std::nullopt;
  const auto* i = n->as_integer();
  if (!i) WrongType(key, "an integer");
  const std::int64_t v = i->get();
  if (v < min || v > max)
    Fail(key, Written(key) + " must be in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return v;
}

std::optional<bool> Section::Bool(std::string_view key) const {
  const toml::node* n = Node(key);
  if (!n) return std::nullopt;
  const auto* b = n->as_boolean();
  if (!b) WrongType(key, "a boolean (true or false)");
  return b->get();
}

std::optional<std::string> Section::String(std::string_view key) const {
  const toml::node* n = Node(key);
  if (!n) return std::nullopt;
  const auto* s = n->as_string();
  if (!s) WrongType(key, "a string");
  return s->get();
}

std::string Section::MissingReason() const {
  if (present() || name_.empty()) return "missing required key";
  return "missing required key (the file has no [" + name_ + "] section)";
}

double Section::RequireNumber(std::string_view key, const Range& range) const {
  if (auto v = Number(key, range)) return *v;
  Fail(key, MissingReason());
}

std::string Section::RequireString(std::string_view key) const {
  if (auto v = String(key)) return *v;
  Fail(key, MissingReason());
}

bool Section::ReadSi(std::string_view key, Unit unit, const Range& range, double* si) const {
  const auto v = Number(key, range);
  if (!v) return false;
  *si = ToSi(Written(key), *v, unit);
  return true;
}

void Section::RequireSi(std::string_view key, Unit unit, const Range& range, double* si) const {
  *si = ToSi(Written(key), RequireNumber(key, range), unit);
}

void Section::RequireSiArray(std::string_view key, Unit unit, std::size_t min_size,
                             std::vector<double>* si, const Range& range) const {
  const toml::node* n = Node(key);
  if (!n) Fail(key, MissingReason());
  const toml::array* a = n->as_array();
  if (!a) WrongType(key, "an array of numbers");
  if (a->size() < min_size)
    Fail(key, Written(key) + " has " + std::to_string(a->size()) + " values; at least " +
                  std::to_string(min_size) + " are needed");
  si->clear();
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = (*a)[i];
    // Elements are named as ProblemDocument paths address them (0-based).
    const std::string element = Path(key) + "[" + std::to_string(i) + "]";
    const int line = static_cast<int>(e.source().begin.line);
    double v = 0.0;
    if (const auto* integer = e.as_integer())
      v = static_cast<double>(integer->get());
    else if (const auto* f = e.as_floating_point())
      v = f->get();
    else
      throw InputError(doc_.file, line, element, std::string("expected a number, got ") + TypeName(e.type()));
    if (!std::isfinite(v)) throw InputError(doc_.file, line, element, WrittenNode(e) + " must be finite");
    if (!range.Contains(v)) throw InputError(doc_.file, line, element, WrittenNode(e) + " " + range.Describe());
    si->push_back(ToSi(WrittenNode(e), v, unit));
  }
}

bool Section::ReadInt(std::string_view key, std::int64_t min, int* out) const {
  const auto v = Integer(key, min);
  if (!v) return false;
  *out = static_cast<int>(*v);
  return true;
}

bool Section::ReadInt(std::string_view key, std::int64_t min, std::int64_t max, int* out) const {
  const auto v = Integer(key, min, std::min<std::int64_t>(max, std::numeric_limits<int>::max()));
  if (!v) return false;
  *out = static_cast<int>(*v);
  return true;
}

bool Section::ReadBool(std::string_view key, bool* out) const {
  const auto v = Bool(key);
  if (!v) return false;
  *out = *v;
  return true;
}

}  // namespace ringsim::io::detail
