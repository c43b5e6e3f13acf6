// [ring] model and [ring.structure]: the elastic ring's model (SPEC §6).
#include "ring_structure_section.hpp"

#include <algorithm>

namespace ringsim::io::detail {

void ReadRingStructure(const Section& ring, double radial_width_m, ring::RingStructureSpec* spec) {
  ring.ReadEnum("model", &spec->model);
  const Section s = ring.Sub("structure");
  s.CheckKeys({"elements", "in_plane_modes", "out_of_plane_modes", "damping_ratio", "integrator",
               "coupling_tolerance_nm", "max_coupling_iterations", "coupling_relaxation",
               "twist_tolerance_urad", "static_correction", "groove", "flank_contact_width_mm",
               "flank_stiffness_Pa_per_m"});
  s.ReadInt("elements", 12, &spec->elements);
  s.ReadInt("in_plane_modes", 0, &spec->in_plane_modes);
  s.ReadInt("out_of_plane_modes", 0, &spec->out_of_plane_modes);
  s.ReadSi("damping_ratio", kSame, Range{0.0, 1.0, false, true}, &spec->damping_ratio);
  s.ReadEnum("integrator", &spec->integrator);
  s.ReadSi("coupling_tolerance_nm", kNano, Range{0.0, 1e6, true, false}, &spec->coupling_tolerance_m);
  s.ReadInt("max_coupling_iterations", 1, 10000, &spec->max_coupling_iterations);
  s.ReadSi("coupling_relaxation", kSame, Range{0.0, 1.0, true, false}, &spec->coupling_relaxation);
  s.ReadSi("twist_tolerance_urad", kMicro, Range{0.0, 1e6, true, false}, &spec->twist_tolerance_rad);
  s.ReadBool("static_correction", &spec->static_correction);
  // The groove flank (docs/theory.md, "Groove flank"); absent keys keep 0,
  // the documented defaults (w_c = a, k_n = 70 GPa / w_c).
  s.ReadEnum("groove", &spec->groove);
  s.ReadSi("flank_contact_width_mm", kMilli, Range{0.0, 1e3, true, false}, &spec->flank_contact_width_m);
  s.ReadSi("flank_stiffness_Pa_per_m", kSame, kPositive, &spec->flank_stiffness_Pa_per_m);
  // Rules that involve several keys, with the key they are reported at.
  if (spec->in_plane_modes > spec->elements)
    s.Fail("in_plane_modes", s.Written("in_plane_modes") + " must be <= elements = " + std::to_string(spec->elements));
  if (spec->out_of_plane_modes > spec->elements)
    s.Fail("out_of_plane_modes",
           s.Written("out_of_plane_modes") + " must be <= elements = " + std::to_string(spec->elements));
  if (spec->flank_contact_width_m > radial_width_m)
    s.Fail("flank_contact_width_mm", s.Written("flank_contact_width_mm") + " must be <= the ring's radial width " +
                                         Pretty(radial_width_m * 1e3) + " mm");
  if (spec->elements > 2000) s.Fail("elements", s.Written("elements") + " must be <= 2000 (dense modal solve)");
}

}  // namespace ringsim::io::detail
