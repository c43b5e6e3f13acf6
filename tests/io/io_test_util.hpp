#pragma once
// Shared helpers of the io tests: a minimal valid problem text with known
// line numbers, and assertions on InputError messages.
#include <gtest/gtest.h>

#include <functional>
#include <initializer_list>
#include <string>

#include "minimal_problem.hpp"
#include "ringsim/common/input_error.hpp"

namespace ringsim::io::testing {

inline const std::string kDataDir = std::string(RINGSIM_TEST_DATA_DIR) + "/io";
inline const std::string kProblemsDir = RINGSIM_PROBLEMS_DIR;

inline const std::string& kMinimal = ringsim::testing::kMinimalProblem;

/// kMinimal with the first occurrence of `from` replaced by `to`.
inline std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "'" << from << "' not in the test text";
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

/// Runs `f`, which must throw InputError; the message must contain every
/// piece of `parts` and the error's line must be `line` (−1 = don't check).
inline void ExpectInputError(const std::function<void()>& f, int line,
                             std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "expected an InputError, nothing was thrown";
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const auto& part : parts)
      EXPECT_NE(what.find(part), std::string::npos) << "message: " << what << "\nmissing: " << part;
    if (line >= 0) {
      EXPECT_EQ(e.line(), line) << "message: " << what;
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected an InputError, got: " << e.what();
  }
}

}  // namespace ringsim::io::testing
