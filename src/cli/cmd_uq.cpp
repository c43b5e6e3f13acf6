// `ringsim uq PROBLEM`: the [uq] study of a problem file. Runs are
// checkpointed as they finish (DIR/uq.partial.jsonl; one file per MPI rank),
// then uq.json, samples.csv, bands.csv and convergence.csv are written
// atomically by rank 0 and the checkpoints removed.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "commands.hpp"
#include "guarded.hpp"
#include "interrupt.hpp"
#include "ringsim/common/interrupted.hpp"
#include "ringsim/io/atomic_file.hpp"
#include "ringsim/io/problem_document.hpp"
#include "ringsim/io/uq_checkpoint.hpp"
#include "ringsim/io/uq_section.hpp"
#include "ringsim/io/uq_writer.hpp"
#include "uq_ranks.hpp"

namespace ringsim::cli {

namespace {

namespace fs = std::filesystem;

std::string RankCheckpoint(const std::string& dir, int rank) {
  return dir + (rank == 0 ? "/uq.partial.jsonl" : "/uq.partial." + std::to_string(rank) + ".jsonl");
}

// Every checkpoint of DIR: rank 0's and those other ranks left behind.
std::vector<std::string> Checkpoints(const std::string& dir) {
  std::vector<std::string> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("uq.partial.", 0) == 0 && name.size() > 6 && name.substr(name.size() - 6) == ".jsonl")
      out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void PrintSummary(const std::string& problem, const std::string& dir, const inverse::UqDesign& design,
                  const inverse::UqResult& r) {
  std::printf("%s -> %s/uq.json: %d samples, %zu runs, %d failed\n\n", problem.c_str(), dir.c_str(),
              design.base_samples, design.runs.size(), r.failed);
  std::printf("%-26s %12s %12s %12s %12s %12s\n", "output", "mean", "std", "p05", "p50", "p95");
  for (std::size_t o = 0; o < r.output_names.size(); ++o) {
    const auto& s = r.outputs[o];
    std::printf("%-26s %12.5g %12.5g %12.5g %12.5g %12.5g\n", r.output_names[o].c_str(), s.mean, s.std, s.p05,
                s.p50, s.p95);
  }
  if (r.sobol.empty()) return;
  std::printf("\nSobol' indices (first / total) of cycle_mean_power_W and fmep_Pa\n");
  for (std::size_t i = 0; i < design.paths.size(); ++i)
    std::printf("%-40s %8.3f / %-8.3f %8.3f / %-8.3f\n", design.paths[i].c_str(), r.sobol[0][i].first,
                r.sobol[0][i].total, r.sobol[1][i].first, r.sobol[1][i].total);
}

}  // namespace

int RunUq(const UqArgs& args) {
  const UqRanks ranks;
  const bool root = ranks.rank() == 0;
  // Set once the todo list is out: from then on the ranks wait for each
  // other, so a rank that fails must take the others down with it.
  bool shared = false;
  const InterruptScope interrupts;
  const int code = Guarded([&] {
    const io::ProblemDocument document = io::ProblemDocument::Load(args.problem);
    inverse::UqStudy study = io::ReadUqSection(document);
    // Under mpirun the ranks share the cores: one thread each unless told.
    if (args.threads >= 0) study.options.threads = args.threads;
    else if (ranks.size() > 1 && study.options.threads == 0) study.options.threads = 1;
    const inverse::UqDesign design = inverse::BuildUqDesign(study);
    const std::string dir = args.out_dir.empty() ? "out/" + document.Build().name + "_uq" : args.out_dir;
    const std::string header = io::UqCheckpointHeader(design);
    const std::size_t total = design.runs.size();

    // Rank 0 gathers what earlier runs finished into its own checkpoint and
    // sends the rest out; a bad checkpoint stops every rank (an empty list
    // with a −1 flag), so none waits for a broadcast that never comes.
    std::map<int, inverse::SweepOutcome> done;
    std::vector<int> message;
    if (root) {
      try {
        if (args.resume)
          for (const auto& path : Checkpoints(dir))
            for (auto& [k, o] : io::ReadUqCheckpoint(path, design)) done.emplace(k, std::move(o));
        fs::create_directories(dir);
        std::string kept = header;
        for (const auto& [k, o] : done) kept += io::UqCheckpointLine(design, k, o);
        for (const auto& path : Checkpoints(dir)) fs::remove(path);
        io::WriteFileAtomically(RankCheckpoint(dir, 0), kept);
        message.push_back(static_cast<int>(done.size()));
        for (int k = 0; k < static_cast<int>(total); ++k)
          if (!done.count(k)) message.push_back(k);
      } catch (...) {
        ranks.Broadcast({-1});
        throw;
      }
    }
    message = ranks.Broadcast(message);
    if (message.empty() || message[0] < 0) return 2;  // rank 0 reported it
    shared = true;
    std::vector<int> mine;
    for (std::size_t t = 1; t < message.size(); ++t)
      if (static_cast<int>((t - 1) % static_cast<std::size_t>(ranks.size())) == ranks.rank())
        mine.push_back(message[t]);

    const std::string own = RankCheckpoint(dir, ranks.rank());
    std::ofstream partial(own, std::ios::binary | (root ? std::ios::app : std::ios::trunc));
    if (!partial) throw std::runtime_error("cannot write " + own);
    if (!root) partial << header;
    std::string lines;  // this rank's new runs, for the gather
    const auto start = std::chrono::steady_clock::now();
    std::size_t finished = static_cast<std::size_t>(message[0]);
    bool write_failed = false;
    if (!args.quiet && root && finished)
      std::fprintf(stderr, "resuming: %zu of %zu runs already done\n", finished, total);
    const std::string who = ranks.size() > 1 ? "[rank " + std::to_string(ranks.rank()) + "] " : "";
    inverse::SweepStudy runs;
    runs.paths = design.paths;
    runs.points = design.runs;
    runs.options.threads = study.options.threads;
    std::vector<char> ran(total, 0);
    const auto outcomes = inverse::RunSweep(document, runs, mine, [&](int k, const inverse::SweepOutcome& o) {
      // Called under RunSweep's lock, so the file and the counters need no other.
      ran[static_cast<std::size_t>(k)] = 1;
      const std::string line = io::UqCheckpointLine(design, k, o);
      partial << line;
      partial.flush();
      write_failed = write_failed || !partial;
      lines += line;
      ++finished;
      if (!args.quiet) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::fprintf(stderr, "%ssample %d (%s %d) done (%zu/%zu, %.1f s)%s%s\n", who.c_str(), k,
                     inverse::BlockName(k / design.base_samples).c_str(), k % design.base_samples, finished, total,
                     s, o.ok ? "" : "  FAILED: ", o.ok ? "" : o.message.c_str());
      }
    }, InterruptRequested);
    partial.close();
    if (write_failed) throw std::runtime_error("cannot write " + own);
    // Stopped by a signal before this rank's runs were all done: its
    // checkpoint keeps the finished ones; with several ranks the Abort below
    // ends the others (their checkpoints are flushed run by run too).
    const std::size_t skipped = static_cast<std::size_t>(
        std::count_if(mine.begin(), mine.end(), [&](int k) { return !ran[static_cast<std::size_t>(k)]; }));
    if (skipped > 0) throw Interrupted(static_cast<long>(finished), own);

    // The other ranks' runs reach rank 0 as checkpoint lines: the same
    // exact decoding as a resume, so the ranks' count never shows in a result.
    const std::string gathered = ranks.Gather(lines);
    if (!root) return 0;
    std::vector<inverse::SweepOutcome> all(total);
    for (auto& [k, o] : done) all[static_cast<std::size_t>(k)] = std::move(o);
    for (int k : mine) all[static_cast<std::size_t>(k)] = outcomes[static_cast<std::size_t>(k)];
    if (ranks.size() > 1)
      for (auto& [k, o] : io::ParseUqCheckpoint(header + gathered, "gathered runs", design))
        if (std::find(mine.begin(), mine.end(), k) == mine.end()) all[static_cast<std::size_t>(k)] = std::move(o);

    const inverse::UqResult result = inverse::AnalyseUq(study, design, all);
    io::WriteUqOutputs(dir, study, design, all, result);
    // The result is complete: a later --resume must start afresh, not reuse it.
    for (const auto& path : Checkpoints(dir)) fs::remove(path);
    if (args.json) std::printf("%s", io::UqJson(study, design, result).c_str());
    else PrintSummary(args.problem, dir, design, result);
    return 0;
  });
  if (code != 0 && shared) ranks.Abort(code);
  return code;
}

}  // namespace ringsim::cli
