// Inputs the fuzz targets (fuzz/, docs/reliability.md) found to crash, hang
// or exhaust memory, inline, each now a clean InputError naming the key.
#include <gtest/gtest.h>

#include <string>

#include "io_test_util.hpp"
#include "ringsim/io/problem_document.hpp"
#include "ringsim/io/sweep_section.hpp"

namespace ringsim::io {
namespace {

using testing::ExpectInputError;
using testing::kMinimal;

void ReadSweep(const std::string& text) {
  (void)ReadSweepSection(ProblemDocument::FromText(text, "fuzz.toml", ""));
}

// fuzz_study_sections: a count of two billion made the grid allocate ~16 GB
// (libFuzzer: timeout, then out of memory) before anything was checked.
TEST(FuzzRegression, HugeSweepAxisCountIsRejectedBeforeTheGridIsBuilt) {
  const std::string text = kMinimal +
                           "[sweep]\n"                                   // 15
                           "[[sweep.axis]]\n"                            // 16
                           "path = \"ring.tangential_tension_N\"\n"      // 17
                           "lower = 5.0\n"                               // 18
                           "upper = 20.0\n"                              // 19
                           "count = 2000000000\n";                       // 20
  ExpectInputError([&] { ReadSweep(text); }, 20,
                   {"sweep.axis[1].count: 2000000000 must be <= 1000000 (the most points a sweep runs)"});
}

// The same through the product: three axes of 1000 values each are 10⁹
// points, each axis count allowed on its own.
TEST(FuzzRegression, HugeSweepGridIsRejectedBeforeItIsBuilt) {
  std::string text = kMinimal + "[sweep]\n";
  for (const char* path : {"ring.tangential_tension_N", "ring.profile.crown_height_um", "ring.face_width_mm"})
    text += std::string("[[sweep.axis]]\npath = \"") + path + "\"\nlower = 1\nupper = 2\ncount = 1000\n";
  ExpectInputError([&] { ReadSweep(text); }, 16,  // the first [[sweep.axis]]
                   {"sweep.axis: the grid has 1000 × 1000 × 1000 points; at most 1000000"});
}

}  // namespace
}  // namespace ringsim::io
