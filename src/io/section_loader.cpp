// [section] table loader (see header; keys in docs/formats.md).
#include <cmath>

#include "ringsim/common/input_error.hpp"
#include "ringsim/io/section_setup.hpp"
#include "study_section.hpp"
#include "toml_section.hpp"

namespace ringsim::io {

using detail::Range;
using detail::Section;

SectionSetup ReadSectionSetup(const ProblemDocument& document, const cycle::Problem& problem) {
  const std::string& file = document.file_label();
  const toml::table root = detail::ParseRoot(document);
  const detail::Document doc{file, document.text()};
  const Section top(doc, &root, "", 0);
  const Section s = top.Sub("section");
  s.CheckKeys({"coating_thickness_um", "core_youngs_modulus_GPa", "core_poisson_ratio",
               "coating_youngs_modulus_GPa", "coating_poisson_ratio", "element", "radial_elements_core",
               "radial_elements_coating", "axial_elements", "grading", "support", "support_width_mm",
               "lift_off", "load", "crank_deg", "tension_preload", "top_pressure_MPa", "back_pressure_MPa",
               "running_pressure_MPa"});

  SectionSetup out;
  section::SectionSpec& spec = out.spec;
  // The running face is on the bore: r_out = D/2 (SPEC §1, rigid round bore).
  const double width = problem.ring.radial_width_m;
  spec.geometry.radial_width_m = width;
  spec.geometry.inner_radius_m = 0.5 * problem.engine.bore_m - width;
  spec.geometry.axial_width_m = problem.ring.face_width_m;
  if (s.ReadSi("coating_thickness_um", detail::kMicro, detail::kNonNegative, &spec.geometry.coating_thickness_m) &&
      !(spec.geometry.coating_thickness_m < width))
    s.Fail("coating_thickness_um", s.Written("coating_thickness_um") +
                                       " must be less than the ring's radial width (ring.radial_width_mm = " +
                                       detail::Pretty(width * 1e3) + " mm = " + detail::Pretty(width * 1e6) +
                                       " um): the coating would replace the whole section");
  s.ReadSi("core_youngs_modulus_GPa", detail::kGiga, detail::kPositive, &spec.core.youngs_modulus_Pa);
  if (auto v = s.Number("core_poisson_ratio", detail::kPoisson)) spec.core.poisson_ratio = *v;
  s.ReadSi("coating_youngs_modulus_GPa", detail::kGiga, detail::kPositive, &spec.coating.youngs_modulus_Pa);
  if (auto v = s.Number("coating_poisson_ratio", detail::kPoisson)) spec.coating.poisson_ratio = *v;
  s.ReadEnum("element", &spec.mesh.element);
  s.ReadInt("radial_elements_core", 1, &spec.mesh.radial_elements_core);
  s.ReadInt("radial_elements_coating", 1, &spec.mesh.radial_elements_coating);
  s.ReadInt("axial_elements", 1, &spec.mesh.axial_elements);
  if (auto v = s.Number("grading", Range{1.0, 1000.0, false, false})) spec.mesh.grading = *v;
  const long elements = static_cast<long>(spec.mesh.axial_elements) *
                        (spec.mesh.radial_elements_core + spec.mesh.radial_elements_coating);
  if (elements > 2000000)
    s.Fail("axial_elements", "the mesh would have " + std::to_string(elements) + " elements; at most 2000000");

  if (auto name = s.String("support"); name && *name == "none")
    s.Fail("support", "\"none\" leaves the section free to move axially; the ring needs its groove-land "
                      "support: \"frictionless\" or \"hinge\"");
  s.ReadEnum("support", &out.support);
  out.support_width_m = width;
  if (s.ReadSi("support_width_mm", detail::kMilli, detail::kPositive, &out.support_width_m) &&
      out.support_width_m > width * (1.0 + 1e-12))
    s.Fail("support_width_mm", s.Written("support_width_mm") + " must not exceed the ring's radial width " +
                                   detail::Pretty(width * 1e3) + " mm");
  s.ReadBool("lift_off", &out.lift_off);
  s.OnlyWhen("lift_off", out.support == section::SupportType::kFrictionless, "support = \"frictionless\"",
             "support = \"hinge\"");

  s.ReadEnum("load", &out.load);
  const bool pressures = out.load == SectionLoadSource::kPressures;
  const std::string mode = pressures ? "load = \"pressures\"" : "load = \"simulated\"";
  if (auto v = s.Number("crank_deg", Range{0.0, 720.0, false, true})) out.crank_deg = *v;
  s.OnlyWhen("crank_deg", !pressures, "load = \"simulated\"", mode);
  s.ReadBool("tension_preload", &out.tension_preload);
  for (const char* key : {"top_pressure_MPa", "back_pressure_MPa", "running_pressure_MPa"})
    s.OnlyWhen(key, pressures, "load = \"pressures\"", mode);
  s.ReadSi("top_pressure_MPa", detail::kMega, detail::kAnyValue, &out.top_Pa);
  s.ReadSi("back_pressure_MPa", detail::kMega, detail::kAnyValue, &out.back_Pa);
  s.ReadSi("running_pressure_MPa", detail::kMega, detail::kAnyValue, &out.running_Pa);

  // Safety net: the module's own rules.
  std::string why;
  if (!spec.IsValid(&why)) throw InputError(file, s.line(), "section", why);
  return out;
}

}  // namespace ringsim::io
