// `ringsim check PROBLEM`: validate a problem file, and its study sections
// ([calibration], [optimisation], [sweep], [uq], [study]) and [section] when it has them, without running anything.
#include <cstdio>
#include <string>

#include "commands.hpp"
#include "guarded.hpp"
#include "ringsim/io/calibration_section.hpp"
#include "ringsim/io/optimisation_section.hpp"
#include "ringsim/io/problem_document.hpp"
#include "ringsim/io/problem_loader.hpp"
#include "ringsim/io/section_setup.hpp"
#include "ringsim/io/ring_model_study_section.hpp"
#include "ringsim/io/sweep_section.hpp"
#include "ringsim/io/uq_section.hpp"

namespace ringsim::cli {

int RunCheck(const std::string& path, bool quiet) {
  return Guarded([&] {
    const cycle::Problem problem = io::LoadProblem(path);
    // The study sections too, when present (their loaders read the
    // measurement files and build every operating point).
    const io::ProblemDocument document = io::ProblemDocument::Load(path);
    std::string studies;
    if (document.Has("calibration")) {
      const io::CalibrationSetup setup = io::ReadCalibrationSection(document);
      studies += ", [calibration]: " + std::to_string(setup.parameters.size()) + " parameters, " +
                 std::to_string(setup.traces.size()) + " traces";
    }
    if (document.Has("optimisation")) {
      const inverse::DesignStudy study = io::ReadOptimisationSection(document);
      studies += ", [optimisation]: " + std::to_string(study.variables.size()) + " variables, " +
                 std::to_string(study.points.size()) + " operating points";
    }
    if (document.Has("sweep")) {
      const inverse::SweepStudy study = io::ReadSweepSection(document);
      studies += ", [sweep]: " + std::to_string(study.paths.size()) + " inputs, " +
                 std::to_string(study.points.size()) + " points";
    }
    if (document.Has("uq")) {
      const inverse::UqStudy study = io::ReadUqSection(document);
      const std::size_t k = study.dimension();
      const std::size_t runs = static_cast<std::size_t>(study.options.samples) * (study.options.sobol_indices ? k + 2 : 1);
      studies += ", [uq]: " + std::to_string(k) + " inputs, " + std::to_string(runs) + " runs";
    }
    if (document.Has("study")) {
      const inverse::RingModelStudy study = io::ReadRingModelStudySection(document);
      studies += ", [study]: " + std::to_string(study.models.size()) + " models × " +
                 std::to_string(study.speeds_rpm.size()) + " speeds";
    }
    if (document.Has("section")) {
      const io::SectionSetup setup = io::ReadSectionSetup(document, problem);
      const auto& m = setup.spec.mesh;
      studies += ", [section]: " +
                 std::to_string(m.axial_elements * (m.radial_elements_core + (setup.spec.geometry.coating_thickness_m > 0.0 ? m.radial_elements_coating : 0))) + " " +
                 std::string(io::ToString(m.element)) + " elements";
    }
    if (!quiet) std::printf("%s: valid (problem '%s'%s)\n", path.c_str(), problem.name.c_str(), studies.c_str());
    return 0;
  });
}

}  // namespace ringsim::cli
