// The elastic ring facade: model → modes → basis at the columns → integrator.
#include "ringsim/ring/elastic_ring.hpp"

#include <stdexcept>

namespace ringsim::ring {
namespace {

RingFeModel Assemble(const SectionProperties& section, const RingStructureSpec& spec, double gap_at_bore_m,
                     double bore_m, const BoreShape& bore) {
  std::string why;
  if (!spec.IsValid(&why) || !bore.IsValid(&why)) throw std::invalid_argument("ring structure: " + why);
  if (!(gap_at_bore_m >= 0.0 && gap_at_bore_m < 0.25 * 3.141592653589793 * bore_m))
    throw std::invalid_argument("ring structure: the gap must be >= 0 and < a quarter of the bore circumference");
  return AssembleRing(section, SplitRingGeometry(gap_at_bore_m, bore_m, spec.elements));
}

/// The entries the integrator steps quasi-statically whatever its kind: the
/// residual shapes of a static correction and, on the groove's flanks,
/// every out-of-plane entry. The seated flank restrains the roll about
/// 1000 times more stiffly than the ring itself (docs/theory.md, "Groove
/// flank"), which puts the restrained out-of-plane modes far above the
/// cycle's excitation; under Newmark their undamped ringing kept the twist
/// iteration from converging in the fired cycle.
std::vector<char> QuasiStaticEntries(const ModalBasis& basis, const RingStructureSpec& spec) {
  std::vector<char> flags = basis.quasi_static();
  if (spec.groove == GrooveModel::kFlanks)
    for (int j = basis.in_plane_count(); j < basis.size(); ++j) flags[j] = 1;
  return flags;
}

}  // namespace

ElasticRing::ElasticRing(const SectionProperties& section, const RingStructureSpec& spec, double gap_at_bore_m,
                         double bore_m, BoreShape bore, std::vector<double> columns_rad, double dt_s)
    : model_(Assemble(section, spec, gap_at_bore_m, bore_m, bore)),
      modes_(ComputeModes(model_)),
      basis_(modes_, spec.in_plane_modes, spec.out_of_plane_modes, std::move(columns_rad), /*keep_rigid=*/false,
             spec.static_correction),
      integrator_(basis_.omega_rad_s(), spec.damping_ratio, spec.integrator, QuasiStaticEntries(basis_, spec)),
      bore_(std::move(bore)) {
  integrator_.SetTimeStep(dt_s);
}

RingWorkspace ElasticRing::MakeWorkspace() const {
  RingWorkspace ws;
  ws.committed.Resize(basis_.size());
  ws.trial.Resize(basis_.size());
  ws.force.setZero(basis_.size());
  ws.w.setZero(basis_.columns());
  ws.v.setZero(basis_.columns());
  ws.u.setZero(basis_.columns());
  ws.beta.setZero(basis_.columns());
  return ws;
}

void ElasticRing::Start(const Eigen::VectorXd& q_r, const Eigen::VectorXd& q_t, const Eigen::VectorXd& q_a,
                        const Eigen::VectorXd& m_t, RingWorkspace* ws) const {
  basis_.Project(q_r, q_t, q_a, m_t, &ws->force);
  // At rest in static equilibrium: a cycle started this way does not ring.
  const Eigen::VectorXd& w = basis_.omega_rad_s();
  for (int j = 0; j < basis_.size(); ++j) ws->committed.q(j) = w(j) > 0.0 ? ws->force(j) / (w(j) * w(j)) : 0.0;
  ws->committed.qd.setZero();
  integrator_.Start(ws->force, &ws->committed);
  ws->trial = ws->committed;
  basis_.Reconstruct(ws->committed.q, &ws->w, &ws->v, &ws->u, &ws->beta);
}

void ElasticRing::TrialStep(const Eigen::VectorXd& q_r, const Eigen::VectorXd& q_t, const Eigen::VectorXd& q_a,
                            const Eigen::VectorXd& m_t, RingWorkspace* ws) const {
  basis_.Project(q_r, q_t, q_a, m_t, &ws->force);
  integrator_.Step(ws->committed, ws->force, &ws->trial);
  basis_.Reconstruct(ws->trial.q, &ws->w, &ws->v, &ws->u, &ws->beta);
}

}  // namespace ringsim::ring
