// Robustness sweep (issue 9, part 3): random valid problems drawn around a
// shipped problem inside the documented ranges (docs/formats.md), each run
// in a child process under a time limit. Every run must end either with a
// finite cycle whose rows satisfy the radial balance, or with a SolverError
// naming the crank angle, the iteration and the residual. Anything else —
// a NaN, an unbalanced row, an unclear error, another exception, a crash, a
// hang — is a silent failure. docs/reliability.md has the command and figures.
//
//   ringsim_robustness [--count N] [--seed S] [--first I] [--timeout-s T]
//                      [--base FILE] [--dump DIR] [--max-reported N] [--verbose]
//
// Problem i is drawn from its own generator seeded by (seed, i), so
// `--first i --count 1` reruns one problem of a long sweep; --dump writes
// every failed problem's TOML there. Exit 0 when there is no silent failure
// and at most --max-reported reported failures (default: 1 % of the runs).
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ringsim/common/fp_exceptions.hpp"
#include "ringsim/common/input_error.hpp"
#include "ringsim/cycle/simulator.hpp"
#include "ringsim/io/problem_document.hpp"

namespace {

using ringsim::io::ProblemDocument;

struct Options {
  int count = 300;
  unsigned seed = 1;
  int first = 0;
  double timeout_s = 20.0;
  std::string base;
  std::string dump_dir;
  int max_reported = -1;  // -1: 1 % of count
  bool verbose = false;
};

// One drawn problem: the TOML text and a short description of its models.
struct Drawn {
  std::string text;
  std::string label;
};

class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  double Uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  double LogUniform(double lo, double hi) { return std::exp(Uniform(std::log(lo), std::log(hi))); }
  int Int(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool Chance(double p) { return Uniform(0.0, 1.0) < p; }
  template <class T>
  const T& Pick(const std::vector<T>& v) { return v[static_cast<std::size_t>(Int(0, static_cast<int>(v.size()) - 1))]; }

 private:
  std::mt19937_64 rng_;
};

// Removes the line `key = …` of `section` from TOML text (the keys a model
// change makes invalid, e.g. crown_height_um for a Bernstein profile).
std::string RemoveKey(std::string text, const std::string& section, const std::string& key) {
  const std::string header = "[" + section + "]";
  std::size_t at = text.find("\n" + header);
  if (at == std::string::npos) return text;
  at += header.size() + 1;
  const std::size_t end = text.find("\n[", at);
  std::size_t pos = at;
  while (pos < end && pos != std::string::npos) {
    const std::size_t eol = text.find('\n', pos + 1);
    const std::size_t line_begin = pos + 1;
    std::size_t k = line_begin;
    while (k < text.size() && (text[k] == ' ' || text[k] == '\t')) ++k;
    if (text.compare(k, key.size(), key) == 0) {
      std::size_t after = k + key.size();
      while (after < text.size() && text[after] == ' ') ++after;
      if (after < text.size() && text[after] == '=') {
        text.erase(line_begin, (eol == std::string::npos ? text.size() : eol + 1) - line_begin);
        return text;
      }
    }
    pos = eol;
  }
  return text;
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// A TOML array of numbers (appended piece by piece: GCC 12 warns,
// -Wrestrict, on "literal" + std::string).
std::string Array(std::initializer_list<double> values) {
  std::string out(1, '[');
  for (double v : values) {
    if (out.size() > 1) out += ", ";
    out += Num(v);
  }
  out += ']';
  return out;
}

// Draws problem i around the base file. The envelope is the documented
// ranges narrowed to engines that exist (passenger car to heavy duty):
// every value is inside docs/formats.md's "allowed" column.
Drawn DrawProblem(const std::string& base_text, const std::string& base_dir, unsigned seed, int index) {
  Draw d(std::uint64_t(seed) * 0x9E3779B97F4A7C15ull + std::uint64_t(index) * 0xBF58476D1CE4E5B9ull + 1);
  std::string text = base_text;
  std::ostringstream label;

  // Model choices first (they decide which keys exist).
  const bool two_d = d.Chance(0.25);
  const bool elastic = two_d && d.Chance(0.4);
  const bool jfo = d.Chance(0.45);
  const bool starved = jfo && d.Chance(0.4);
  const bool liner_supply = starved && d.Chance(0.5);
  const bool quasi_static_drawn = !two_d && d.Chance(0.08);
  const std::string profile = d.Pick<std::string>({"parabolic", "parabolic", "asymmetric", "bernstein"});
  const std::string viscosity = d.Pick<std::string>({"houpert", "houpert", "barus", "isoviscous"});
  const bool shear_thinning = d.Chance(0.25);
  const bool contact = d.Chance(0.92);
  // Quasi-static mode needs asperity contact (a load-time rule: at a dead
  // centre nothing else carries the ring, cycle::kQuasiStaticNeedsContact).
  const bool quasi_static = quasi_static_drawn && contact;
  // A profile change swaps keys, and a document is valid after every edit:
  // the new type and its keys go into the text before it is parsed.
  if (profile != "parabolic") {
    text = RemoveKey(text, "ring.profile", "crown_height_um");
    if (profile == "bernstein") text = RemoveKey(text, "ring.profile", "offset_um");
    const std::string from = "type = \"parabolic\"";
    const std::size_t at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("the base file has no parabolic [ring.profile]");
    std::string to;
    if (profile == "asymmetric") {
      to = "type = \"asymmetric\"\ncrown_height_top_um = " + Num(d.LogUniform(2.0, 30.0)) +
           "\ncrown_height_bottom_um = " + Num(d.LogUniform(2.0, 30.0));
    } else {
      const double top = d.LogUniform(3.0, 30.0), bottom = d.LogUniform(3.0, 30.0);
      to = "type = \"bernstein\"\nbernstein_um = " +
           Array({top, -d.Uniform(0.0, 0.8) * top, -d.Uniform(0.0, 0.8) * bottom, bottom});
    }
    text.replace(at, from.size(), to);
  }

  ProblemDocument doc = ProblemDocument::FromText(text, "drawn_" + std::to_string(index) + ".toml", base_dir);
  // Literal edits: the document is only built (validated) once all are made,
  // since an intermediate text may lack a key the new model requires.
  auto set = [&doc](const char* path, double v) { doc.SetLiteral(path, Num(v)); };
  auto lit = [&doc](const char* path, const std::string& v) { doc.SetLiteral(path, v); };

  // Engine: bore 60–160 mm, stroke/bore 0.8–1.3, l/r 3–4.5, 600–6500 rpm.
  const double bore = d.Uniform(60.0, 160.0);
  const double stroke = bore * d.Uniform(0.8, 1.3);
  set("engine.bore_mm", bore);
  set("engine.stroke_mm", stroke);
  set("engine.conrod_mm", 0.5 * stroke * d.Uniform(3.0, 4.5));
  set("engine.speed_rpm", d.LogUniform(600.0, 6500.0));
  // Wiebe gas pressure: heat release ∝ displacement (1–2.5 kJ per litre).
  const double litres = 0.25 * std::numbers::pi * bore * bore * stroke * 1e-6;
  set("cylinder_pressure.compression_ratio", d.Uniform(8.0, 18.0));
  set("cylinder_pressure.polytropic_index", d.Uniform(1.25, 1.38));
  set("cylinder_pressure.intake_pressure_bar", d.Uniform(0.4, 2.5));
  set("cylinder_pressure.heat_release_J", litres * d.Uniform(0.0, 2500.0));
  set("cylinder_pressure.combustion_start_deg", d.Uniform(330.0, 360.0));
  set("cylinder_pressure.combustion_duration_deg", d.Uniform(30.0, 80.0));
  set("below_ring.fraction", d.Uniform(0.05, 0.4));
  // Ring: face 0.8–3 mm, elastic pressure 0.1–0.4 MPa (F_t = p_e D b / 2).
  const double b = d.Uniform(0.8, 3.0);
  set("ring.face_width_mm", b);
  set("ring.radial_width_mm", bore / 89.04 * d.Uniform(2.5, 4.0));
  set("ring.tangential_tension_N", 0.5 * d.Uniform(0.1, 0.4) * bore * b);
  label << (two_d ? "2d" : "1d") << ' ' << (elastic ? "elastic" : "rigid") << ' '
        << (jfo ? "jfo" : "ss") << ' ' << (starved ? (liner_supply ? "starved-liner" : "starved") : "flooded")
        << ' ' << profile << ' ' << viscosity << (shear_thinning ? "+cross" : "") << (contact ? "" : " smooth")
        << (quasi_static ? " quasi-static" : "");
  if (profile == "parabolic") {
    set("ring.profile.crown_height_um", d.LogUniform(2.0, 30.0));
    set("ring.profile.offset_um", d.Uniform(-0.3, 0.3) * 500.0 * b);
  } else if (profile == "asymmetric") {
    set("ring.profile.offset_um", d.Uniform(-0.3, 0.3) * 500.0 * b);
  }
  // Liner and oil.
  const double t_tdc = d.Uniform(80.0, 180.0);
  set("liner.temperature_tdc_C", t_tdc);
  set("liner.temperature_bdc_C", t_tdc - d.Uniform(0.0, 60.0));
  if (!contact) lit("contact.model", "\"none\"");
  set("contact.liner_ra_um", d.LogUniform(0.08, 0.6));
  set("contact.ring_ra_um", d.LogUniform(0.08, 0.6));
  set("contact.zeta_kappa_sigma", d.Uniform(0.02, 0.08));
  set("contact.sigma_over_kappa", d.LogUniform(1e-3, 1e-2));
  set("contact.boundary_shear_coefficient", d.Uniform(0.05, 0.35));
  const double nu40 = d.LogUniform(20.0, 160.0);
  set("oil.kinematic_viscosity_40C_cSt", nu40);
  set("oil.kinematic_viscosity_100C_cSt", nu40 / d.Uniform(4.5, 8.0));
  set("oil.pressure_viscosity_per_GPa", d.Uniform(8.0, 25.0));
  if (viscosity != "houpert") lit("oil.viscosity_model", "\"" + viscosity + "\"");
  if (viscosity == "isoviscous") set("oil.dynamic_viscosity_mPa_s", d.LogUniform(3.0, 40.0));
  if (shear_thinning) {
    lit("oil.shear_thinning", "true");
    set("oil.cross_beta", d.LogUniform(1e-7, 1e-5));
    set("oil.second_newtonian_ratio", d.Uniform(0.2, 0.8));
  }
  // Solver: coarse grids so that one run takes well under a couple of seconds.
  if (jfo) lit("solver.cavitation", "\"jfo\"");
  if (starved) {
    lit("solver.inlet", "\"starved\"");
    set("solver.supply_film_um", d.LogUniform(0.3, 5.0));
    if (liner_supply) lit("solver.supply", "\"liner\"");
  }
  if (quasi_static) lit("solver.mode", "\"quasi_static\"");
  if (two_d) {
    lit("solver.conjunction", "\"2d\"");
    lit("solver.nodes", std::to_string(d.Int(24, 36)));
    lit("solver.phi_nodes", std::to_string(d.Pick<int>({24, 32, 36})));
    set("solver.crank_step_deg", 4.0);
    set("ring.gap_width_mm", d.Uniform(0.1, 0.4));
    const double a2 = d.Uniform(0.0, 1.0), a4 = d.Uniform(0.0, 0.5);
    lit("bore.distortion_orders", "[2, 4]");
    lit("bore.distortion_cos_um", Array({a2, a4}));
    if (elastic) {
      lit("ring.model", "\"elastic\"");
      lit("ring.structure.elements", "36");
      lit("ring.structure.in_plane_modes", std::to_string(d.Int(6, 12)));
      lit("ring.structure.out_of_plane_modes", "0");
      lit("ring.structure.max_coupling_iterations", "80");
      lit("ring.structure.coupling_relaxation", "0.5");
    }
  } else {
    lit("solver.nodes", std::to_string(d.Int(40, 80)));
    set("solver.crank_step_deg", d.Pick<double>({1.0, 2.0, 2.0, 3.0}));
  }
  return {doc.text(), label.str()};
}

enum class Outcome { kOk, kReported, kSilent };

struct RunResult {
  std::string status;  // ok | solver_error | <silent kind>
  std::string message;
  double seconds = 0.0;
};

Outcome Classify(const std::string& status) {
  if (status == "ok") return Outcome::kOk;
  if (status == "solver_error") return Outcome::kReported;
  return Outcome::kSilent;
}

// In the child: the checks of one run, as "status\tmessage".
std::string CheckOne(const std::string& text, const std::string& base_dir, int index) {
  ringsim::cycle::Problem problem;
  try {
    problem = ProblemDocument::FromText(text, "drawn_" + std::to_string(index) + ".toml", base_dir).Build();
  } catch (const ringsim::InputError& e) {
    return std::string("invalid_draw\t") + e.what();  // the generator left the documented ranges
  }
  try {
    const ringsim::cycle::CycleResult r = ringsim::cycle::SimulateCycle(problem);
    if (r.steps.empty()) return "empty_result\tno crank steps";
    // Balance tolerance: the solver's, with room for the reported residual's rounding.
    const double tol = std::max(10.0 * problem.cycle.load_tolerance, 1e-6);
    double worst = 0.0, worst_deg = 0.0;
    for (const auto& row : r.steps) {
      const double values[] = {row.h_min_m, row.friction_N, row.power_W, row.hydrodynamic_load_N,
                               row.asperity_load_N, row.oil_flow_kg_s, row.p_max_Pa, row.oil_content_kg};
      for (double v : values)
        if (!std::isfinite(v))
          return "nonfinite\tcrank angle " + Num(row.crank_deg) + ": a non-finite value in a returned result";
      if (!(row.h_min_m > 0.0)) return "nonpositive_film\tcrank angle " + Num(row.crank_deg);
      // Film fractions (JFO θ, the cavitated share of the face): in [0, 1],
      // to roundoff (a θ < 0 is liquid drained out of a gas-filled cell).
      constexpr double kFractionSlack = 1e-9;
      for (double f : {row.trailing_film_fraction, row.cavitated_fraction})
        if (!(f >= -kFractionSlack && f <= 1.0 + kFractionSlack))
          return "fraction_out_of_range\tcrank angle " + Num(row.crank_deg) + ": trailing film fraction " +
                 Num(row.trailing_film_fraction) + ", cavitated fraction " + Num(row.cavitated_fraction);
      const double residual =
          std::abs(row.hydrodynamic_load_N + row.asperity_load_N - row.applied_load_N) / row.applied_load_N;
      if (residual > worst) worst = residual, worst_deg = row.crank_deg;
    }
    if (!std::isfinite(r.summary.cycle_mean_power_W) || !std::isfinite(r.summary.fmep_Pa))
      return "nonfinite\tsummary";
    if (worst > tol)
      return "unbalanced\tcrank angle " + Num(worst_deg) + ": relative radial residual " + Num(worst) +
             " > " + Num(tol);
    std::string note = "P " + Num(r.summary.cycle_mean_power_W) + " W, h_min " +
                       Num(std::min({r.strokes[0].h_min_m, r.strokes[1].h_min_m, r.strokes[2].h_min_m,
                                     r.strokes[3].h_min_m}) * 1e6) + " um, " + r.summary.message;
    for (const auto& w : r.summary.warnings) note += "; warning: " + w;
    return "ok\t" + note;
  } catch (const ringsim::SolverError& e) {
    const std::string m = e.what();
    // A reported failure must say where and how far it got (issue 9).
    const bool where = m.find("crank angle") != std::string::npos;
    const bool iteration = m.find("iteration") != std::string::npos;
    const bool residual = m.find("residual") != std::string::npos || m.find("change") != std::string::npos;
    if (m.find(" is nan") != std::string::npos || m.find(" is inf") != std::string::npos ||
        m.find(" is -inf") != std::string::npos)
      return "nonfinite_caught\t" + m;  // the final guard caught it: still a defect to fix
    if (!(where && iteration && residual)) return "unclear_error\t" + m;
    return "solver_error\t" + m;
  } catch (const ringsim::InputError& e) {
    return std::string("input_error_in_run\t") + e.what();
  } catch (const std::exception& e) {
    return std::string("exception\t") + e.what();
  }
}

RunResult RunInChild(const std::string& text, const std::string& base_dir, int index, double timeout_s) {
  RunResult out;
  const auto t0 = std::chrono::steady_clock::now();
  int fds[2];
  if (pipe(fds) != 0) return {"harness_error", "pipe failed", 0.0};
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) return {"harness_error", "fork failed", 0.0};
  if (pid == 0) {
    close(fds[0]);
    const std::string line = CheckOne(text, base_dir, index);
    std::size_t done = 0;
    while (done < line.size()) {
      const ssize_t w = write(fds[1], line.data() + done, line.size() - done);
      if (w <= 0) break;
      done += static_cast<std::size_t>(w);
    }
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  std::string received;
  bool timed_out = false;
  char buf[4096];
  for (;;) {
    const double left = timeout_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (left <= 0.0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(std::ceil(left * 1000.0)));
    if (ready == 0) continue;
    if (ready < 0) break;
    const ssize_t n = read(fds[0], buf, sizeof buf);
    if (n <= 0) break;  // the child closed the pipe
    received.append(buf, static_cast<std::size_t>(n));
  }
  close(fds[0]);
  if (timed_out) kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (timed_out) return {"hang", "no result within " + Num(timeout_s) + " s (killed)", out.seconds};
  if (WIFSIGNALED(status))
    return {"crash", std::string("signal ") + std::to_string(WTERMSIG(status)) + " (" +
                         strsignal(WTERMSIG(status)) + ")", out.seconds};
  const std::size_t tab = received.find('\t');
  if (tab == std::string::npos) return {"crash", "no result from the child: " + received, out.seconds};
  out.status = received.substr(0, tab);
  out.message = received.substr(tab + 1);
  return out;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "cannot read %s\n", path.c_str());
    std::exit(2);
  }
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Options Parse(int argc, char** argv) {
  Options o;
#ifdef RINGSIM_PROBLEMS_DIR
  o.base = std::string(RINGSIM_PROBLEMS_DIR) + "/seed_engine_1500rpm.toml";
#endif
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--count") o.count = std::stoi(next());
    else if (a == "--seed") o.seed = static_cast<unsigned>(std::stoul(next()));
    else if (a == "--first") o.first = std::stoi(next());
    else if (a == "--timeout-s") o.timeout_s = std::stod(next());
    else if (a == "--base") o.base = next();
    else if (a == "--dump") o.dump_dir = next();
    else if (a == "--max-reported") o.max_reported = std::stoi(next());
    else if (a == "--verbose" || a == "-v") o.verbose = true;
    else {
      std::fprintf(stderr,
                   "usage: %s [--count N] [--seed S] [--first I] [--timeout-s T] [--base FILE] [--dump DIR] "
                   "[--max-reported N] [--verbose]\n",
                   argv[0]);
      std::exit(2);
    }
  }
  if (o.base.empty()) {
    std::fprintf(stderr, "--base FILE is required\n");
    std::exit(2);
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  ringsim::EnableFloatingPointExceptions();  // a trap in a child is a crash of that run
  const Options opt = Parse(argc, argv);
  const std::string base_text = ReadFile(opt.base);
  const std::string base_dir = std::filesystem::path(opt.base).parent_path().string();
  if (!opt.dump_dir.empty()) std::filesystem::create_directories(opt.dump_dir);
  std::map<std::string, int> by_status;
  std::map<std::string, int> ok_by_model, failed_by_model;
  int ok = 0, reported = 0, silent = 0;
  double total_s = 0.0, slowest_s = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < opt.count; ++k) {
    const int index = opt.first + k;
    Drawn drawn;
    RunResult r;
    try {
      drawn = DrawProblem(base_text, base_dir, opt.seed, index);
      r = RunInChild(drawn.text, base_dir, index, opt.timeout_s);
    } catch (const std::exception& e) {  // the base file does not take the edits
      r = {"invalid_draw", e.what(), 0.0};
    }
    ++by_status[r.status];
    const Outcome o = Classify(r.status);
    (o == Outcome::kOk ? ok : o == Outcome::kReported ? reported : silent)++;
    total_s += r.seconds;
    slowest_s = std::max(slowest_s, r.seconds);
    if (o != Outcome::kOk && !opt.dump_dir.empty()) {
      std::ofstream(opt.dump_dir + "/drawn_" + std::to_string(index) + ".toml") << drawn.text;
    }
    if (opt.verbose || o != Outcome::kOk)
      std::printf("%5d  %-14s %6.2f s  %-52s %s\n", index, r.status.c_str(), r.seconds, drawn.label.c_str(),
                  r.message.c_str());
    std::fflush(stdout);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const int max_reported = opt.max_reported >= 0 ? opt.max_reported : opt.count / 100;
  std::printf("\nrobustness sweep: seed %u, problems %d..%d (%d drawn)\n", opt.seed, opt.first,
              opt.first + opt.count - 1, opt.count);
  std::printf("  ok %d, reported solver errors %d (%.2f %%), silent failures %d\n", ok, reported,
              opt.count > 0 ? 100.0 * reported / opt.count : 0.0, silent);
  for (const auto& [status, n] : by_status) std::printf("  %-20s %d\n", status.c_str(), n);
  std::printf("  wall %.1f s, mean %.2f s per run, slowest %.2f s\n", wall,
              opt.count > 0 ? total_s / opt.count : 0.0, slowest_s);
  const bool pass = silent == 0 && reported <= max_reported;
  std::printf("%s (at most %d reported failures allowed, no silent one)\n", pass ? "PASS" : "FAIL", max_reported);
  return pass ? 0 : 1;
}
