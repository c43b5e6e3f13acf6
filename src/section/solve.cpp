// Loads, supports and the linear solve of the section (docs/theory.md,
// "Cross-section FE": Eqs. S5–S7).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "element.hpp"
#include "recover.hpp"
#include "spd_solve.hpp"
#include "ringsim/common/input_error.hpp"
#include "ringsim/section/section.hpp"

namespace ringsim::section {
namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }

struct FaceFrame {
  double nr, nz;   ///< outward normal
  bool along_r;    ///< face coordinate is r (else z)
};
FaceFrame Frame(Face f) {
  switch (f) {
    case Face::kBottom: return {0.0, -1.0, true};
    case Face::kTop: return {0.0, 1.0, true};
    case Face::kInner: return {-1.0, 0.0, false};
    case Face::kOuter:
    default: return {1.0, 0.0, false};
  }
}

// Eq. S5: f_a = ∫ N_a (−p n) r ds over the face edges, Gauss 4 points (the
// profile is piecewise linear, N quadratic, r linear along an edge).
void AddPressure(const Mesh& mesh, Face face, const PressureProfile& p, Eigen::VectorXd& f) {
  if (p.empty()) return;
  const FaceFrame fr = Frame(face);
  const double *gp, *gw;
  detail::GaussRule(4, &gp, &gw);
  for (const std::vector<int>& edge : mesh.FaceEdges(face)) {
    const bool quad = edge.size() == 3;
    for (int q = 0; q < 4; ++q) {
      const double s = gp[q];
      double N[3], dN[3];
      if (quad) {
        N[0] = 0.5 * s * (s - 1); N[1] = 1 - s * s; N[2] = 0.5 * s * (s + 1);
        dN[0] = s - 0.5; dN[1] = -2 * s; dN[2] = s + 0.5;
      } else {
        N[0] = 0.5 * (1 - s); N[1] = 0.5 * (1 + s);
        dN[0] = -0.5; dN[1] = 0.5;
      }
      double r = 0, z = 0, dr = 0, dz = 0;
      for (std::size_t k = 0; k < edge.size(); ++k) {
        const Node& x = mesh.nodes[edge[k]];
        r += N[k] * x.r; z += N[k] * x.z;
        dr += dN[k] * x.r; dz += dN[k] * x.z;
      }
      const double w = gw[q] * std::hypot(dr, dz) * r * p.At(fr.along_r ? r : z);
      for (std::size_t k = 0; k < edge.size(); ++k) {
        f[2 * edge[k]] -= N[k] * w * fr.nr;
        f[2 * edge[k] + 1] -= N[k] * w * fr.nz;
      }
    }
  }
}

struct ContactNode {
  int dof;        ///< the held normal dof
  double normal;  ///< outward normal component along that dof (±1)
  bool active = true;
};

}  // namespace

