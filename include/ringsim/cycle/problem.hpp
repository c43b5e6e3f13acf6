#pragma once
// The immutable description of one ring–liner simulation, in SI units. Built
// by io::LoadProblem from a TOML file (units converted once, there) or
// assembled in code; never mutated by a solver (DESIGN.md).
#include <string>
#include <vector>

#include "ringsim/common/crank_trace.hpp"
#include "ringsim/contact/contact.hpp"
#include "ringsim/engine/engine.hpp"
#include "ringsim/film/profile.hpp"
#include "ringsim/lubricant/lubricant.hpp"
#include "ringsim/reynolds/options.hpp"
#include "ringsim/reynolds/reynolds2d.hpp"
#include "ringsim/ring/structure_spec.hpp"

namespace ringsim::cycle {

enum class CylinderPressureSource { kWiebe, kTrace, kConstant };

struct CylinderPressureSpec {
  CylinderPressureSource source = CylinderPressureSource::kWiebe;
  engine::WiebeModel wiebe;         ///< used when source = kWiebe
  CrankTrace trace;                 ///< used when source = kTrace [Pa, absolute]
  double constant_Pa = 101325.0;    ///< used when source = kConstant [Pa, absolute]
};

struct RingSpec {
  double face_width_m = 1.2e-3;        ///< axial face width b [m] (seed Table 1)
  double radial_width_m = 3.2e-3;      ///< radial wall thickness [m] (seed Table 1)
  double youngs_modulus_Pa = 205e9;    ///< E [Pa] (seed Table 1)
  double poisson_ratio = 0.27;         ///< ν [-] (seed Table 1)
  double density_kg_m3 = 7850.0;       ///< ρ [kg/m³] (seed Table 1, SPEC §10 erratum)
  double tangential_tension_N = 12.0;  ///< F_t [N] (Goetze/ISO 6621)
  /// Closed gap arc at the bore [m] (SPEC §6: 0.1–0.2 mm); in the 2D film
  /// the gap sector is open to the gas (seed Eq. 35).
  double gap_width_m = 0.15e-3;
  film::ProfileSpec profile;
  ring::RingStructureSpec structure;   ///< [ring] model and [ring.structure] (SPEC §6)
};

/// Bore shape (SPEC §6): R_b(φ) = R_0 + Σ_n (a_n cos nφ + b_n sin nφ),
/// n = 2..8, or a measured table of the radius deviation vs φ (φ from the
/// ring gap centre, SPEC §1). A positive deviation widens the film.
struct BoreSpec {
  std::vector<int> orders;          ///< n of each distortion term, 2..8, distinct
  std::vector<double> cos_m;        ///< a_n [m], one per order
  std::vector<double> sin_m;        ///< b_n [m], one per order
  std::vector<double> table_phi_rad;  ///< measured table: φ [rad], ascending in [0, 2π)
  std::vector<double> table_deviation_m;  ///< R_b − R_0 at table_phi_rad [m]
  bool round() const { return orders.empty() && table_phi_rad.empty(); }
  /// R_b(φ) − R_0 [m].
  double Deviation_m(double phi_rad) const;
  bool IsValid(std::string* why) const;
};

/// The conjunction's dimension (SPEC §5): one slice for the whole ring
/// (no side leakage, the seed's model) or the film over (x, φ).
enum class FilmDimension { k1D, k2D };

struct FilmModelSpec {
  FilmDimension dimension = FilmDimension::k1D;
  int phi_nodes = 180;  ///< 2D: columns around the circumference [-], ≥ 8
  /// 2D: linear solve inside each active-set step. The line-preconditioned
  /// BiCGSTAB is several times faster than the direct factorisation on the
  /// anisotropic ring film and falls back to it when it stalls.
  reynolds::LinearSolver2D linear_solver = reynolds::LinearSolver2D::kLineBicgstab;
  bool IsValid(std::string* why) const;
};

struct LinerSpec {
  double temperature_tdc_K = 393.15;   ///< liner temperature at TDC [K]
  double temperature_bdc_K = 353.15;   ///< liner temperature at BDC [K]; linear in z between
};

/// Why quasi-static mode needs asperity contact: at a dead centre U = 0,
/// and with no squeeze term the film's pressure lies between the two edge
/// gas pressures, so it carries less than the gas behind the ring plus the
/// tension; nothing else could balance the ring there.
inline constexpr const char* kQuasiStaticNeedsContact =
    "mode = \"quasi_static\" needs asperity contact ([contact] model other than \"none\"): with no "
    "squeeze term and U = 0 at the dead centres the film carries less than the ring's load there "
    "(its pressure stays between the edge gas pressures), so no radial balance exists; use mode = "
    "\"transient\" or a contact model";

struct CycleOptions {
  double crank_step_deg = 0.5;         ///< crank-angle step [°], divides 720
  bool squeeze = true;                 ///< transient (squeeze) or quasi-static balance
  double initial_film_m = 2e-6;        ///< starting guess of h_m at 0° [m]
  int max_cycles = 10;                 ///< cycles before giving up on periodicity [-]
  double periodic_tolerance_m = 1e-9;  ///< |h_m(720°) − h_m(0°)| for a periodic cycle [m]
  double load_tolerance = 1e-7;        ///< radial balance residual / applied load [-]
  int max_balance_iterations = 60;     ///< Newton/bisection iterations per crank step [-]
  double min_film_m = 1e-9;            ///< lower bound of the h_m search [m]
  double max_film_m = 1e-3;            ///< upper bound of the h_m search [m]
  bool IsValid(std::string* why) const;
};

struct Problem {
  std::string name;                    ///< a label for outputs (file stem by default)
  std::string source_file;             ///< where it was loaded from ("" if built in code)
  /// The CSV files the tabulated data came from (absolute, normalised paths;
  /// "" when the data was built in code). Only io::ToToml reads them, to
  /// refer to the same files again; the data itself is in the specs below.
  struct DataFiles {
    std::string cylinder_pressure_trace;  ///< [cylinder_pressure] file
    std::string below_ring_trace;         ///< [below_ring] file
    std::string profile_table;            ///< [ring.profile] file
    std::string bore_table;               ///< [bore] file
  };
  DataFiles data_files;
  engine::EngineGeometry engine;
  CylinderPressureSpec cylinder_pressure;
  engine::BelowRingPressure below_ring;
  RingSpec ring;
  LinerSpec liner;
  lubricant::OilSpec oil;
  contact::ContactSpec contact;
  BoreSpec bore;
  FilmModelSpec film;
  reynolds::ReynoldsOptions reynolds;
  CycleOptions cycle;
  /// Validates the whole problem; the first broken rule goes to *why as
  /// "key: reason" with the problem-file key path.
  bool IsValid(std::string* why) const;
};

}  // namespace ringsim::cycle
