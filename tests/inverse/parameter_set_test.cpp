// ParameterSet: paths checked against the problem, initial values resolved,
// internal (log) coordinates, and values applied to a document.
#include "ringsim/inverse/parameter_set.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ringsim/common/input_error.hpp"

namespace ringsim::inverse {
namespace {

const std::string kProblem = std::string(RINGSIM_PROBLEMS_DIR) + "/seed_engine_1500rpm.toml";

FreeParameter Free(std::string path, double lower, double upper, bool log_scale = false) {
  FreeParameter p;
  p.path = std::move(path);
  p.lower = lower;
  p.upper = upper;
  p.log_scale = log_scale;
  return p;
}

std::string ErrorOf(const std::vector<FreeParameter>& free) {
  const auto doc = io::ProblemDocument::Load(kProblem);
  try {
    ParameterSet set(free, doc);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ParameterSet, ResolvesInitialValuesFromTheProblem) {
  const auto doc = io::ProblemDocument::Load(kProblem);
  ParameterSet set({Free("contact.boundary_shear_coefficient", 0.0, 1.0),
                    Free("ring.tangential_tension_N", 1.0, 50.0, true)},
                   doc);
  ASSERT_EQ(set.size(), 2u);
  EXPECT_EQ(set.initial_values(), (std::vector<double>{0.3038, 12.0}));
  EXPECT_EQ(set.names()[1], "ring.tangential_tension_N");
}

TEST(ParameterSet, LogScaleRoundTripsAndBounds) {
  const auto doc = io::ProblemDocument::Load(kProblem);
  ParameterSet set({Free("ring.tangential_tension_N", 1.0, 50.0, true)}, doc);
  EXPECT_DOUBLE_EQ(set.ToInternal(0, 12.0), std::log(12.0));
  EXPECT_DOUBLE_EQ(set.FromInternal(0, std::log(12.0)), 12.0);
  EXPECT_DOUBLE_EQ(set.ValuePerInternal(0, std::log(12.0)), 12.0);
  EXPECT_DOUBLE_EQ(set.InternalLower(0), 0.0);
  EXPECT_DOUBLE_EQ(set.InternalUpper(0), std::log(50.0));
}

TEST(ParameterSet, AppliesValuesInFileUnits) {
  const auto doc = io::ProblemDocument::Load(kProblem);
  ParameterSet set({Free("contact.eyring_stress_MPa", 0.5, 5.0), Free("ring.face_width_mm", 0.8, 2.0)},
                   doc);
  const cycle::Problem p = set.Apply(doc, {3.0, 1.5}).Build();
  EXPECT_DOUBLE_EQ(p.contact.eyring_stress_Pa, 3.0e6);
  EXPECT_DOUBLE_EQ(p.ring.face_width_m, 1.5e-3);
  // The base document is unchanged.
  EXPECT_DOUBLE_EQ(doc.Build().ring.face_width_m, 1.2e-3);
}

TEST(ParameterSet, RejectsBadParametersByPath) {
  EXPECT_NE(ErrorOf({Free("ring.nope", 0, 1)}).find("ring.nope: is not a key"), std::string::npos);
  EXPECT_NE(ErrorOf({Free("solver.nodes", 10, 400)}).find("solver.nodes: is an integer key"),
            std::string::npos);
  EXPECT_NE(ErrorOf({Free("ring.tangential_tension_N", 20, 30)}).find("outside the bounds [20, 30]"),
            std::string::npos);
  EXPECT_NE(ErrorOf({Free("ring.tangential_tension_N", 30, 20)}).find("must be below upper"),
            std::string::npos);
  EXPECT_NE(ErrorOf({Free("ring.profile.offset_um", -5, 5, true)}).find("log_scale needs positive"),
            std::string::npos);
  EXPECT_NE(ErrorOf({Free("ring.tangential_tension_N", 1, 50), Free("ring.tangential_tension_N", 1, 50)})
                .find("freed twice"),
            std::string::npos);
  FreeParameter bad_prior = Free("ring.tangential_tension_N", 1, 50);
  bad_prior.prior = GaussianPrior{12.0, 0.0};
  EXPECT_NE(ErrorOf({bad_prior}).find("prior sigma = 0 must be > 0"), std::string::npos);
}

}  // namespace
}  // namespace ringsim::inverse
