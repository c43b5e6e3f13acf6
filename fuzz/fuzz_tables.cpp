// The tabulated-data loaders (cylinder/below-ring pressure trace, measured
// face profile, bore shape) on arbitrary CSV: the input is written to a
// temporary file that a fixed, otherwise valid problem refers to.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz_guard.hpp"
#include "ringsim/io/problem_loader.hpp"

namespace {

const std::string kProblem =
    "format = 1\n[engine]\nbore_mm = 89.04\nstroke_mm = 88.9\nconrod_mm = 145.5\nspeed_rpm = 1500\n"
    "[ring]\nface_width_mm = 1.2\ntangential_tension_N = 12\n"
    "[oil]\nkinematic_viscosity_40C_cSt = 59.99\nkinematic_viscosity_100C_cSt = 9.598\n";

// Each table with the section that names it (the profile replaces the
// default parabolic one).
const std::string kUsers[] = {
    "[ring.profile]\ncrown_height_um = 10\n[cylinder_pressure]\nmodel = \"trace\"\nfile = \"table.csv\"\n",
    "[ring.profile]\ncrown_height_um = 10\n[below_ring]\nmodel = \"trace\"\nfile = \"table.csv\"\n",
    "[ring.profile]\ntype = \"table\"\nfile = \"table.csv\"\n",
    "[ring.profile]\ncrown_height_um = 10\n[bore]\nfile = \"table.csv\"\n",
};

const std::filesystem::path& Folder() {
  static const std::filesystem::path folder = [] {
    auto dir = std::filesystem::temp_directory_path() / ("ringsim_fuzz_tables_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    return dir;
  }();
  return folder;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(Folder() / "table.csv", std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  for (const std::string& user : kUsers)
    ringsim::fuzz::ExpectCleanRejection(
        [&] { ringsim::io::ParseProblem(kProblem + user, "fuzz.toml", Folder().string()); });
  return 0;
}
