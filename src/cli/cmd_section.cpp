// `ringsim section PROBLEM`: the cross-section FE of the ring at one crank
// angle (seed §3.2; docs/theory.md, "Cross-section FE").
#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "guarded.hpp"
#include "ringsim/cycle/running_face.hpp"
#include "ringsim/cycle/simulator.hpp"
#include "ringsim/engine/engine.hpp"
#include "ringsim/io/problem_document.hpp"
#include "ringsim/io/problem_loader.hpp"
#include "ringsim/io/section_setup.hpp"
#include "ringsim/io/section_writer.hpp"

namespace ringsim::cli {
namespace {

nlohmann::ordered_json Point(const section::Extremum& e) { return {e.r_m, e.z_m}; }

}  // namespace

int RunSection(const SectionArgs& args) {
  return Guarded([&] {
    const cycle::Problem problem = io::LoadProblem(args.problem);
    const io::ProblemDocument document = io::ProblemDocument::Load(args.problem);
    const io::SectionSetup setup = io::ReadSectionSetup(document, problem);
    const bool simulated = setup.load == io::SectionLoadSource::kSimulated;
    if (args.crank_deg >= 0.0 && !simulated)
      throw InputError(args.problem, 0, "--crank-deg",
                       "the [section] load is \"pressures\" (given in the file), which has no crank angle");
    const double crank = args.crank_deg >= 0.0 ? args.crank_deg : setup.crank_deg;
    const double b = problem.ring.face_width_m;

    section::GrooveLoads g;
    g.support = setup.support;
    g.support_width_m = setup.support_width_m;
    g.lift_off = setup.lift_off;
    const double p_e = engine::ElasticPressure_Pa(problem.ring.tangential_tension_N, problem.engine.bore_m, b);
    g.elastic_pressure_Pa = setup.tension_preload ? p_e : 0.0;
    nlohmann::ordered_json loads;
    if (simulated) {
      cycle::RunOptions run;
      if (!args.quiet)
        run.progress = [](int cycle, double fraction) {
          std::fprintf(stderr, "\rcycle %d: %5.1f %%", cycle, 100.0 * fraction);
          std::fflush(stderr);
        };
      const cycle::CycleResult cycle = cycle::SimulateCycle(problem, run);
      if (!args.quiet) std::fprintf(stderr, "\r%-40s\r", "");
      const cycle::RunningFaceState f = cycle::RunningFaceAt(problem, cycle, crank);
      g.top_Pa = g.back_Pa = f.cylinder_Pa;  // SPEC §2: p_c above and behind the ring
      g.below_Pa = f.below_ring_Pa;
      // x runs from the combustion-side (top) edge at x_m.front(): z = b − (x − x_front).
      for (std::size_t i = f.x_m.size(); i-- > 0;) {
        g.running_z_m.push_back(b - (f.x_m[i] - f.x_m.front()));
        g.running_Pa.push_back(f.film_Pa[i] + f.asperity_Pa[i]);
      }
      loads["source"] = "simulated";
      loads["crank_deg"] = f.crank_deg;
      loads["h_min_m"] = f.h_min_m;
      loads["cylinder_Pa"] = f.cylinder_Pa;
      loads["below_ring_Pa"] = f.below_ring_Pa;
      loads["film_N_per_m"] = f.film_N_per_m;
      loads["cycle_film_N_per_m"] = f.cycle_film_N_per_m;
      loads["asperity_N_per_m"] = f.asperity_N_per_m;
      loads["applied_N_per_m"] = f.applied_N_per_m;
      loads["running_face_p_max_Pa"] = *std::max_element(g.running_Pa.begin(), g.running_Pa.end());
    } else {
      g.below_Pa = 0.0;
      g.top_Pa = setup.top_Pa;
      g.back_Pa = setup.back_Pa;
      g.running_z_m = {0.0};
      g.running_Pa = {setup.running_Pa};
      loads["source"] = "pressures";
      loads["top_Pa"] = setup.top_Pa;
      loads["back_Pa"] = setup.back_Pa;
      loads["running_Pa"] = setup.running_Pa;
    }
    loads["elastic_pressure_Pa"] = g.elastic_pressure_Pa;
    loads["gauge_reference_Pa"] = g.below_Pa;

    const section::SectionModel model(setup.spec);
    const section::SectionResult r = section::SolveSection(model, section::GrooveSectionLoads(setup.spec, g));
    const section::SectionSummary& s = r.summary;
    nlohmann::ordered_json j;
    j["problem"] = problem.name;
    j["termination"] = section::ToString(s.termination);
    j["message"] = s.message;
    j["elements"] = s.elements;
    j["nodes"] = s.nodes;
    j["element_type"] = io::ToString(setup.spec.mesh.element);
    j["support"] = io::ToString(setup.support);
    j["coating_thickness_m"] = setup.spec.geometry.coating_thickness_m;
    j["von_mises_max_Pa"] = r.von_mises_max.value;
    j["von_mises_max_location_m"] = Point(r.von_mises_max);
    j["shear_max_Pa"] = r.shear_max.value;
    j["shear_max_location_m"] = Point(r.shear_max);
    j["tau_rz_max_Pa"] = r.rz_shear_max.value;
    j["displacement_max_m"] = r.displacement_max.value;
    j["interface_displacement_max_m"] = r.interface_displacement_max.value;
    j["interface_displacement_max_location_m"] = Point(r.interface_displacement_max);
    j["interface_normal_stress_max_Pa"] = r.interface_normal_max.value;
    j["interface_shear_stress_max_Pa"] = r.interface_shear_max.value;
    j["support_force_N"] = r.support_force_N_per_rad * 2.0 * M_PI;
    j["applied_force_r_N"] = r.applied_force_r_N_per_rad * 2.0 * M_PI;
    j["applied_force_z_N"] = r.applied_force_z_N_per_rad * 2.0 * M_PI;
    j["loads"] = loads;
    j["free_dofs"] = s.free_dofs;
    j["contact_iterations"] = s.contact_iterations;
    j["relative_residual"] = s.relative_residual;
    j["assemble_s"] = s.assemble_s;
    j["solve_s"] = s.solve_s;
    j["total_s"] = s.total_s;
    const std::string text = j.dump(2) + "\n";
    const std::string dir = args.out_dir.empty() ? "out/" + problem.name + "_section" : args.out_dir;
    io::WriteSectionOutputs(dir, model, r, text);
    if (args.json) {
      std::fputs(text.c_str(), stdout);
    } else {
      std::printf("%s: cross-section FE, %d %s elements, %d nodes -> %s/section.vtu, section.json\n",
                  problem.name.c_str(), s.elements, io::ToString(setup.spec.mesh.element).data(), s.nodes,
                  dir.c_str());
      if (simulated)
        std::printf("  loads at %.1f deg: p_c %.4g MPa, p_l %.4g MPa, h_m %.3g um, film peak %.4g MPa\n",
                    loads["crank_deg"].get<double>(), g.top_Pa * 1e-6, g.below_Pa * 1e-6,
                    loads["h_min_m"].get<double>() * 1e6, loads["running_face_p_max_Pa"].get<double>() * 1e-6);
      std::printf("  von Mises max       %10.4g MPa at r = %.4f mm, z = %.4f mm\n", r.von_mises_max.value * 1e-6,
                  r.von_mises_max.r_m * 1e3, r.von_mises_max.z_m * 1e3);
      std::printf("  shear max           %10.4g MPa ((s1 - s3)/2), |tau_rz| max %.4g MPa\n", r.shear_max.value * 1e-6,
                  r.rz_shear_max.value * 1e-6);
      std::printf("  interface |u| max   %10.4g um at z = %.4f mm; |sigma_n| max %.4g MPa, |tau| max %.4g MPa\n",
                  r.interface_displacement_max.value * 1e6, r.interface_displacement_max.z_m * 1e3,
                  r.interface_normal_max.value * 1e-6, r.interface_shear_max.value * 1e-6);
      std::printf("  %s; residual %.2e; %.3f s\n", s.message.c_str(), s.relative_residual, s.total_s);
    }
    return s.termination == section::SectionTermination::kConverged ? 0 : 3;
  });
}

}  // namespace ringsim::cli