SectionResult SolveSection(const SectionModel& model, const SectionLoads& loads, const SolveOptions& options) {
  const auto t0 = Clock::now();
  std::string why;
  if (!loads.IsValid(&why)) throw std::invalid_argument("section loads: " + why);
  if (!options.IsValid(&why)) throw std::invalid_argument("section options: " + why);
  const Mesh& mesh = model.mesh();
  const int nn = static_cast<int>(mesh.nodes.size());
  const int n = 2 * nn;

  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  AddPressure(mesh, Face::kBottom, loads.bottom, f);
  AddPressure(mesh, Face::kTop, loads.top, f);
  AddPressure(mesh, Face::kInner, loads.inner, f);
  AddPressure(mesh, Face::kOuter, loads.outer, f);

  // Held dofs: 0 free, 1 held at `value`; lift-off normals tracked apart.
  std::vector<char> held(n, 0);
  Eigen::VectorXd value = Eigen::VectorXd::Zero(n);
  std::vector<ContactNode> contact;
  for (const Support& s : loads.supports) {
    const FaceFrame fr = Frame(s.face);
    for (int id : mesh.FaceNodes(s.face)) {
      const Node& x = mesh.nodes[id];
      const double c = fr.along_r ? x.r : x.z;
      if (c < s.from_m || c > s.to_m) continue;
      const int normal_dof = 2 * id + (fr.along_r ? 1 : 0);
      if (s.type == SupportType::kHinge) {
        held[2 * id] = held[2 * id + 1] = 1;
      } else if (s.lift_off) {
        contact.push_back({normal_dof, fr.along_r ? fr.nz : fr.nr});
      } else {
        held[normal_dof] = 1;
      }
    }
  }
  for (const PrescribedDisplacement& p : loads.prescribed) {
    if (p.node < 0 || p.node >= nn || p.component < 0 || p.component > 1)
      throw std::invalid_argument("section loads: prescribed displacement at a node or component that does not exist");
    held[2 * p.node + p.component] = 1;
    value[2 * p.node + p.component] = p.value_m;
  }
  const bool fixed_elsewhere = std::find(held.begin(), held.end(), 1) != held.end();
  // A contact dof that is also held otherwise is simply held.
  std::erase_if(contact, [&](const ContactNode& c) { return held[c.dof] != 0; });

  SectionResult res;
  SectionSummary& sum = res.summary;
  sum.elements = static_cast<int>(mesh.elements.size());
  sum.nodes = nn;
  const auto& K = model.stiffness();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n), reaction;
  const double f_scale = std::max(f.lpNorm<Eigen::Infinity>(), 1e-300);
  bool settled = false;
  const auto ts = Clock::now();
  for (int pass = 1; pass <= options.max_contact_iterations && !settled; ++pass) {
    std::vector<char> h = held;
    int active = 0;
    for (const ContactNode& c : contact)
      if (c.active) h[c.dof] = 1, ++active;
    if (!fixed_elsewhere && active == 0)
      throw SolverError("section: the loads lift the section off its whole support (every support node "
                        "would pull on the groove land); the ring would sit on the other groove flank");
    std::vector<int> map(n, -1);
    int nf = 0;
    for (int i = 0; i < n; ++i)
      if (!h[i]) map[i] = nf++;
    // Eq. S6: K_ff u_f = f_f − K_fc u_c, from the stored lower triangle
    // (the free-dof map is increasing, so K_ff fills column by column).
    Eigen::VectorXd rhs(nf);
    for (int i = 0; i < n; ++i)
      if (map[i] >= 0) rhs[map[i]] = f[i];
    detail::LowerCsc Kff(nf, static_cast<std::size_t>(K.nonZeros()));
    int at = 0;
    for (int j = 0; j < n; ++j) {
      if (map[j] >= 0) Kff.outer[static_cast<std::size_t>(map[j])] = at;
      for (Eigen::SparseMatrix<double>::InnerIterator it(K, j); it; ++it) {
        const int i = static_cast<int>(it.row());
        if (map[i] >= 0 && map[j] >= 0) {
          Kff.inner[static_cast<std::size_t>(at)] = map[i];
          Kff.values[static_cast<std::size_t>(at)] = it.value();
          ++at;
        } else if (map[i] >= 0 && value[j] != 0.0) {
          rhs[map[i]] -= it.value() * value[j];
        } else if (map[j] >= 0 && i != j && value[i] != 0.0) {
          rhs[map[j]] -= it.value() * value[i];
        }
      }
    }
    Kff.outer[static_cast<std::size_t>(nf)] = at;
    const Eigen::VectorXd uf = detail::SolveSpd(Kff, rhs);
    for (int i = 0; i < n; ++i) u[i] = map[i] >= 0 ? uf[map[i]] : (h[i] ? value[i] : 0.0);
    sum.free_dofs = nf;
    sum.contact_iterations = pass;
    // Eq. S7: reactions R = K u − f (zero on free dofs up to round-off).
    reaction = K.selfadjointView<Eigen::Lower>() * u - f;
    double res2 = 0.0;
    for (int i = 0; i < n; ++i)
      if (map[i] >= 0) res2 += reaction[i] * reaction[i];
    sum.relative_residual = std::sqrt(res2) / std::max(f.norm(), 1e-300);
    // Unilateral contact: release nodes pulling on the support, re-close
    // nodes that moved through it (the support plane is at u_n = 0).
    settled = true;
    const double u_scale = std::max(u.lpNorm<Eigen::Infinity>(), 1e-300);
    for (ContactNode& c : contact) {
      if (c.active && -reaction[c.dof] * c.normal < -1e-9 * f_scale) {
        c.active = false;
        settled = false;
      } else if (!c.active && u[c.dof] * c.normal > 1e-9 * u_scale) {
        c.active = true;
        settled = false;
      }
    }
  }
  sum.solve_s = Seconds(ts);
  sum.released_support_nodes = 0;
  for (const ContactNode& c : contact) sum.released_support_nodes += c.active ? 0 : 1;
  sum.termination = settled ? SectionTermination::kConverged : SectionTermination::kContactNotConverged;
  std::ostringstream msg;
  if (settled)
    msg << "converged: " << sum.free_dofs << " free dofs, " << sum.contact_iterations << " factorisation(s)";
  else
    msg << "support contact did not settle after " << sum.contact_iterations << " active-set passes";
  if (!contact.empty()) msg << ", " << sum.released_support_nodes << " of " << contact.size() << " support nodes lifted off";
  sum.message = msg.str();

  const auto tr = Clock::now();
  res.u_r_m.resize(nn);
  res.u_z_m.resize(nn);
  res.reaction_r_N.resize(nn);
  res.reaction_z_N.resize(nn);
  for (int k = 0; k < nn; ++k) {
    res.u_r_m[k] = u[2 * k];
    res.u_z_m[k] = u[2 * k + 1];
    res.reaction_r_N[k] = reaction[2 * k];
    res.reaction_z_N[k] = reaction[2 * k + 1];
    res.support_force_N_per_rad += reaction[2 * k + 1];
    res.applied_force_r_N_per_rad += f[2 * k];
    res.applied_force_z_N_per_rad += f[2 * k + 1];
  }
  detail::Recover(model, res);
  sum.recover_s = Seconds(tr);
  sum.assemble_s = model.assemble_s();
  sum.total_s = Seconds(t0);
  return res;
}

}  // namespace ringsim::section
