#pragma once
// A problem file as text that can be edited key by key (DESIGN.md: the
// ParameterSet paths are the problem-file keys). Editing replaces the value
// in place and keeps everything else (comments, layout, the other keys), so
//  - the calibrated/optimised problem written back is the user's own file
//    with only the fitted numbers changed, and
//  - a value that breaks a rule is reported by the loader at the line where
//    it now stands, with the value as it was set.
// Values are in file units (the unit in the key name): `ring.face_width_mm`
// is set in mm. A path may address one element of an array of numbers,
// 0-based: `ring.profile.bernstein_um[2]` is the coefficient c_2.
#include <memory>
#include <string>
#include <string_view>

#include "ringsim/cycle/problem.hpp"

namespace ringsim::io {

class ProblemDocument {
 public:
  /// Reads a problem file; relative data paths stay relative to its folder.
  static ProblemDocument Load(const std::string& path);
  /// `file_label` names the text in errors; `base_dir` resolves data paths.
  static ProblemDocument FromText(std::string text, std::string file_label, std::string base_dir);

  /// The value of a numeric key in file units: as written, or the default
  /// the loader uses when the key is absent. InputError when `path` is not a
  /// numeric key of this problem (unknown, of another model, or not a number).
  double Number(std::string_view path) const;
  /// Whether `path` is an integer-valued key (solver.nodes, …).
  bool IsInteger(std::string_view path) const;
  /// Sets a numeric key (file units); a key the file omits is added to its
  /// section. Non-finite values are an InputError naming the key.
  void SetNumber(std::string_view path, double file_value);
  /// Sets any key to a TOML literal ("1500", "\"trace\"", "true"), for
  /// operating-point overrides. The key must be one of format 1's keys for
  /// the models the document selects after the edit (checked by Build).
  void SetLiteral(std::string_view path, const std::string& toml_literal);

  /// The problem the text describes now, validated by the loader.
  cycle::Problem Build() const;

  /// Whether the text writes `path` (a key or a section, e.g. "calibration").
  bool Has(std::string_view path) const;

  /// The text to save into folder `target_dir` ("" = the current folder):
  /// every relative data-file path (cylinder_pressure.file, below_ring.file,
  /// ring.profile.file, and calibration.trace[i].file / .problem) is
  /// rewritten relative to `target_dir`, so the saved
  /// file reads the same CSV files as this document; absolute paths and the
  /// rest of the text are unchanged. What optimum.toml and calibrated.toml hold.
  std::string TextFor(const std::string& target_dir) const;

  const std::string& text() const { return text_; }
  const std::string& file_label() const { return file_label_; }
  const std::string& base_dir() const { return base_dir_; }

 private:
  ProblemDocument(std::string text, std::string file_label, std::string base_dir);
  // Replaces the value of `path` by `literal`, or inserts `key = literal`.
  void Splice(std::string_view path, const std::string& literal);

  std::string text_;
  std::string file_label_;
  std::string base_dir_;
};

}  // namespace ringsim::io
