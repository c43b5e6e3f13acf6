// Problem-file loader on arbitrary text (io::ParseProblem). Data paths are
// resolved against problems/, so the shipped files' CSV references load.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_guard.hpp"
#include "ringsim/io/problem_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ringsim::fuzz::ExpectCleanRejection([&] {
    ringsim::io::ParseProblem(ringsim::fuzz::AsText(data, size), "fuzz.toml", RINGSIM_PROBLEMS_DIR);
  });
  return 0;
}
