// Static response by the full flexible modal sum (exact within the FE model).
#include "ringsim/ring/static_response.hpp"

namespace ringsim::ring {
namespace {

Eigen::VectorXd Solve(const FamilyModes& f, const Eigen::VectorXd& load) {
  const int n = f.flexible();
  const auto flex = f.shapes.rightCols(n);
  const Eigen::VectorXd modal = flex.transpose() * load;
  return flex * modal.cwiseQuotient(f.omega2.tail(n));
}

}  // namespace

StaticResponse StaticDeflection(const RingFeModel& model, const RingModes& modes, const DistributedLoad& load) {
  const double R = model.section.radius_m;
  StaticResponse r;
  r.in_plane = Solve(modes.in_plane, ConsistentLoad(model.geometry, R, load.radial_N_m, load.tangential_N_m));
  r.out_of_plane = Solve(modes.out_of_plane, ConsistentLoad(model.geometry, R, load.axial_N_m, load.twisting_Nm_m));
  return r;
}

}  // namespace ringsim::ring
