// The study sections ([calibration], [optimisation], [sweep], [uq]) on
// arbitrary problem text: each section present is read as the CLI reads it
// (`ringsim check`); files they name resolve against problems/.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_guard.hpp"
#include "ringsim/io/calibration_section.hpp"
#include "ringsim/io/optimisation_section.hpp"
#include "ringsim/io/problem_document.hpp"
#include "ringsim/io/sweep_section.hpp"
#include "ringsim/io/uq_section.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ringsim::io;
  ringsim::fuzz::ExpectCleanRejection([&] {
    const ProblemDocument document = ProblemDocument::FromText(
        std::string(ringsim::fuzz::AsText(data, size)), "fuzz.toml", RINGSIM_PROBLEMS_DIR);
    if (document.Has("calibration")) ringsim::fuzz::ExpectCleanRejection([&] { ReadCalibrationSection(document); });
    if (document.Has("optimisation"))
      ringsim::fuzz::ExpectCleanRejection([&] { ReadOptimisationSection(document); });
    if (document.Has("sweep")) ringsim::fuzz::ExpectCleanRejection([&] { ReadSweepSection(document); });
    if (document.Has("uq")) ringsim::fuzz::ExpectCleanRejection([&] { ReadUqSection(document); });
  });
  return 0;
}
