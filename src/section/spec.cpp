// Validity rules of the section inputs and the groove loads (see header).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "ringsim/section/section.hpp"

namespace ringsim::section {
namespace {
std::string Num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}
bool Fail(std::string* why, const std::string& text) {
  if (why) *why = text;
  return false;
}
}  // namespace

bool Material::IsValid(std::string* why) const {
  if (!std::isfinite(youngs_modulus_Pa) || !(youngs_modulus_Pa > 0.0))
    return Fail(why, name + ".youngs_modulus_Pa: " + Num(youngs_modulus_Pa) + " must be > 0");
  if (!(poisson_ratio >= 0.0 && poisson_ratio < 0.5))
    return Fail(why, name + ".poisson_ratio: " + Num(poisson_ratio) +
                         " must be in [0, 0.5) (0.5 is incompressible: λ is infinite)");
  return true;
}

bool SectionGeometry::IsValid(std::string* why) const {
  if (!(inner_radius_m > 0.0)) return Fail(why, "inner_radius_m: " + Num(inner_radius_m) + " must be > 0");
  if (!(radial_width_m > 0.0)) return Fail(why, "radial_width_m: " + Num(radial_width_m) + " must be > 0");
  if (!(axial_width_m > 0.0)) return Fail(why, "axial_width_m: " + Num(axial_width_m) + " must be > 0");
  if (!(coating_thickness_m >= 0.0 && coating_thickness_m < radial_width_m))
    return Fail(why, "coating_thickness_m: " + Num(coating_thickness_m) +
                         " must be in [0, radial width " + Num(radial_width_m) + ")");
  return true;
}

bool MeshOptions::IsValid(std::string* why) const {
  if (radial_elements_core < 1) return Fail(why, "radial_elements_core: must be >= 1");
  if (radial_elements_coating < 1) return Fail(why, "radial_elements_coating: must be >= 1");
  if (axial_elements < 1) return Fail(why, "axial_elements: must be >= 1");
  if (!(grading >= 1.0 && grading <= 1000.0))
    return Fail(why, "grading: " + Num(grading) + " must be in [1, 1000]");
  return true;
}

bool SectionSpec::IsValid(std::string* why) const {
  if (!geometry.IsValid(why) || !core.IsValid(why) || !mesh.IsValid(why)) return false;
  if (geometry.coating_thickness_m > 0.0 && !coating.IsValid(why)) return false;
  return true;
}

bool SolveOptions::IsValid(std::string* why) const {
  if (max_contact_iterations < 1) return Fail(why, "max_contact_iterations: must be >= 1");
  return true;
}

double PressureProfile::At(double s) const {
  if (p_Pa.empty()) return 0.0;
  if (p_Pa.size() == 1 || s <= at_m.front()) return p_Pa.front();
  if (s >= at_m.back()) return p_Pa.back();
  const auto it = std::upper_bound(at_m.begin(), at_m.end(), s);
  const std::size_t k = static_cast<std::size_t>(it - at_m.begin());
  const double t = (s - at_m[k - 1]) / (at_m[k] - at_m[k - 1]);
  return p_Pa[k - 1] + t * (p_Pa[k] - p_Pa[k - 1]);
}

bool SectionLoads::IsValid(std::string* why) const {
  const PressureProfile* faces[] = {&bottom, &top, &inner, &outer};
  const char* names[] = {"bottom", "top", "inner", "outer"};
  for (int f = 0; f < 4; ++f) {
    const PressureProfile& p = *faces[f];
    if (p.at_m.size() != p.p_Pa.size())
      return Fail(why, std::string(names[f]) + ": positions and pressures differ in length");
    for (std::size_t k = 0; k < p.p_Pa.size(); ++k) {
      if (!std::isfinite(p.p_Pa[k]) || !std::isfinite(p.at_m[k]))
        return Fail(why, std::string(names[f]) + ": non-finite pressure or position");
      if (k > 0 && !(p.at_m[k] > p.at_m[k - 1]))
        return Fail(why, std::string(names[f]) + ": positions must increase");
    }
  }
  if (supports.empty() && prescribed.empty())
    return Fail(why, "supports: none given; the section's axial rigid-body motion is free "
                     "(give a frictionless or hinge support on the groove land)");
  return true;
}

SectionLoads GrooveSectionLoads(const SectionSpec& spec, const GrooveLoads& g) {
  const SectionGeometry& geo = spec.geometry;
  const double ref = g.below_Pa;
  SectionLoads L;
  L.top = PressureProfile::Uniform(g.top_Pa - ref);
  // The ring tension as the outward push it gives the ring per unit
  // circumference at r_out, spread over the back face (SPEC §2: w_e = p_e b).
  L.inner = PressureProfile::Uniform(g.back_Pa - ref + g.elastic_pressure_Pa * geo.outer_radius_m() /
                                                         geo.inner_radius_m);
  L.outer.at_m = g.running_z_m;
  L.outer.p_Pa = g.running_Pa;
  for (double& p : L.outer.p_Pa) p -= ref;
  // Lower face: the groove land carries r_in … r_in + width; the rest sees p_l (gauge 0).
  Support s;
  s.face = Face::kBottom;
  s.type = g.support;
  s.from_m = -std::numeric_limits<double>::infinity();
  s.to_m = geo.inner_radius_m + g.support_width_m * (1.0 + 1e-12);
  s.lift_off = g.support == SupportType::kFrictionless && g.lift_off;
  L.supports.push_back(s);
  return L;
}

const char* ToString(SectionTermination t) {
  return t == SectionTermination::kConverged ? "converged" : "contact_not_converged";
}

double VonMises(const Tensor4& s) {
  const double a = s.rr - s.zz, b = s.zz - s.tt, c = s.tt - s.rr;
  return std::sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * s.rz * s.rz);
}

double MaxShear(const Tensor4& s) {
  const double m = 0.5 * (s.rr + s.zz);
  const double q = std::hypot(0.5 * (s.rr - s.zz), s.rz);
  const double p1 = m + q, p2 = m - q;
  const double hi = std::max({p1, p2, s.tt}), lo = std::min({p1, p2, s.tt});
  return 0.5 * (hi - lo);
}

}  // namespace ringsim::section
