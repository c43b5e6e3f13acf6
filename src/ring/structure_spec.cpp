// Rules of RingStructureSpec and BoreShape (docs/formats.md, [ring.structure]).
#include "ringsim/ring/structure_spec.hpp"

#include <cmath>

#include "ringsim/common/validation.hpp"

namespace ringsim::ring {

double BoreShape::Deviation_m(double phi) const {
  double d = 0.0;
  for (std::size_t i = 0; i < cos_m.size(); ++i) d += cos_m[i] * std::cos((i + 2.0) * phi);
  for (std::size_t i = 0; i < sin_m.size(); ++i) d += sin_m[i] * std::sin((i + 2.0) * phi);
  return d;
}

bool BoreShape::Round() const {
  for (double a : cos_m)
    if (a != 0.0) return false;
  for (double b : sin_m)
    if (b != 0.0) return false;
  return true;
}

bool BoreShape::IsValid(std::string* why) const {
  // SPEC §6 names orders 2..8 (from measurements); higher orders are allowed
  // but must stay resolvable by the mesh, which RingStructureSpec checks.
  for (std::size_t i = 0; i < cos_m.size(); ++i)
    if (!std::isfinite(cos_m[i]))
      return validation::RejectField(why, "bore_cos_m[" + std::to_string(i) + "]", cos_m[i], "must be finite");
  for (std::size_t i = 0; i < sin_m.size(); ++i)
    if (!std::isfinite(sin_m[i]))
      return validation::RejectField(why, "bore_sin_m[" + std::to_string(i) + "]", sin_m[i], "must be finite");
  return true;
}

bool RingStructureSpec::IsValid(std::string* why) const {
  // (cycle::Problem::IsValid adds 8 elements per wave of the highest bore order.)
  if (elements < 12) return validation::RejectField(why, "elements", elements, "must be >= 12");
  if (elements > 2000) return validation::RejectField(why, "elements", elements, "must be <= 2000 (dense modal solve)");
  if (in_plane_modes < 0) return validation::RejectField(why, "in_plane_modes", in_plane_modes, "must be >= 0");
  if (out_of_plane_modes < 0)
    return validation::RejectField(why, "out_of_plane_modes", out_of_plane_modes, "must be >= 0");
  // A family has 4 dofs per node, 3 of them rigid-body modes; keep well
  // inside the resolved part of the spectrum.
  const int resolved = elements;
  if (in_plane_modes > resolved)
    return validation::RejectField(why, "in_plane_modes", in_plane_modes, "must be <= elements = " + std::to_string(elements));
  if (out_of_plane_modes > resolved)
    return validation::RejectField(why, "out_of_plane_modes", out_of_plane_modes,
                                   "must be <= elements = " + std::to_string(elements));
  if (!(std::isfinite(damping_ratio) && damping_ratio >= 0.0 && damping_ratio < 1.0))
    return validation::RejectField(why, "damping_ratio", damping_ratio, "must be in [0, 1)");
  if (!(std::isfinite(coupling_tolerance_m) && coupling_tolerance_m > 0.0))
    return validation::RejectField(why, "coupling_tolerance_m", coupling_tolerance_m, "must be > 0");
  if (max_coupling_iterations < 1)
    return validation::RejectField(why, "max_coupling_iterations", max_coupling_iterations, "must be >= 1");
  if (!(coupling_relaxation > 0.0 && coupling_relaxation <= 1.0))
    return validation::RejectField(why, "coupling_relaxation", coupling_relaxation, "must be in (0, 1]");
  if (!(std::isfinite(twist_tolerance_rad) && twist_tolerance_rad > 0.0))
    return validation::RejectField(why, "twist_tolerance_rad", twist_tolerance_rad, "must be > 0");
  // 0 selects the documented default (structure_spec.hpp).
  if (!(std::isfinite(flank_contact_width_m) && flank_contact_width_m >= 0.0))
    return validation::RejectField(why, "flank_contact_width_m", flank_contact_width_m,
                                   "must be > 0 (or 0: the radial width)");
  if (!(std::isfinite(flank_stiffness_Pa_per_m) && flank_stiffness_Pa_per_m >= 0.0))
    return validation::RejectField(why, "flank_stiffness_Pa_per_m", flank_stiffness_Pa_per_m,
                                   "must be > 0 (or 0: the default E_groove / w_c)");
  return true;
}

}  // namespace ringsim::ring
