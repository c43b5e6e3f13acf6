// Input checks of the mass-conserving cavitation keys ([solver] cavitation,
// SPEC §5): names, the method it needs, the round trip through ToToml.
#include <gtest/gtest.h>

#include "io_test_util.hpp"
#include "ringsim/io/problem_loader.hpp"

namespace ringsim::io {
namespace {

using testing::ExpectInputError;
using testing::kDataDir;
using testing::kMinimal;

void ExpectRejected(const std::string& text, int line, std::initializer_list<std::string> parts) {
  ExpectInputError([&] { ParseProblem(text, "bad.toml", kDataDir); }, line, parts);
}

TEST(CavitationInput, JfoIsReadAndRoundTrips) {
  const auto p = ParseProblem(kMinimal + "[solver]\ncavitation = \"jfo\"\n", "ok.toml", kDataDir);
  EXPECT_EQ(p.reynolds.cavitation, reynolds::Cavitation::kJfo);
  const auto again = ParseProblem(ToToml(p), "again.toml", kDataDir);
  EXPECT_EQ(again.reynolds.cavitation, reynolds::Cavitation::kJfo);
}

TEST(CavitationInput, UnknownNameListsBoth) {
  ExpectRejected(kMinimal + "[solver]\ncavitation = \"elrod\"\n", 16,
                 {"bad.toml:16: solver.cavitation: unknown value \"elrod\"; allowed values are "
                  "\"swift_stieber\", \"jfo\""});
}

TEST(CavitationInput, JfoNeedsTheLcpMethod) {
  ExpectRejected(kMinimal + "[solver]\nmethod = \"sor\"\ncavitation = \"jfo\"\n", 17,
                 {"bad.toml:17: solver.cavitation: cavitation = \"jfo\" needs method = \"lcp\""});
  reynolds::ReynoldsOptions o;
  o.cavitation = reynolds::Cavitation::kJfo;
  o.method = reynolds::Method::kSor;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("needs method = \"lcp\""), std::string::npos) << why;
}

TEST(CavitationInput, StarvedInletKeys) {
  const auto p = ParseProblem(kMinimal + "[solver]\ncavitation = \"jfo\"\ninlet = \"starved\"\nsupply_film_um = 0.4\n",
                              "ok.toml", kDataDir);
  EXPECT_EQ(p.reynolds.inlet, reynolds::Inlet::kStarved);
  EXPECT_DOUBLE_EQ(p.reynolds.supply_film_m, 0.4e-6);
  const auto again = ParseProblem(ToToml(p), "again.toml", kDataDir);
  EXPECT_EQ(again.reynolds.inlet, reynolds::Inlet::kStarved);
  EXPECT_DOUBLE_EQ(again.reynolds.supply_film_m, 0.4e-6);
}

TEST(CavitationInput, BadStarvedInletInput) {
  ExpectRejected(kMinimal + "[solver]\ncavitation = \"jfo\"\ninlet = \"starved\"\nsupply_film_um = -0.5\n", 18,
                 {"bad.toml:18: solver.supply_film_um: -0.5 must be in (0, 1000]"});
  ExpectRejected(kMinimal + "[solver]\ninlet = \"starved\"\n", 16,
                 {"bad.toml:16: solver.inlet: inlet = \"starved\" needs cavitation = \"jfo\""});
  ExpectRejected(kMinimal + "[solver]\ninlet = \"dry\"\n", 16,
                 {"solver.inlet: unknown value \"dry\"; allowed values are \"flooded\", \"starved\""});
  reynolds::ReynoldsOptions o;
  o.supply_film_m = 0.0;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("supply_film_m"), std::string::npos) << why;
}

}  // namespace
}  // namespace ringsim::io
