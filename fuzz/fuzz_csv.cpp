// Measurement CSV loader on arbitrary text: the CsvTable parser and the
// friction-trace reader built on it (io::ParseFrictionTrace).
#include <cstddef>
#include <cstdint>

#include "fuzz_guard.hpp"
#include "ringsim/io/csv_table.hpp"
#include "ringsim/io/measurement.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto text = ringsim::fuzz::AsText(data, size);
  ringsim::fuzz::ExpectCleanRejection([&] { ringsim::io::CsvTable::Parse(text, "fuzz.csv"); });
  ringsim::fuzz::ExpectCleanRejection([&] { ringsim::io::ParseFrictionTrace(text, "fuzz.csv"); });
  return 0;
}
