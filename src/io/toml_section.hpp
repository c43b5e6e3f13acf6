#pragma once
// Private to src/io: typed, checked access to one section of a TOML problem
// file. Every failure is an InputError(file, line, "section.key", reason)
// with the value as written in the file. toml++ stays out of public headers.
#include <toml++/toml.h>

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ringsim/common/input_error.hpp"
#include "ringsim/io/enum_names.hpp"

namespace ringsim::io::detail {

/// Parses TOML text; a syntax error is an InputError at its line, named by `file_label`.
toml::table ParseToml(std::string_view text, const std::string& file_label);

/// Shortest text that reads back to the same double ("0.5", "1e-10", "44.45").
std::string FormatNumber(double value);
/// A computed number for messages, 6 significant digits ("44.45", "0.001").
std::string Pretty(double value);
/// `s` as a TOML basic string, quoted and escaped ("data/p.csv" → "\"data/p.csv\"").
std::string TomlString(std::string_view s);

/// A unit conversion to SI: si = file · 10^pow10 + offset.
struct Unit {
  int pow10 = 0;
  double offset = 0.0;
  double scale() const;
};
inline constexpr Unit kSame{0, 0.0};
inline constexpr Unit kMilli{-3, 0.0};    // mm → m, mPa·s → Pa·s
inline constexpr Unit kMicro{-6, 0.0};    // µm → m, cSt → m²/s
inline constexpr Unit kNano{-9, 0.0};     // nm → m
inline constexpr Unit kBar{5, 0.0};       // bar → Pa
inline constexpr Unit kKilo{3, 0.0};      // kPa → Pa
inline constexpr Unit kMega{6, 0.0};      // MPa → Pa
inline constexpr Unit kGiga{9, 0.0};      // GPa → Pa
inline constexpr Unit kPerGiga{-9, 0.0};  // 1/GPa → 1/Pa
inline constexpr Unit kCelsius{0, 273.15};  // °C → K

/// The SI value of a number written as `text` in `unit`. A plain decimal
/// is shifted by the power of ten in the text ("1.7" GPa⁻¹ → strtod("1.7e-9"))
/// so the result is the double nearest to the decimal quantity, the same as
/// the literal 1.7e-9 in C++; other forms (offsets, hex integers) multiply.
double ToSi(std::string_view text, double value, Unit unit);

/// An allowed range of a value in file units, e.g. [0, 0.5) or > 0.
struct Range {
  double lo = -1e308;
  double hi = 1e308;
  bool lo_open = false;
  bool hi_open = false;
  bool Contains(double v) const;
  std::string Describe() const;  // "must be > 0", "must be in [0, 0.5)"
};
inline constexpr Range kAnyValue{};
inline constexpr Range kPositive{0.0, 1e308, true, false};
inline constexpr Range kNonNegative{0.0, 1e308, false, false};
inline constexpr Range kUnitInterval{0.0, 1.0, false, false};
inline constexpr Range kPoisson{0.0, 0.5, false, true};
inline constexpr Range kAboveAbsoluteZeroC{-273.15, 1e308, true, false};

struct Document {
  std::string file;       ///< file label for messages
  std::string_view text;  ///< the TOML text (for values as written)
};

class Section {
 public:
  /// `table` may be null (the section is absent); `name` is the dotted path
  /// ("" for the top level); `line` the header line (0 when absent).
  Section(const Document& doc, const toml::table* table, std::string name, int line);

  bool present() const { return table_ != nullptr; }
  const std::string& name() const { return name_; }
  int line() const { return line_; }
  bool Has(std::string_view key) const;
  std::string Path(std::string_view key) const;  ///< "section.key"
  int LineOf(std::string_view key) const;        ///< key line, or the header line
  /// The value of `key` as written in the file (e.g. "0.50", "\"sor\"").
  std::string Written(std::string_view key) const;
  /// A node of this section's document (e.g. an array element) as written.
  std::string WrittenNode(const toml::node& node) const;
  [[noreturn]] void Fail(std::string_view key, const std::string& reason) const;

  /// Every key must be in `keys`, every sub-table in `subsections`.
  void CheckKeys(std::initializer_list<std::string_view> keys,
                 std::initializer_list<std::string_view> subsections = {}) const;
  /// The sub-section `name` (absent → a Section with no table). A key of that
  /// name that is not a table is a type error.
  Section Sub(std::string_view name) const;
  /// A key that belongs to another model is an error when present.
  void OnlyWhen(std::string_view key, bool used, const std::string& condition,
                const std::string& current) const;

  // Typed getters in file units; nullopt when absent. A wrong type throws.
  // Integers are accepted where floating-point numbers are expected.
  std::optional<double> Number(std::string_view key, const Range& range = kAnyValue) const;
  std::optional<std::int64_t> Integer(std::string_view key, std::int64_t min) const;
  /// An integer in [min, max]; out of range → "N must be in [min, max]".
  std::optional<std::int64_t> Integer(std::string_view key, std::int64_t min, std::int64_t max) const;
  std::optional<bool> Bool(std::string_view key) const;
  std::optional<std::string> String(std::string_view key) const;
  template <class E>
  std::optional<E> Enum(std::string_view key) const {
    const auto text = String(key);
    if (!text) return std::nullopt;
    if (auto e = FromString<E>(*text)) return e;
    Fail(key, "unknown value \"" + *text + "\"; allowed values are " + AllowedNames<E>());
  }

  /// Missing → InputError "missing required key".
  double RequireNumber(std::string_view key, const Range& range = kAnyValue) const;
  std::string RequireString(std::string_view key) const;

  /// If present: check the range in file units, then si = value·scale + offset.
  /// Returns whether the key was present.
  bool ReadSi(std::string_view key, Unit unit, const Range& range, double* si) const;
  void RequireSi(std::string_view key, Unit unit, const Range& range, double* si) const;
  /// A required array of at least `min_size` finite numbers, each → SI;
  /// an element's error names it as `section.key[i]` (0-based) at its line.
  void RequireSiArray(std::string_view key, Unit unit, std::size_t min_size,
                      std::vector<double>* si, const Range& range = kAnyValue) const;
  bool ReadInt(std::string_view key, std::int64_t min, int* out) const;
  bool ReadInt(std::string_view key, std::int64_t min, std::int64_t max, int* out) const;
  bool ReadBool(std::string_view key, bool* out) const;
  template <class E>
  bool ReadEnum(std::string_view key, E* out) const {
    if (auto e = Enum<E>(key)) {
      *out = *e;
      return true;
    }
    return false;
  }

 private:
  const toml::node* Node(std::string_view key) const;
  std::string MissingReason() const;
  [[noreturn]] void WrongType(std::string_view key, const char* expected) const;

  const Document& doc_;
  const toml::table* table_;
  std::string name_;
  int line_;
};

}  // namespace ringsim::io::detail
