// `ringsim section` on the shipped coated-ring problem: exit code, JSON keys,
// output files; and a bad file gives exit code 2 with `file:line: key: reason`.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../cli/cli_run.hpp"

namespace ringsim {
namespace {

using testing::FreshTempDir;
using testing::RunCli;
const std::string kProblems = RINGSIM_PROBLEMS_DIR;

TEST(SectionCli, ShippedProblemWritesJsonAndVtu) {
  const auto dir = FreshTempDir("section_cli");
  const auto r = RunCli("section " + kProblems + "/coated_ring_section.toml --crank-deg 300 -q --json -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"von_mises_max_Pa", "von_mises_max_location_m", "shear_max_Pa",
                          "interface_displacement_max_m", "elements", "nodes"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["elements"].get<int>(), 28 * 24);
  EXPECT_EQ(j["loads"]["crank_deg"].get<double>(), 300.0);
  EXPECT_GT(j["von_mises_max_Pa"].get<double>(), 0.0);
  EXPECT_EQ(j["von_mises_max_location_m"].size(), 2u);
  // The film pressure re-solved at the step carries the cycle's film load.
  EXPECT_NEAR(j["loads"]["film_N_per_m"].get<double>(), j["loads"]["cycle_film_N_per_m"].get<double>(),
              0.02 * j["loads"]["cycle_film_N_per_m"].get<double>());
  // The running-face film balances the gas and tension behind the ring per
  // unit length (SPEC §7); in the section only the radius factor r_in/r_out
  // of the back face is left: a net radial force ≪ either face's.
  const double back = (j["loads"]["cylinder_Pa"].get<double>() - j["loads"]["below_ring_Pa"].get<double>()) * 1.2e-3 *
                          2 * M_PI * 41.32e-3 +
                      j["loads"]["elastic_pressure_Pa"].get<double>() * 1.2e-3 * 2 * M_PI * 44.52e-3;
  EXPECT_LT(std::abs(j["applied_force_r_N"].get<double>()), 0.1 * back) << j["applied_force_r_N"];
  for (const char* f : {"section.vtu", "section.json", "section_nodes.csv", "section_interface.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  // The VTU header names the mesh sizes; one quadratic-quad type per cell.
  std::ifstream vtu(dir / "section.vtu");
  const std::string xml((std::istreambuf_iterator<char>(vtu)), {});
  EXPECT_NE(xml.find("NumberOfPoints=\"" + std::to_string(j["nodes"].get<int>()) + "\" NumberOfCells=\"" +
                     std::to_string(j["elements"].get<int>()) + "\""),
            std::string::npos);
  EXPECT_NE(xml.find("Name=\"von_mises_Pa\""), std::string::npos);
  EXPECT_NE(xml.find("</VTKFile>"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(SectionCli, BadSectionIsAnInputError) {
  const auto dir = FreshTempDir("section_bad");
  std::filesystem::create_directories(dir);
  std::ifstream in(kProblems + "/coated_ring_section.toml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find("coating_thickness_um = 50.0"), 27, "coating_thickness_um = 4000");
  const auto file = dir / "bad.toml";
  std::ofstream(file) << text;
  const auto r = RunCli("section " + file.string() + " -q -o " + (dir / "out").string(), true);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("bad.toml:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(": section.coating_thickness_um: 4000 must be less than the ring's radial width"),
            std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ringsim
