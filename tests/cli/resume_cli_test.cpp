// Kill and resume, end to end (docs/reliability.md, "Checkpoints, signals
// and resume"): the ringsim program is started on a small calibrate,
// optimise and sweep problem, sent SIGTERM or SIGINT once its checkpoint
// holds a few evaluations, and must exit 143 / 130 saying how to continue,
// with no final result file; the same command with --resume must then write
// the files of an uninterrupted run (timings aside).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_run.hpp"

namespace ringsim::testing {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::size_t CountLines(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::size_t n = 0;
  for (std::string l; std::getline(in, l);) ++n;
  return n;
}

// `ringsim ARGS` in the background, stdout and stderr into `log`.
pid_t Spawn(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> words{RINGSIM_CLI_PATH};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const std::string log_path = log.string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
    }
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

struct Killed {
  int code = -1;    // exit status (-1: did not exit normally)
  bool ok = false;  // the checkpoint reached `lines` before the program ended
};

// Starts ringsim, waits until `checkpoint` has at least `lines` lines, sends
// `sig`, and waits for the program to end.
Killed RunAndSignal(const std::vector<std::string>& args, const fs::path& log, const fs::path& checkpoint,
                    std::size_t lines, int sig) {
  Killed k;
  const pid_t pid = Spawn(args, log);
  if (pid < 0) return k;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  int status = 0;
  bool ended = false;
  while (std::chrono::steady_clock::now() < deadline) {
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      ended = true;
      break;
    }
    if (fs::exists(checkpoint) && CountLines(checkpoint) >= lines) {
      k.ok = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!ended) {
    ::kill(pid, k.ok ? sig : SIGKILL);
    ::waitpid(pid, &status, 0);
  }
  k.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return k;
}

// A JSON output without its wall-clock timings (the only fields that differ
// between an interrupted-and-resumed run and an uninterrupted one).
nlohmann::json WithoutTimings(nlohmann::json j) {
  if (j.is_object()) {
    for (const char* key : {"wall_time_s", "model_time_s"}) j.erase(key);
    for (auto& [key, value] : j.items()) value = WithoutTimings(value);
  } else if (j.is_array()) {
    for (auto& value : j) value = WithoutTimings(value);
  }
  return j;
}

// history.csv without its last column, the wall time of each evaluation.
std::string WithoutLastColumn(const std::string& csv) {
  std::stringstream in(csv);
  std::string out;
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

// The twin calibration, slowed to ~0.1 s a simulation (1° steps, 100 nodes,
// one thread) and started far from the fit, so a run takes a dozen batches' time.
fs::path CalibrationProblem(const fs::path& dir) {
  fs::create_directories(dir);
  const std::string data = std::string(RINGSIM_TEST_DATA_DIR) + "/inverse/";
  fs::copy_file(data + "twin_1500rpm.csv", dir / "twin_1500rpm.csv", fs::copy_options::overwrite_existing);
  std::string text = Slurp(data + "twin_calibration.toml");
  text = Replace(text, "crank_step_deg = 3.0", "crank_step_deg = 1.0");
  text = Replace(text, "nodes = 50", "nodes = 100");
  text = Replace(text, "initial = 8.0", "initial = 3.0");
  text = Replace(text, "max_iterations = 20", "max_iterations = 20\nthreads = 1");
  const fs::path p = dir / "calibration.toml";
  std::ofstream(p) << text;
  return p;
}

TEST(ResumeCli, CalibrateKilledBySigtermResumesToTheUninterruptedResult) {
  const fs::path dir = FreshTempDir("resume_calibrate");
  const fs::path problem = CalibrationProblem(dir);
  const fs::path whole = dir / "whole", cut = dir / "cut";  // siblings: calibrated.toml's paths alike

  const auto full = RunCli("calibrate " + problem.string() + " -q -o " + whole.string());
  ASSERT_EQ(full.code, 0) << full.out;
  EXPECT_FALSE(fs::exists(whole / "calibrate.journal"));  // retired once the result is out

  // 4 header lines + the first batch (the start and its two stencil points).
  const Killed k = RunAndSignal({"calibrate", problem.string(), "-q", "-o", cut.string()}, dir / "killed.log",
                                cut / "calibrate.journal", 4 + 3, SIGTERM);
  const std::string log = Slurp(dir / "killed.log");
  ASSERT_TRUE(k.ok) << "the run ended before its journal had 3 simulations: " << log;
  EXPECT_EQ(k.code, 143) << log;
  EXPECT_NE(log.find("interrupted at evaluation "), std::string::npos) << log;
  EXPECT_NE(log.find("rerun with --resume to continue"), std::string::npos) << log;
  EXPECT_NE(log.find("calibrate.journal"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(cut / "calibration.json"));
  EXPECT_FALSE(fs::exists(cut / "calibrated.toml"));
  EXPECT_FALSE(fs::exists(cut / "fit_1500rpm.csv"));
  ASSERT_TRUE(fs::exists(cut / "calibrate.journal"));
  const std::size_t journaled = CountLines(cut / "calibrate.journal") - 4;

  const auto resumed = RunCli("calibrate " + problem.string() + " --resume -o " + cut.string(), true);
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_NE(resumed.out.find("resuming: " + std::to_string(journaled) + " simulations journaled"),
            std::string::npos)
      << resumed.out;
  EXPECT_FALSE(fs::exists(cut / "calibrate.journal"));
  EXPECT_EQ(WithoutTimings(nlohmann::json::parse(Slurp(cut / "calibration.json"))),
            WithoutTimings(nlohmann::json::parse(Slurp(whole / "calibration.json"))));
  EXPECT_EQ(Slurp(cut / "fit_1500rpm.csv"), Slurp(whole / "fit_1500rpm.csv"));
  EXPECT_EQ(Slurp(cut / "calibrated.toml"), Slurp(whole / "calibrated.toml"));
}

TEST(ResumeCli, ResumingUnderAnotherProblemIsAnInputError) {
  const fs::path dir = FreshTempDir("resume_other");
  const fs::path problem = CalibrationProblem(dir);
  const fs::path out = dir / "out";
  const Killed k = RunAndSignal({"calibrate", problem.string(), "-q", "-o", out.string()}, dir / "killed.log",
                                out / "calibrate.journal", 4 + 3, SIGINT);
  ASSERT_TRUE(k.ok) << Slurp(dir / "killed.log");
  EXPECT_EQ(k.code, 130) << Slurp(dir / "killed.log");
  // The tension's bound edited: another fit; the journal must not serve it.
  std::string text = Slurp(problem);
  std::ofstream(problem, std::ios::trunc) << Replace(text, "upper = 40.0", "upper = 30.0");
  const auto r = RunCli("calibrate " + problem.string() + " --resume -q -o " + out.string(), true);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("calibrate.journal:4: options: the journal was written with other settings of the "
                       "[calibration] section; run without --resume to start afresh"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(out / "calibration.json"));
}

TEST(ResumeCli, OptimiseKilledBySigtermResumesToTheUninterruptedResult) {
  const fs::path dir = FreshTempDir("resume_optimise");
  fs::create_directories(dir);
  std::string text = Slurp(std::string(RINGSIM_TEST_DATA_DIR) + "/optimisation/two_variable.toml");
  text = Replace(text, "crank_step_deg = 4.0", "crank_step_deg = 1.0");
  text = Replace(text, "nodes = 60", "nodes = 80");
  const fs::path problem = dir / "optimise.toml";
  std::ofstream(problem) << text;
  const fs::path whole = dir / "whole", cut = dir / "cut";

  const auto full = RunCli("optimise " + problem.string() + " -q -o " + whole.string());
  ASSERT_EQ(full.code, 0) << full.out;
  EXPECT_FALSE(fs::exists(whole / "optimise.journal"));

  const Killed k = RunAndSignal({"optimise", problem.string(), "-q", "-o", cut.string()}, dir / "killed.log",
                                cut / "optimise.journal", 4 + 4, SIGTERM);
  const std::string log = Slurp(dir / "killed.log");
  ASSERT_TRUE(k.ok) << "the run ended before its journal had 4 evaluations: " << log;
  EXPECT_EQ(k.code, 143) << log;
  EXPECT_NE(log.find("interrupted at evaluation "), std::string::npos) << log;
  EXPECT_NE(log.find("rerun with --resume to continue"), std::string::npos) << log;
  for (const char* file : {"optimisation.json", "history.csv", "optimum.toml", "optimum_base.csv"})
    EXPECT_FALSE(fs::exists(cut / file)) << file;
  ASSERT_TRUE(fs::exists(cut / "optimise.journal"));

  const auto resumed = RunCli("optimise " + problem.string() + " --resume -q -o " + cut.string(), true);
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_FALSE(fs::exists(cut / "optimise.journal"));
  EXPECT_EQ(WithoutTimings(nlohmann::json::parse(Slurp(cut / "optimisation.json"))),
            WithoutTimings(nlohmann::json::parse(Slurp(whole / "optimisation.json"))));
  EXPECT_EQ(WithoutLastColumn(Slurp(cut / "history.csv")), WithoutLastColumn(Slurp(whole / "history.csv")));
  for (const char* file : {"optimum.toml", "optimum_base.csv", "baseline_base.csv"})
    EXPECT_EQ(Slurp(cut / file), Slurp(whole / file)) << file;
}

TEST(ResumeCli, SweepStoppedBySigintKeepsItsRowsAndResumes) {
  const fs::path dir = FreshTempDir("resume_sweep");
  fs::create_directories(dir);
  std::string text = Slurp(std::string(RINGSIM_TEST_DATA_DIR) + "/inverse/twin_fast.toml");
  text = Replace(text, "crank_step_deg = 3.0", "crank_step_deg = 1.0");
  text += "\n[sweep]\n[[sweep.axis]]\npath = \"ring.tangential_tension_N\"\n"
          "values = [8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]\n";
  const fs::path problem = dir / "sweep.toml";
  std::ofstream(problem) << text;

  const auto full = RunCli("sweep " + problem.string() + " -q --threads 2 -o " + (dir / "whole").string());
  ASSERT_EQ(full.code, 0) << full.out;

  const fs::path cut = dir / "cut";
  const Killed k = RunAndSignal({"sweep", problem.string(), "--threads", "1", "-o", cut.string()},
                                dir / "killed.log", cut / "sweep.partial.csv", 1 + 2, SIGINT);
  const std::string log = Slurp(dir / "killed.log");
  ASSERT_TRUE(k.ok) << log;
  EXPECT_EQ(k.code, 130) << log;
  EXPECT_NE(log.find("interrupted at evaluation "), std::string::npos) << log;
  EXPECT_NE(log.find("sweep.partial.csv; rerun with --resume to continue"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(cut / "sweep.csv"));
  const std::size_t kept = CountLines(cut / "sweep.partial.csv") - 1;
  EXPECT_GE(kept, 2u);
  EXPECT_LT(kept, 12u);

  const auto resumed = RunCli("sweep " + problem.string() + " --resume -o " + cut.string(), true);
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_NE(resumed.out.find("resuming: " + std::to_string(kept) + " of 12 points already done"),
            std::string::npos)
      << resumed.out;
  EXPECT_EQ(Slurp(cut / "sweep.csv"), Slurp(dir / "whole" / "sweep.csv"));
}

TEST(ResumeCli, UqStoppedBySigtermKeepsItsRunsAndResumes) {
  const fs::path dir = FreshTempDir("resume_uq");
  fs::create_directories(dir);
  std::string text = Slurp(std::string(RINGSIM_TEST_DATA_DIR) + "/inverse/twin_fast.toml");
  text += "\n[uq]\nsampler = \"sobol\"\nsamples = 16\nsobol_indices = true\nseed = 5\nbootstrap = 20\n"
          "[[uq.input]]\npath = \"ring.tangential_tension_N\"\ndistribution = \"uniform\"\nlower = 8\nupper = 14\n"
          "[[uq.input]]\npath = \"ring.profile.crown_height_um\"\ndistribution = \"triangular\"\n"
          "lower = 6\nmode = 10\nupper = 14\n";
  const fs::path problem = dir / "uq.toml";
  std::ofstream(problem) << text;

  const auto full = RunCli("uq " + problem.string() + " -q --threads 2 -o " + (dir / "whole").string());
  ASSERT_EQ(full.code, 0) << full.out;

  const fs::path cut = dir / "cut";
  const Killed k = RunAndSignal({"uq", problem.string(), "-q", "--threads", "1", "-o", cut.string()},
                                dir / "killed.log", cut / "uq.partial.jsonl", 1 + 6, SIGTERM);
  const std::string log = Slurp(dir / "killed.log");
  ASSERT_TRUE(k.ok) << log;
  EXPECT_EQ(k.code, 143) << log;
  EXPECT_NE(log.find("uq.partial.jsonl; rerun with --resume to continue"), std::string::npos) << log;
  for (const char* f : {"uq.json", "samples.csv", "bands.csv", "convergence.csv"})
    EXPECT_FALSE(fs::exists(cut / f)) << f;

  const auto resumed = RunCli("uq " + problem.string() + " --resume --threads 2 -o " + cut.string(), true);
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_NE(resumed.out.find("resuming: "), std::string::npos) << resumed.out;
  for (const char* f : {"uq.json", "samples.csv", "bands.csv", "convergence.csv"})
    EXPECT_EQ(Slurp(cut / f), Slurp(dir / "whole" / f)) << f;
}

}  // namespace
}  // namespace ringsim::testing
