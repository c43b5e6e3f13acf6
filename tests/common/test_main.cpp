// The test programs' main: GoogleTest's, with the floating-point traps of a
// debug build on (issue 9, part 4; ringsim/common/fp_exceptions.hpp).
#include <gtest/gtest.h>

#include "ringsim/common/fp_exceptions.hpp"

int main(int argc, char** argv) {
  ringsim::EnableFloatingPointExceptions();
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
