#pragma once
// A minimal valid problem file (every required key, defaults for the rest),
// 14 lines long; tests append sections to it and assert on line numbers, so
// keep its lines as numbered.
#include <string>

namespace ringsim::testing {

inline const std::string kMinimalProblem =
    "format = 1\n"                            // 1
    "[engine]\n"                              // 2
    "bore_mm = 89.04\n"                       // 3
    "stroke_mm = 88.9\n"                      // 4
    "conrod_mm = 145.5\n"                     // 5
    "speed_rpm = 1500\n"                      // 6
    "[ring]\n"                                // 7
    "face_width_mm = 1.2\n"                   // 8
    "tangential_tension_N = 12\n"             // 9
    "[ring.profile]\n"                        // 10
    "crown_height_um = 10\n"                  // 11
    "[oil]\n"                                 // 12
    "kinematic_viscosity_40C_cSt = 59.99\n"   // 13
    "kinematic_viscosity_100C_cSt = 9.598\n"; // 14

}  // namespace ringsim::testing
