// `ringsim modes PROBLEM`: natural frequencies and mode shapes of the split
// ring of the problem ([ring], [ring.structure]; docs/theory.md, "Ring
// structure"). Frequencies per family on stdout (or JSON), shapes as CSV.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "guarded.hpp"
#include "ringsim/io/atomic_file.hpp"
#include "ringsim/io/enum_names.hpp"
#include "ringsim/io/problem_loader.hpp"
#include "ringsim/ring/modes.hpp"
#include "ringsim/ring/ring_model.hpp"

namespace ringsim::cli {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

const char* FamilyName(ring::ModeFamily f) { return f == ring::ModeFamily::kInPlane ? "in_plane" : "out_of_plane"; }

// The kept flexible modes' frequencies, ascending [Hz].
nlohmann::json Flexible(const ring::FamilyModes& f, int kept) {
  nlohmann::json out = nlohmann::json::array();
  for (int j = 0; j < kept; ++j) out.push_back(f.FrequencyHz(f.rigid + j));
  return out;
}

// One long table: every rigid and kept flexible mode sampled at `samples`
// angles over the arc, each shape scaled to a largest displacement of 1
// (w, v in plane; u and R·β out of plane), so the columns are dimensionless.
void AppendShapes(const ring::RingModes& m, const ring::FamilyModes& f, int kept, int samples, std::ostringstream* csv) {
  const ring::RingGeometry& g = m.geometry;
  const double R = m.section.radius_m;
  for (int j = 0; j < f.rigid + kept; ++j) {
    const Eigen::VectorXd shape = f.shapes.col(j);
    std::vector<ring::FieldValue> v(samples);
    double peak = 0.0;
    for (int k = 0; k < samples; ++k) {
      v[k] = ring::EvaluateField(g, shape, g.start_rad() + g.span_rad() * k / (samples - 1));
      const double second = f.family == ring::ModeFamily::kInPlane ? v[k].second : R * v[k].second;
      peak = std::max({peak, std::abs(v[k].first), std::abs(second)});
    }
    const double scale = peak > 0.0 ? 1.0 / peak : 1.0;
    const bool rigid = j < f.rigid;
    const int number = rigid ? j + 1 : j - f.rigid + 1;
    for (int k = 0; k < samples; ++k) {
      const double phi = g.start_rad() + g.span_rad() * k / (samples - 1);
      const double a = scale * v[k].first, b = scale * v[k].second;
      const bool in = f.family == ring::ModeFamily::kInPlane;
      char line[256];
      std::snprintf(line, sizeof line, "%s,%d,%d,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", FamilyName(f.family), number,
                    rigid ? 1 : 0, f.FrequencyHz(j), phi * 180.0 / M_PI, in ? a : 0.0, in ? b : 0.0, in ? 0.0 : a,
                    in ? 0.0 : b);
      *csv << line;
    }
  }
}

}  // namespace

int RunModes(const ModesArgs& args) {
  return Guarded([&] {
    const cycle::Problem problem = io::LoadProblem(args.problem);
    const cycle::RingSpec& r = problem.ring;
    const ring::RingStructureSpec& spec = r.structure;
    const auto t0 = Clock::now();
    const ring::SectionProperties section = ring::RectangularRingSection(
        r.face_width_m, r.radial_width_m, problem.engine.bore_m, r.youngs_modulus_Pa, r.poisson_ratio, r.density_kg_m3);
    const ring::RingFeModel model =
        ring::AssembleRing(section, ring::SplitRingGeometry(problem.ring.gap_width_m, problem.engine.bore_m, spec.elements));
    const auto t1 = Clock::now();
    const ring::RingModes modes = ring::ComputeModes(model);
    const auto t2 = Clock::now();
    const int n_in = std::min(spec.in_plane_modes, modes.in_plane.flexible());
    const int n_out = std::min(spec.out_of_plane_modes, modes.out_of_plane.flexible());

    nlohmann::ordered_json j;
    j["problem"] = problem.name;
    j["model"] = io::ToString(spec.model);
    j["elements"] = spec.elements;
    j["dofs_per_family"] = model.dofs();
    j["neutral_radius_m"] = section.radius_m;
    j["gap_at_bore_m"] = problem.ring.gap_width_m;
    j["gap_deg"] = model.geometry.gap_rad * 180.0 / M_PI;
    j["in_plane_inertia_m4"] = section.in_plane_inertia_m4;
    j["out_of_plane_inertia_m4"] = section.out_of_plane_inertia_m4;
    j["torsion_constant_m4"] = section.torsion_constant_m4;
    j["rigid_body_modes"] = modes.rigid_body_modes();
    j["rigid_residual"] = std::max(modes.in_plane.rigid_residual, modes.out_of_plane.rigid_residual);
    j["in_plane_hz"] = Flexible(modes.in_plane, n_in);
    j["out_of_plane_hz"] = Flexible(modes.out_of_plane, n_out);
    j["assemble_s"] = Seconds(t0, t1);
    j["solve_s"] = Seconds(t1, t2);
    const std::string text = j.dump(2) + "\n";

    const int samples = 4 * spec.elements + 1;
    std::ostringstream csv;
    csv << "# ringsim modes: " << problem.name << "; shapes scaled to a largest displacement of 1 "
        << "(w, v in plane; u, R*beta out of plane); phi from the gap centre\n";
    csv << "family,mode,rigid,frequency_Hz,phi_deg,w,v,u,beta\n";
    AppendShapes(modes, modes.in_plane, n_in, samples, &csv);
    AppendShapes(modes, modes.out_of_plane, n_out, samples, &csv);

    const std::string dir = args.out_dir.empty() ? "out/" + problem.name + "_modes" : args.out_dir;
    io::WriteFileAtomically(dir + "/modes.csv", csv.str());
    io::WriteFileAtomically(dir + "/modes.json", text);
    if (args.json) {
      std::fputs(text.c_str(), stdout);
      return 0;
    }
    std::printf("%s: split ring, R = %.3f mm, gap %.3f mm at the bore, %d elements -> %s/modes.csv, modes.json\n",
                problem.name.c_str(), section.radius_m * 1e3, problem.ring.gap_width_m * 1e3, spec.elements, dir.c_str());
    std::printf("  rigid-body modes: %d (3 in plane, 3 out of plane)\n", modes.rigid_body_modes());
    std::printf("  %4s  %14s  %14s\n", "mode", "in-plane [Hz]", "out-of-plane [Hz]");
    for (int k = 0; k < std::max(n_in, n_out); ++k) {
      std::printf("  %4d", k + 1);
      if (k < n_in) std::printf("  %14.2f", modes.in_plane.FrequencyHz(modes.in_plane.rigid + k));
      else std::printf("  %14s", "");
      if (k < n_out) std::printf("  %14.2f", modes.out_of_plane.FrequencyHz(modes.out_of_plane.rigid + k));
      std::printf("\n");
    }
    std::printf("  assembly %.3f s, modal analysis %.3f s\n", Seconds(t0, t1), Seconds(t1, t2));
    return 0;
  });
}

}  // namespace ringsim::cli
