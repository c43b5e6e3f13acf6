#pragma once
// Axisymmetric linear-elastic finite-element analysis of the ring
// cross-section (seed §3.2; docs/theory.md, "Cross-section FE"): a
// rectangular section r ∈ [r_in, r_out], z ∈ [0, b] revolved about the
// cylinder axis, a steel core with a coating layer on the running face
// (r = r_out), pressures on the faces, a support on the groove land.
//
// Immutable model + free functions (DESIGN.md): SectionModel holds the mesh
// and the assembled stiffness; SolveSection(model, loads, options) returns a
// SectionResult with its SectionSummary. The module depends on no other
// ringsim module: loads come in as plain values (SectionLoads, GrooveLoads).
#include <Eigen/Sparse>
#include <limits>
#include <string>
#include <vector>

#include "ringsim/section/mesh.hpp"

namespace ringsim::section {

struct Material {
  std::string name = "steel";
  double youngs_modulus_Pa = 205e9;  ///< E [Pa] (seed Table 7, ring core)
  double poisson_ratio = 0.3;        ///< ν [-], in [0, 0.5) (seed Table 7, ring core)
  bool IsValid(std::string* why) const;
};

struct SectionGeometry {
  double inner_radius_m = 41.32e-3;  ///< r_in, the back face [m] (seed: 44.52 − 3.2 mm)
  double radial_width_m = 3.2e-3;    ///< r_out − r_in [m] (seed Table 1)
  double axial_width_m = 1.2e-3;     ///< b, face width [m] (seed Table 1)
  /// Coating on the running face, 0 = none [m]; must be below radial_width_m.
  double coating_thickness_m = 50e-6;
  double outer_radius_m() const { return inner_radius_m + radial_width_m; }
  double interface_radius_m() const { return outer_radius_m() - coating_thickness_m; }
  bool IsValid(std::string* why) const;
};

struct MeshOptions {
  ElementType element = ElementType::kQuad8;  ///< quadratic serendipity by default
  int radial_elements_core = 16;     ///< elements across the core [-], ≥ 1
  int radial_elements_coating = 4;   ///< elements across the coating [-], ≥ 1 (when coated)
  int axial_elements = 16;           ///< elements over the face width [-], ≥ 1
  /// Largest / smallest core element across r, the smallest at the interface
  /// (geometric grading); 1 = uniform [-], in [1, 1000].
  double grading = 4.0;
  bool IsValid(std::string* why) const;
};

struct SectionSpec {
  SectionGeometry geometry;
  Material core;                                  ///< seed Table 7: steel, 205 GPa, 0.3
  Material coating{"nikasil", 110e9, 0.2};        ///< seed Table 7: Nikasil, 110 GPa, 0.2
  MeshOptions mesh;
  bool IsValid(std::string* why) const;
};

/// Pressure along a face as a piecewise-linear table of the face coordinate
/// (r on kBottom/kTop, z on kInner/kOuter), held constant beyond its ends.
/// Empty: no load; one point: uniform. Positive pressure pushes on the face
/// (traction −p n, n the outward normal).
struct PressureProfile {
  std::vector<double> at_m;  ///< face coordinate, increasing [m]
  std::vector<double> p_Pa;  ///< pressure [Pa]
  static PressureProfile Uniform(double p_Pa) { return {{0.0}, {p_Pa}}; }
  double At(double s_m) const;
  bool empty() const { return p_Pa.empty(); }
};

/// kFrictionless: the normal displacement is held, the face slides freely
/// (with lift_off, unilateral contact: nodes that would pull on the support
/// are released). kHinge: both components are held (no slip, no lift-off).
enum class SupportType { kFrictionless, kHinge };

struct Support {
  Face face = Face::kBottom;
  SupportType type = SupportType::kFrictionless;
  double from_m = -std::numeric_limits<double>::infinity();  ///< face-coordinate range held [m]
  double to_m = std::numeric_limits<double>::infinity();
  bool lift_off = false;  ///< kFrictionless only: unilateral contact (active set)
};

/// A prescribed displacement component (0 = u_r, 1 = u_z) at a node [m].
struct PrescribedDisplacement {
  int node = 0;
  int component = 0;
  double value_m = 0.0;
};

struct SectionLoads {
  PressureProfile bottom, top, inner, outer;  ///< face pressures [Pa]
  std::vector<Support> supports;
  std::vector<PrescribedDisplacement> prescribed;
  /// Needs a support or prescribed displacement (else the axial rigid-body
  /// motion is free) and sorted, finite profiles.
  bool IsValid(std::string* why) const;
};

/// The ring in its groove at one crank angle, as plain values (absolute
/// pressures, SI). GrooveSectionLoads turns it into SectionLoads.
struct GrooveLoads {
  double top_Pa = 101325.0;     ///< gas on the top face (cylinder side) [Pa]
  double back_Pa = 101325.0;    ///< gas behind the ring (back face) [Pa]
  double below_Pa = 101325.0;   ///< gas below the ring; also the gauge reference [Pa]
  /// Ring tension as the elastic pressure p_e = 2F_t/(D b) it would exert on
  /// the running face; applied on the back face as p_e r_out/r_in [Pa].
  double elastic_pressure_Pa = 0.0;
  std::vector<double> running_z_m;  ///< running-face positions, increasing [m]
  std::vector<double> running_Pa;   ///< film + asperity pressure there [Pa]
  SupportType support = SupportType::kHinge;
  /// Radial extent of the groove-land contact on the lower face from the
  /// back face [m] (the rest of the lower face sees below_Pa); ≤ radial width.
  double support_width_m = 3.2e-3;
  bool lift_off = true;  ///< unilateral contact for kFrictionless
};

/// Loads relative to `below_Pa` (a uniform pressure on the whole surface only
/// adds −p·I to the stress; SPEC pressures are absolute).
SectionLoads GrooveSectionLoads(const SectionSpec& spec, const GrooveLoads& g);

struct SolveOptions {
  int max_contact_iterations = 50;  ///< active-set passes for lift_off supports [-], ≥ 1
  bool IsValid(std::string* why) const;
};

enum class SectionTermination { kConverged, kContactNotConverged };

/// What every solve returns (DESIGN.md): how it ended, sizes and timings.
struct SectionSummary {
  SectionTermination termination = SectionTermination::kConverged;
  std::string message;
  int elements = 0;
  int nodes = 0;
  int free_dofs = 0;
  int contact_iterations = 0;      ///< factorisations [-]
  int released_support_nodes = 0;  ///< lift_off nodes out of contact at the end [-]
  double relative_residual = 0.0;  ///< ‖K u − f − R‖ / ‖f‖ over the free dofs [-]
  double assemble_s = 0.0, solve_s = 0.0, recover_s = 0.0, total_s = 0.0;
};

/// Stress or strain at a point, (rr, zz, θθ, rz); strains are tensor-free
/// engineering strains (γ_rz) [Pa or -].
struct Tensor4 {
  double rr = 0, zz = 0, tt = 0, rz = 0;
};
double VonMises(const Tensor4& s);
/// Largest principal shear (σ_max − σ_min)/2 of the 3D stress [Pa].
double MaxShear(const Tensor4& s);

struct InterfacePoint {
  double z_m = 0.0;
  double u_r_m = 0.0, u_z_m = 0.0;
  double normal_Pa = 0.0;  ///< σ_rr on the interface (average of both sides) [Pa]
  double shear_Pa = 0.0;   ///< τ_rz on the interface (average of both sides) [Pa]
};

struct Extremum {
  double value = 0.0;
  double r_m = 0.0, z_m = 0.0;
};

struct SectionResult {
  std::vector<double> u_r_m, u_z_m;  ///< nodal displacement [m]
  std::vector<Tensor4> strain;       ///< nodal strain (element average) [-]
  std::vector<Tensor4> stress;       ///< nodal stress (element average) [Pa]
  std::vector<double> von_mises_Pa;  ///< from the nodal stress [Pa]
  std::vector<double> element_von_mises_Pa;  ///< at the element centres [Pa]
  std::vector<double> reaction_r_N, reaction_z_N;  ///< nodal reactions per radian [N/rad]
  Extremum von_mises_max;     ///< over nodes, stresses averaged per material [Pa]
  Extremum shear_max;         ///< principal shear (σ1 − σ3)/2 [Pa]
  Extremum rz_shear_max;      ///< |τ_rz| [Pa]
  Extremum displacement_max;  ///< |u| [m]
  Extremum interface_displacement_max;  ///< |u| on the interface [m]
  Extremum interface_normal_max;        ///< |σ_rr| on the interface [Pa]
  Extremum interface_shear_max;         ///< |τ_rz| on the interface [Pa]
  std::vector<InterfacePoint> interface;  ///< bottom to top; empty when uncoated
  double support_force_N_per_rad = 0.0;   ///< Σ reaction_z [N/rad]
  double applied_force_r_N_per_rad = 0.0; ///< Σ of the radial face loads (+ outward) [N/rad]
  double applied_force_z_N_per_rad = 0.0; ///< Σ of the axial face loads [N/rad]
  SectionSummary summary;
};

/// The meshed section with its assembled stiffness (built once).
class SectionModel {
 public:
  /// Throws std::invalid_argument with the IsValid reason for a bad spec.
  explicit SectionModel(const SectionSpec& spec);
  /// A model on a given mesh (tests: distorted meshes); `materials` indexed
  /// by Mesh::material; interface_column < 0: no interface.
  SectionModel(Mesh mesh, std::vector<Material> materials, int interface_column);

  const Mesh& mesh() const { return mesh_; }
  const std::vector<Material>& materials() const { return materials_; }
  /// The lower triangle of the stiffness per radian (dofs u_r, u_z per node) [N/m].
  const Eigen::SparseMatrix<double>& stiffness() const { return K_; }
  int interface_column() const { return interface_column_; }
  double assemble_s() const { return assemble_s_; }

 private:
  void Assemble();
  Mesh mesh_;
  std::vector<Material> materials_;
  int interface_column_ = -1;
  Eigen::SparseMatrix<double> K_;
  double assemble_s_ = 0.0;
};

/// Throws std::invalid_argument for invalid loads/options and
/// ringsim::SolverError when the support leaves the section free.
SectionResult SolveSection(const SectionModel& model, const SectionLoads& loads,
                           const SolveOptions& options = {});

const char* ToString(SectionTermination t);

}  // namespace ringsim::section
