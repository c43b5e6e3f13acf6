// docs/formats.md against the code: every key the writer emits is documented
// in its section, and every documented default equals the struct default
// (what ToToml writes for a key the problem file left out).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "io_test_util.hpp"
#include "ringsim/io/problem_loader.hpp"

namespace ringsim::io {
namespace {

using testing::kDataDir;
using testing::kMinimal;
using testing::kProblemsDir;
using testing::Replace;

std::string Trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

// "section.key" → default cell of the docs' key tables.
std::map<std::string, std::string> DocumentedDefaults() {
  std::ifstream in(kProblemsDir + "/../docs/formats.md");
  EXPECT_TRUE(in) << "docs/formats.md not found";
  std::map<std::string, std::string> out;
  std::string line, section;
  bool in_keys = false;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) in_keys = line.find("Problem files") != std::string::npos;
    if (!in_keys) continue;
    if (line.rfind("### Top level", 0) == 0) section = "";
    if (line.rfind("### [", 0) == 0) section = line.substr(5, line.find(']') - 5);
    if (line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream row(line.substr(1));
    for (std::string cell; std::getline(row, cell, '|');) cells.push_back(Trim(cell));
    if (cells.size() < 3) continue;
    const std::string key = cells[0].substr(1, cells[0].find('`', 1) - 1);
    out[section.empty() ? key : section + "." + key] = cells[2];
  }
  return out;
}

// "section.key" → value text of a TOML document written by ToToml.
std::map<std::string, std::string> WrittenValues(const std::string& toml) {
  std::map<std::string, std::string> out;
  std::stringstream in(toml);
  std::string line, section;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line[0] == '[') {
      section = line.substr(1, line.find(']') - 1);
      continue;
    }
    const auto eq = line.find(" = ");
    const std::string key = line.substr(0, eq);
    out[section.empty() ? key : section + "." + key] = line.substr(eq + 3);
  }
  return out;
}

TEST(FormatsDoc, WrittenKeysAreDocumentedWithTheirDefaults) {
  const auto docs = DocumentedDefaults();
  ASSERT_GT(docs.size(), 80u);
  // Variants that select every model but set no optional key.
  const std::string variants[] = {
      kMinimal,
      Replace(kMinimal, "[oil]\n", "[oil]\ntemperature_law = \"vogel\"\n"),
      kMinimal + "[cylinder_pressure]\nmodel = \"trace\"\nfile = \"trace_kpa.csv\"\n"
                 "[below_ring]\nmodel = \"constant\"\npressure_bar = 1.2\n",
      kMinimal + "[cylinder_pressure]\nmodel = \"constant\"\npressure_bar = 1.2\n"
                 "[below_ring]\nmodel = \"trace\"\nfile = \"trace_kpa.csv\"\n",
      Replace(kMinimal, "crown_height_um = 10\n",
              "type = \"asymmetric\"\ncrown_height_top_um = 12\ncrown_height_bottom_um = 6\n"),
      Replace(kMinimal, "crown_height_um = 10\n", "type = \"table\"\nfile = \"profile_table.csv\"\n"),
      Replace(kMinimal, "crown_height_um = 10\n", "type = \"bernstein\"\nbernstein_um = [10, -10, 10]\n"),
  };
  int compared = 0;
  for (const auto& text : variants) {
    for (const auto& [key, written] : WrittenValues(ToToml(ParseProblem(text, "v.toml", kDataDir)))) {
      const auto doc = docs.find(key);
      if (doc == docs.end()) {
        ADD_FAILURE() << "key '" << key << "' written by ToToml is not in docs/formats.md";
        continue;
      }
      // A key the variant sets itself does not show its default.
      const std::string leaf = key.substr(key.rfind('.') + 1);
      if (text.find(leaf + " = ") != std::string::npos) continue;
      std::string d = doc->second;
      if (d.find("required") != std::string::npos || d.rfind("—", 0) == 0 || d == "file stem") continue;
      if (d.size() > 1 && d.front() == '`') d = d.substr(1, d.size() - 2);  // `"lcp"` → "lcp"
      char* end = nullptr;
      const double number = std::strtod(d.c_str(), &end);
      if (end != d.c_str() && *end == '\0')
        EXPECT_EQ(std::strtod(written.c_str(), nullptr), number) << key << ": docs say " << d;
      else
        EXPECT_EQ(written, d) << key;
      ++compared;
    }
  }
  EXPECT_GT(compared, 60);
}

}  // namespace
}  // namespace ringsim::io
