#pragma once
// The one rule of every fuzz target: the loaders answer bad input with
// InputError (or SolverError where a loader solves); any other exception
// escapes to libFuzzer, which reports it as a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "ringsim/common/input_error.hpp"

namespace ringsim::fuzz {

inline std::string_view AsText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

template <class F>
void ExpectCleanRejection(F&& load) {
  try {
    load();
  } catch (const InputError&) {
  } catch (const SolverError&) {
  }
}

}  // namespace ringsim::fuzz
