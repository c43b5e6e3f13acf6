#pragma once
// Shared by the CLI tests: run the ringsim program, and a fresh temp folder.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace ringsim::testing {

struct CliResult {
  int code;
  std::string out;  ///< stdout, then stderr when merged
};

inline CliResult RunCli(const std::string& args, bool merge_stderr = false) {
  const std::string cmd =
      std::string(RINGSIM_CLI_PATH) + " " + args + (merge_stderr ? " 2>&1" : " 2>/dev/null");
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

/// An empty (removed) folder path under the system temp folder.
inline std::filesystem::path FreshTempDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("ringsim_" + name + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

}  // namespace ringsim::testing
