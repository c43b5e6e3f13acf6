// `ringsim uq`: threads do not change any output byte, --resume after an
// interrupted run reproduces the uninterrupted files, a failed sample is a
// row with its reason, and bad input writes nothing.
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

#include "cli_run.hpp"
#include "ringsim/inverse/uq.hpp"
#include "ringsim/io/problem_document.hpp"
#include "ringsim/io/uq_checkpoint.hpp"
#include "ringsim/io/uq_section.hpp"

namespace ringsim::testing {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

// twin_fast on a coarser grid (6° steps, 30 nodes: 16 runs in ~0.2 s) with a
// Saltelli design over two inputs; tensions below 0 break a rule of the
// problem, so some samples fail with that reason.
const std::string kUq =
    "\n[uq]\nsampler = \"sobol\"\nsamples = 4\nsobol_indices = true\nseed = 5\nbootstrap = 20\n"
    "[[uq.input]]\npath = \"ring.tangential_tension_N\"\ndistribution = \"uniform\"\nlower = -4\nupper = 14\n"
    "[[uq.input]]\npath = \"ring.profile.crown_height_um\"\ndistribution = \"triangular\"\n"
    "lower = 6\nmode = 10\nupper = 14\n";

fs::path WriteProblem(const fs::path& dir, const std::string& uq) {
  fs::create_directories(dir);
  const fs::path p = dir / "uq.toml";
  std::string text = Slurp(std::string(RINGSIM_TEST_DATA_DIR) + "/inverse/twin_fast.toml");
  text = Replace(Replace(text, "nodes = 50\n", "nodes = 30\n"), "crank_step_deg = 3.0\n", "crank_step_deg = 6.0\n");
  std::ofstream(p) << text << uq;
  return p;
}

const char* kFiles[] = {"uq.json", "samples.csv", "bands.csv", "convergence.csv"};

TEST(UqCli, ThreadsAndResumeGiveTheSameFiles) {
  const fs::path dir = FreshTempDir("uq_cli");
  const fs::path problem = WriteProblem(dir, kUq);
  const auto one = RunCli("uq " + problem.string() + " -q --threads 1 -o " + (dir / "t1").string());
  ASSERT_EQ(one.code, 0) << one.out;
  EXPECT_FALSE(fs::exists(dir / "t1" / "uq.partial.jsonl"));

  const nlohmann::json j = nlohmann::json::parse(Slurp(dir / "t1" / "uq.json"));
  EXPECT_EQ(j["samples"], 4);
  EXPECT_EQ(j["runs"], 16);
  for (const char* key : {"mean", "std", "p05", "p50", "p95"})
    EXPECT_TRUE(j["outputs"]["cycle_mean_power_W"].contains(key)) << key;
  EXPECT_TRUE(j["outputs"].contains("h_min_compression_um"));
  EXPECT_TRUE(j["sobol"]["fmep_Pa"]["ring.profile.crown_height_um"].contains("total"));
  EXPECT_EQ(j["sobol"]["fmep_Pa"]["ring.tangential_tension_N"]["first_ci"].size(), 2u);
  const int failed = j["failed"];
  EXPECT_GT(failed, 0);
  // Every run is a row; a failed one keeps its inputs and says why.
  const std::string samples = Slurp(dir / "t1" / "samples.csv");
  EXPECT_EQ(std::count(samples.begin(), samples.end(), '\n'), 17);
  EXPECT_NE(samples.find(",failed,\"input error: "), std::string::npos) << samples;
  EXPECT_NE(samples.find("tangential_tension_N"), std::string::npos);
  EXPECT_EQ(Slurp(dir / "t1" / "bands.csv").rfind("crank_deg,friction_p05_N,", 0), 0u);

  const auto two = RunCli("uq " + problem.string() + " -q --threads 2 -o " + (dir / "t2").string());
  ASSERT_EQ(two.code, 0) << two.out;
  for (const char* f : kFiles) EXPECT_EQ(Slurp(dir / "t2" / f), Slurp(dir / "t1" / f)) << f;

  // An interrupted run: runs 7, 0 and 12 finished (in that order) and the
  // line of run 3 cut short by the kill. --resume runs the other 13.
  const io::ProblemDocument document = io::ProblemDocument::Load(problem.string());
  const inverse::UqStudy study = io::ReadUqSection(document);
  const inverse::UqDesign design = inverse::BuildUqDesign(study);
  inverse::SweepStudy runs;
  runs.paths = design.paths;
  runs.points = design.runs;
  runs.options.threads = 1;
  const auto done = inverse::RunSweep(document, runs, {7, 0, 12, 3});
  const fs::path resumed = dir / "resumed";
  fs::create_directories(resumed);
  const std::string cut = io::UqCheckpointLine(design, 3, done[3]);
  std::ofstream(resumed / "uq.partial.jsonl")
      << io::UqCheckpointHeader(design) << io::UqCheckpointLine(design, 7, done[7])
      << io::UqCheckpointLine(design, 0, done[0]) << io::UqCheckpointLine(design, 12, done[12])
      << cut.substr(0, cut.size() / 2);
  const auto r = RunCli("uq " + problem.string() + " --resume -o " + resumed.string(), true);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("resuming: 3 of 16 runs already done"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sample 3 (A 3) done"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("sample 7 "), std::string::npos) << r.out;
  for (const char* f : kFiles) EXPECT_EQ(Slurp(resumed / f), Slurp(dir / "t1" / f)) << f;
  EXPECT_FALSE(fs::exists(resumed / "uq.partial.jsonl"));
  fs::remove_all(dir);
}

TEST(UqCli, ResumeAfterAKillGivesTheUninterruptedFiles) {
  // 16 base samples, 64 runs (~0.5 s on one thread): killed (SIGKILL, no
  // chance to tidy up) once a few runs are checkpointed.
  const fs::path dir = FreshTempDir("uq_kill");
  const fs::path problem = WriteProblem(dir, Replace(kUq, "samples = 4", "samples = 16"));
  const auto whole = RunCli("uq " + problem.string() + " -q --threads 1 -o " + (dir / "whole").string());
  ASSERT_EQ(whole.code, 0) << whole.out;

  const fs::path killed = dir / "killed";
  const fs::path partial = killed / "uq.partial.jsonl";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(RINGSIM_CLI_PATH, RINGSIM_CLI_PATH, "uq", problem.c_str(), "-q", "--threads", "1", "-o", killed.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  std::size_t lines = 0;
  while (lines < 6 && std::chrono::steady_clock::now() < deadline) {
    const std::string text = Slurp(partial);
    lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    usleep(1000);
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it was killed";
  // Nothing that looks like a result; the checkpoint has the finished runs.
  EXPECT_FALSE(fs::exists(killed / "uq.json"));
  EXPECT_FALSE(fs::exists(killed / "samples.csv"));
  ASSERT_GE(lines, 6u);

  const auto r = RunCli("uq " + problem.string() + " --threads 2 --resume -o " + killed.string(), true);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("resuming: "), std::string::npos) << r.out;
  for (const char* f : kFiles) EXPECT_EQ(Slurp(killed / f), Slurp(dir / "whole" / f)) << f;
  fs::remove_all(dir);
}

TEST(UqCli, CheckpointOfAnotherStudyIsRefused) {
  const fs::path dir = FreshTempDir("uq_stale");
  const fs::path other = WriteProblem(dir / "other", Replace(kUq, "seed = 5", "seed = 6"));
  const fs::path problem = WriteProblem(dir, kUq);
  const io::ProblemDocument document = io::ProblemDocument::Load(other.string());
  const inverse::UqDesign design = inverse::BuildUqDesign(io::ReadUqSection(document));
  fs::create_directories(dir / "o");
  inverse::SweepOutcome failed;
  failed.message = "x";
  // Same paths and sizes (the same header), other inputs: the seed changed.
  std::ofstream(dir / "o" / "uq.partial.jsonl") << io::UqCheckpointHeader(design)
                                                << io::UqCheckpointLine(design, 1, failed);
  const auto r = RunCli("uq " + problem.string() + " -q --resume -o " + (dir / "o").string(), true);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("uq.partial.jsonl:2: inputs: differ from run 1 of this study"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "o" / "uq.json"));

  std::ofstream(dir / "o" / "uq.partial.jsonl") << "{\"ringsim_uq_checkpoint\":1,\"paths\":[\"x\"]}\n";
  const auto h = RunCli("uq " + problem.string() + " -q --resume -o " + (dir / "o").string(), true);
  EXPECT_EQ(h.code, 2) << h.out;
  EXPECT_NE(h.out.find("another study"), std::string::npos) << h.out;
  fs::remove_all(dir);
}

TEST(UqCli, BadSectionWritesNothing) {
  const fs::path dir = FreshTempDir("uq_bad");
  const fs::path problem = WriteProblem(dir, Replace(kUq, "mode = 10", "mode = 20"));
  const auto r = RunCli("uq " + problem.string() + " -o " + (dir / "o").string(), true);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("uq.toml:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(": uq.input[2].mode: 20 must be in [lower, upper] = [6, 14]"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "o"));
  const auto c = RunCli("check " + problem.string(), true);
  EXPECT_EQ(c.code, 2) << c.out;
  EXPECT_NE(c.out.find("uq.input[2].mode"), std::string::npos) << c.out;
  const auto good = RunCli("check " + WriteProblem(dir / "good", kUq).string());
  EXPECT_EQ(good.code, 0) << good.out;
  EXPECT_NE(good.out.find("[uq]: 2 inputs, 16 runs"), std::string::npos) << good.out;
  fs::remove_all(dir);
}

TEST(UqCli, CheckCountsTheShippedStudy) {
  // Five fitted parameters of problems/data/seed_calibration.json and the
  // crown height; Saltelli's design, 64 · (6 + 2) runs.
  const auto c = RunCli("check " + std::string(RINGSIM_PROBLEMS_DIR) + "/uq_calibrated.toml");
  EXPECT_EQ(c.code, 0) << c.out;
  EXPECT_NE(c.out.find("[uq]: 6 inputs, 512 runs"), std::string::npos) << c.out;
}

}  // namespace
}  // namespace ringsim::testing
