// `ringsim sweep PROBLEM`: the [sweep] study of a problem file, checkpointed
// row by row into DIR/sweep.partial.csv, then DIR/sweep.csv written atomically.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "guarded.hpp"
#include "interrupt.hpp"
#include "ringsim/common/interrupted.hpp"
#include "ringsim/io/atomic_file.hpp"
#include "ringsim/io/problem_document.hpp"
#include "ringsim/io/sweep_csv.hpp"
#include "ringsim/io/sweep_section.hpp"

namespace ringsim::cli {

int RunSweep(const SweepArgs& args) {
  const InterruptScope interrupts;
  return Guarded([&] {
    const io::ProblemDocument document = io::ProblemDocument::Load(args.problem);
    inverse::SweepStudy study = io::ReadSweepSection(document);
    if (args.threads >= 0) study.options.threads = args.threads;
    const std::string dir =
        args.out_dir.empty() ? "out/" + document.Build().name + "_sweep" : args.out_dir;
    const std::string partial_path = dir + "/sweep.partial.csv";
    const std::string header = io::SweepCsvHeader(study);

    std::map<int, std::string> rows;
    if (args.resume) rows = io::ReadSweepPartial(partial_path, study);
    std::vector<int> todo;
    for (int k = 0; k < static_cast<int>(study.points.size()); ++k)
      if (!rows.count(k)) todo.push_back(k);

    // The checkpoint is rewritten from the rows kept, so a line cut short by
    // a kill does not stay in front of the new rows.
    std::filesystem::create_directories(dir);
    std::ofstream partial(partial_path, std::ios::binary | std::ios::trunc);
    if (!partial) throw std::runtime_error("cannot write " + partial_path);
    partial << header;
    for (const auto& [k, line] : rows) partial << line;
    partial.flush();

    const auto start = std::chrono::steady_clock::now();
    const std::size_t total = study.points.size();
    std::size_t finished = rows.size();
    bool write_failed = false;
    if (!args.quiet && finished)
      std::fprintf(stderr, "resuming: %zu of %zu points already done\n", finished, total);
    inverse::RunSweep(document, study, todo, [&](int k, const inverse::SweepOutcome& o) {
      // Called under RunSweep's lock, so the file and the counters need no other.
      rows[k] = io::SweepCsvRow(study, k, o);
      partial << rows[k];
      partial.flush();
      write_failed = write_failed || !partial;
      ++finished;
      if (!args.quiet) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::fprintf(stderr, "point %d done (%zu/%zu, %.1f s)%s%s\n", k, finished, total, s,
                     o.ok ? "" : "  FAILED: ", o.ok ? "" : o.message.c_str());
      }
    }, InterruptRequested);
    partial.close();
    if (write_failed) throw std::runtime_error("cannot write " + partial_path);
    // Stopped by a signal before every point ran: the checkpoint holds the
    // finished ones, sweep.csv is not written.
    if (finished < total) throw Interrupted(static_cast<long>(finished), partial_path);

    std::string csv = header;
    int failed = 0;
    for (const auto& [k, line] : rows) {
      csv += line;
      failed += io::SweepRowFailed(line) ? 1 : 0;
    }
    io::WriteFileAtomically(dir + "/sweep.csv", csv);
    // The result is complete: a later --resume must start afresh, not reuse it.
    std::filesystem::remove(partial_path);
    if (args.json) {
      nlohmann::json j = {{"points", total}, {"failed", failed}, {"csv", dir + "/sweep.csv"},
                          {"paths", study.paths}};
      std::printf("%s\n", j.dump(2).c_str());
    } else {
      std::printf("%s -> %s/sweep.csv: %zu points, %d failed\n", args.problem.c_str(), dir.c_str(), total,
                  failed);
    }
    return 0;
  });
}

}  // namespace ringsim::cli
