// The UQ checkpoint line (io/uq_checkpoint): every double of a run — the
// outputs and the traces — reads back bit for bit, special values included,
// because a resumed or MPI-gathered study must analyse exactly the outcomes
// an uninterrupted one does; a damaged trace is an error naming the line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "ringsim/common/input_error.hpp"
#include "ringsim/io/uq_checkpoint.hpp"

namespace ringsim::testing {
namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inverse::UqDesign TwoRuns() {
  inverse::UqDesign design;
  design.paths = {"ring.tangential_tension_N"};
  design.base_samples = 2;
  design.runs = {{12.0}, {0.1 + 0.2}};
  return design;
}

inverse::SweepOutcome Outcome() {
  inverse::SweepOutcome o;
  o.ok = true;
  o.cycle_mean_power_W = 16.512345678901234;
  o.fmep_Pa = 2386.9646;
  o.h_min_um = {0.1, 0.2, 0.30000000000000004, 1e-300};
  o.asperity_load_max_N = 3.0;
  o.oil_flow_max_g_s = 0.01;
  o.crank_deg = {0.0, 0.5, 719.5};
  o.friction_N = {-0.0, std::numeric_limits<double>::denorm_min(), -std::numeric_limits<double>::max()};
  o.h_min_trace_um = {1.0 / 3.0, std::nextafter(1.0, 2.0), -123.456e-7};
  return o;
}

TEST(UqCheckpoint, TracesAndOutputsReadBackBitForBit) {
  const auto design = TwoRuns();
  const auto o = Outcome();
  const auto read = io::ParseUqCheckpoint(io::UqCheckpointHeader(design) + io::UqCheckpointLine(design, 1, o),
                                          "t.jsonl", design);
  ASSERT_EQ(read.size(), 1u);
  const auto& r = read.at(1);
  EXPECT_TRUE(r.ok);
  const auto want = inverse::SweepOutputValues(o), got = inverse::SweepOutputValues(r);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_TRUE(SameBits(got[i], want[i])) << i;
  for (const auto& [a, b] : {std::pair{&o.crank_deg, &r.crank_deg}, std::pair{&o.friction_N, &r.friction_N},
                             std::pair{&o.h_min_trace_um, &r.h_min_trace_um}}) {
    ASSERT_EQ(b->size(), a->size());
    for (std::size_t i = 0; i < a->size(); ++i) EXPECT_TRUE(SameBits((*b)[i], (*a)[i])) << i;
  }
  EXPECT_TRUE(std::signbit(r.friction_N[0]));
}

TEST(UqCheckpoint, DamagedTraceIsAnErrorNamingTheLine) {
  const auto design = TwoRuns();
  std::string line = io::UqCheckpointLine(design, 0, Outcome());
  const auto at = line.find("\"friction_N\":\"") + 14;
  line[at] = 'x';
  try {
    io::ParseUqCheckpoint(io::UqCheckpointHeader(design) + line, "t.jsonl", design);
    FAIL() << "accepted a damaged trace";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("t.jsonl:2"), std::string::npos) << what;
    EXPECT_NE(what.find("not a hex digit"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace ringsim::testing
