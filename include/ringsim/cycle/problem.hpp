#pragma once
// The immutable description of one ring–liner simulation, in SI units. Built
// by io::LoadProblem from a TOML file (units converted once, there) or
// assembled in code; never mutated by a solver (DESIGN.md).
#include <string>

#include "ringsim/common/crank_trace.hpp"
#include "ringsim/contact/contact.hpp"
#include "ringsim/engine/engine.hpp"
#include "ringsim/film/profile.hpp"
#include "ringsim/lubricant/lubricant.hpp"
#include "ringsim/reynolds/options.hpp"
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
  film::ProfileSpec profile;
  ring::RingStructureSpec structure;   ///< [ring] model and [ring.structure] (SPEC §6)
};

struct LinerSpec {
  double temperature_tdc_K = 393.15;   ///< liner temperature at TDC [K]
  double temperature_bdc_K = 353.15;   ///< liner temperature at BDC [K]; linear in z between
};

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
  };
  DataFiles data_files;
  engine::EngineGeometry engine;
  CylinderPressureSpec cylinder_pressure;
  engine::BelowRingPressure below_ring;
  RingSpec ring;
  LinerSpec liner;
  lubricant::OilSpec oil;
  contact::ContactSpec contact;
  reynolds::ReynoldsOptions reynolds;
  CycleOptions cycle;
  /// Validates the whole problem; the first broken rule goes to *why as
  /// "key: reason" with the problem-file key path.
  bool IsValid(std::string* why) const;
};

}  // namespace ringsim::cycle
