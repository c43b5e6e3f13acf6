// ProblemDocument: in-place edits keep the file, set the numbers, and let the
// loader report a broken rule at the edited line.
#include "ringsim/io/problem_document.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "ringsim/io/atomic_file.hpp"
#include "ringsim/io/problem_loader.hpp"

#include "io_test_util.hpp"

namespace ringsim::io {
namespace {

using testing::ExpectInputError;
using testing::kMinimal;

ProblemDocument Minimal() { return ProblemDocument::FromText(kMinimal, "min.toml", ""); }

TEST(ProblemDocument, ReadsWrittenAndDefaultedNumbers) {
  const ProblemDocument doc = Minimal();
  EXPECT_EQ(doc.Number("ring.tangential_tension_N"), 12.0);
  EXPECT_EQ(doc.Number("engine.speed_rpm"), 1500.0);
  // Absent from the file: the loader's default (ContactSpec, seed value).
  EXPECT_GT(doc.Number("contact.eyring_stress_MPa"), 0.0);
  EXPECT_TRUE(doc.IsInteger("solver.nodes"));
  EXPECT_FALSE(doc.IsInteger("ring.face_width_mm"));
  // Written as 12, still a real-valued key (the schema decides).
  EXPECT_FALSE(doc.IsInteger("ring.tangential_tension_N"));
}

TEST(ProblemDocument, SetReplacesTheValueInPlace) {
  ProblemDocument doc = Minimal();
  doc.SetNumber("ring.tangential_tension_N", 9.5);
  EXPECT_EQ(doc.Number("ring.tangential_tension_N"), 9.5);
  EXPECT_NE(doc.text().find("tangential_tension_N = 9.5\n"), std::string::npos) << doc.text();
  EXPECT_EQ(doc.Build().ring.tangential_tension_N, 9.5);
  // Everything else is untouched: only that line differs.
  EXPECT_EQ(testing::Replace(kMinimal, "tangential_tension_N = 12", "tangential_tension_N = 9.5"),
            doc.text());
}

TEST(ProblemDocument, SetKeepsCommentsAndHandlesUnicodeBeforeTheValue) {
  const std::string text = testing::Replace(kMinimal, "face_width_mm = 1.2\n",
                                            "\"face_width_mm\" = 1.2  # µm-scale comment ±\n");
  ProblemDocument doc = ProblemDocument::FromText("# é ü µ\n" + text, "u.toml", "");
  doc.SetNumber("ring.face_width_mm", 1.5);
  EXPECT_NE(doc.text().find("\"face_width_mm\" = 1.5  # µm-scale comment ±\n"), std::string::npos)
      << doc.text();
  EXPECT_DOUBLE_EQ(doc.Build().ring.face_width_m, 1.5e-3);
}

TEST(ProblemDocument, SetAddsAMissingKeyToItsSection) {
  ProblemDocument doc = Minimal();
  doc.SetNumber("ring.radial_width_mm", 3.5);  // [ring] exists, key absent
  doc.SetNumber("contact.eyring_stress_MPa", 2.5);  // no [contact] section
  doc.SetNumber("ring.profile.offset_um", 1.25);
  const cycle::Problem p = doc.Build();
  EXPECT_DOUBLE_EQ(p.ring.radial_width_m, 3.5e-3);
  EXPECT_DOUBLE_EQ(p.contact.eyring_stress_Pa, 2.5e6);
  EXPECT_DOUBLE_EQ(p.ring.profile.offset_m, 1.25e-6);
  // Numbers already there did not move.
  EXPECT_EQ(p.ring.tangential_tension_N, 12.0);
}

TEST(ProblemDocument, UnknownOrNonNumericKeysAreRejected) {
  ProblemDocument doc = Minimal();
  ExpectInputError([&] { (void)doc.Number("ring.no_such_key"); }, 0,
                   {"min.toml", "ring.no_such_key", "is not a key of this problem"});
  ExpectInputError([&] { doc.SetNumber("solver.method", 1.0); }, -1,
                   {"solver.method", "is not a number"});
  ExpectInputError([&] { doc.SetNumber("ring.face_width_mm", std::nan("")); }, 0,
                   {"ring.face_width_mm", "nan is not a finite number"});
}

TEST(ProblemDocument, ABrokenRuleIsReportedAtTheEditedLine) {
  ProblemDocument doc = Minimal();
  doc.SetNumber("ring.face_width_mm", -1.0);
  ExpectInputError([&] { (void)doc.Build(); }, 8, {"min.toml:8", "ring.face_width_mm", "-1"});
}

TEST(ProblemDocument, LiteralOverridesForOperatingPoints) {
  ProblemDocument doc = Minimal();
  doc.SetLiteral("engine.speed_rpm", "2000");
  doc.SetLiteral("solver.method", "\"sor\"");
  const cycle::Problem p = doc.Build();
  EXPECT_EQ(p.engine.speed_rpm, 2000.0);
  EXPECT_EQ(p.reynolds.method, reynolds::Method::kSor);
}

TEST(ProblemDocument, AnArrayElementIsANumberKey) {
  const std::string text = testing::Replace(kMinimal, "crown_height_um = 10\n",
                                            "type = \"bernstein\"\nbernstein_um = [10, -10, 10]  # c\n");
  ProblemDocument doc = ProblemDocument::FromText(text, "b.toml", "");
  EXPECT_EQ(doc.Number("ring.profile.bernstein_um[0]"), 10.0);
  EXPECT_EQ(doc.Number("ring.profile.bernstein_um[1]"), -10.0);
  EXPECT_FALSE(doc.IsInteger("ring.profile.bernstein_um[2]"));
  doc.SetNumber("ring.profile.bernstein_um[1]", -7.5);
  EXPECT_EQ(doc.text(), testing::Replace(text, "[10, -10, 10]", "[10, -7.5, 10]"));
  EXPECT_EQ(doc.Build().ring.profile.bernstein_m[1], -7.5e-6);
  ExpectInputError([&] { (void)doc.Number("ring.profile.bernstein_um[3]"); }, 12,
                   {"ring.profile.bernstein_um[3]", "is not an element of ring.profile.bernstein_um",
                    "has 3 values (indices 0 to 2)"});
  ExpectInputError([&] { doc.SetLiteral("ring.profile.bernstein_um[3]", "1"); }, 12,
                   {"ring.profile.bernstein_um[3]", "has 3 values"});
  ExpectInputError([&] { doc.SetNumber("ring.profile.bernstein_um", 1.0); }, -1,
                   {"ring.profile.bernstein_um", "is not a number"});
}

TEST(ProblemDocument, TextForRebasesRelativeDataFilesToTheTargetFolder) {
  namespace fs = std::filesystem;
  const std::string source = testing::kProblemsDir + "/seed_engine_1500rpm_trace.toml";
  const ProblemDocument doc = ProblemDocument::Load(source);
  // Saved beside the original: nothing changes.
  EXPECT_EQ(doc.TextFor(testing::kProblemsDir), doc.text());

  const fs::path dir = fs::path(::testing::TempDir()) / "ringsim_text_for" / "out" / "opt";
  fs::create_directories(dir);
  const std::string text = doc.TextFor(dir.string());
  const std::string old_line = "file = \"data/seed_1500rpm_pressure.csv\"";
  ASSERT_NE(doc.text().find(old_line), std::string::npos);
  EXPECT_EQ(text.find(old_line), std::string::npos) << text;
  // Only that value moved: the rest of the file is the user's text.
  const std::size_t at = doc.text().find(old_line);
  EXPECT_EQ(text.substr(0, at), doc.text().substr(0, at));

  const std::string moved_path = (dir / "optimum.toml").string();
  WriteFileAtomically(moved_path, text);
  const cycle::Problem moved = LoadProblem(moved_path);
  const cycle::Problem original = doc.Build();
  EXPECT_EQ(moved.data_files.cylinder_pressure_trace, original.data_files.cylinder_pressure_trace);
  EXPECT_EQ(ToToml(moved, dir.string()), ToToml(original, dir.string()));
}

TEST(ProblemDocument, TextForKeepsAbsoluteDataFilePaths) {
  namespace fs = std::filesystem;
  const std::string csv =
      fs::absolute(testing::kProblemsDir + "/data/seed_1500rpm_pressure.csv").lexically_normal().string();
  const std::string text = ProblemDocument::Load(testing::kProblemsDir + "/seed_engine_1500rpm_trace.toml")
                               .text();
  const std::string absolute =
      testing::Replace(text, "\"data/seed_1500rpm_pressure.csv\"", "\"" + csv + "\"");
  const ProblemDocument doc = ProblemDocument::FromText(absolute, "abs.toml", "");
  EXPECT_EQ(doc.TextFor(::testing::TempDir()), absolute);
}

}  // namespace
}  // namespace ringsim::io
