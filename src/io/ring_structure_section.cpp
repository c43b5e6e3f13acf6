// [ring] model and [ring.structure]: the elastic ring's model (SPEC §6).
#include "ring_structure_section.hpp"

#include <algorithm>

namespace ringsim::io::detail {
namespace {

// SPEC §6: bore distortion orders n = 2..8, element i ↔ order i + 2.
constexpr std::size_t kMaxBoreOrders = 7;

void ReadBoreOrders(const Section& s, std::string_view key, std::vector<double>* si) {
  if (!s.Has(key)) return;
  s.RequireSiArray(key, kMicro, 0, si);
  if (si->size() > kMaxBoreOrders)
    s.Fail(key, s.Written(key) + " has " + std::to_string(si->size()) + " values; orders 2..8 take at most " +
                    std::to_string(kMaxBoreOrders));
}

}  // namespace

void ReadRingStructure(const Section& ring, ring::RingStructureSpec* spec) {
  ring.ReadEnum("model", &spec->model);
  const Section s = ring.Sub("structure");
  s.CheckKeys({"elements", "in_plane_modes", "out_of_plane_modes", "damping_ratio", "gap_at_bore_mm", "integrator",
               "bore_cos_um", "bore_sin_um"});
  s.ReadInt("elements", 12, &spec->elements);
  s.ReadInt("in_plane_modes", 0, &spec->in_plane_modes);
  s.ReadInt("out_of_plane_modes", 0, &spec->out_of_plane_modes);
  s.ReadSi("damping_ratio", kSame, Range{0.0, 1.0, false, true}, &spec->damping_ratio);
  s.ReadSi("gap_at_bore_mm", kMilli, Range{0.0, 50.0, true, true}, &spec->gap_at_bore_m);
  s.ReadEnum("integrator", &spec->integrator);
  ReadBoreOrders(s, "bore_cos_um", &spec->bore.cos_m);
  ReadBoreOrders(s, "bore_sin_um", &spec->bore.sin_m);
  // Rules that involve several keys, with the key they are reported at.
  const std::size_t orders = std::max(spec->bore.cos_m.size(), spec->bore.sin_m.size());
  const int min_elements = std::max<int>(12, 8 * static_cast<int>(orders + 1));
  if (spec->elements < min_elements)
    s.Fail(s.Has("elements") ? "elements" : (spec->bore.cos_m.size() >= spec->bore.sin_m.size() ? "bore_cos_um" : "bore_sin_um"),
           "the bore orders up to " + std::to_string(orders + 1) + " need elements >= " + std::to_string(min_elements) +
               " (8 per wave); elements = " + std::to_string(spec->elements));
  if (spec->in_plane_modes > spec->elements)
    s.Fail("in_plane_modes", s.Written("in_plane_modes") + " must be <= elements = " + std::to_string(spec->elements));
  if (spec->out_of_plane_modes > spec->elements)
    s.Fail("out_of_plane_modes",
           s.Written("out_of_plane_modes") + " must be <= elements = " + std::to_string(spec->elements));
  if (spec->elements > 2000) s.Fail("elements", s.Written("elements") + " must be <= 2000 (dense modal solve)");
}

}  // namespace ringsim::io::detail
