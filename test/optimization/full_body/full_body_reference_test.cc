// FullBodyReference: the SRB plan's foot forces carried into the full-body reference.

#include "optimization/full_body/full_body_reference.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace caper::opt {
namespace {

// A two-phase plan sampled at 0.1 s with a distinct force per sample and foot.
SrbPlan PlanWithForces() {
  SrbPlan plan;
  plan.task_name = "t";
  plan.feet = {"FR", "FL", "RR", "RL"};
  plan.durations = {0.3, 0.2};
  plan.phase_start_times = {0.0, 0.3};
  plan.stance_feet = {{"FR", "FL", "RR", "RL"}, {}};
  for (int j = 0; j <= 5; ++j) {
    plan.times.push_back(0.1 * j);
    plan.rotation.push_back(Eigen::Matrix3d::Identity());
    plan.foot_positions.push_back(Eigen::Matrix3Xd::Zero(3, 4));
    Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, 4);
    if (j < 3) {
      for (int foot = 0; foot < 4; ++foot) f.col(foot) << j + 0.1 * foot, -1.0 * foot, 30.0 + j;
    }
    plan.forces.push_back(f);
  }
  plan.position = Eigen::Matrix3Xd::Random(3, 6);
  plan.velocity = Eigen::Matrix3Xd::Zero(3, 6);
  plan.angular_velocity = Eigen::Matrix3Xd::Zero(3, 6);
  plan.report.success = true;
  return plan;
}

TEST(FullBodyReferenceForces, FromSrbPlanCarriesTheForcesAndSamplesThemAsThePlanHoldsThem) {
  const SrbPlan plan = PlanWithForces();
  const FullBodyReference ref = FullBodyReference::FromSrbPlan(plan, 0.02);
  EXPECT_NO_THROW(ref.Validate());
  ASSERT_TRUE(ref.has_forces());
  ASSERT_EQ(ref.forces.size(), plan.forces.size());
  for (std::size_t j = 0; j < plan.forces.size(); ++j) {
    EXPECT_EQ(ref.forces[j], plan.forces[j]) << "sample " << j;
  }
  for (const double t : {-0.1, 0.0, 0.05, 0.1, 0.149, 0.25, 0.3, 0.31, 0.5, 0.7}) {
    EXPECT_EQ(ref.SampleForces(t), plan.SampleAt(t).forces) << "t = " << t;
  }
  EXPECT_EQ(ref.SampleForces(0.15)(0, 1), 1.1);  // sample 1, foot FL, x
}

TEST(FullBodyReferenceForces, ForcesAreOptionalButMustFitWhenGiven) {
  FullBodyReference ref = FullBodyReference::FromSrbPlan(PlanWithForces(), 0.02);
  FullBodyReference none = ref;
  none.forces.clear();
  EXPECT_NO_THROW(none.Validate());
  EXPECT_FALSE(none.has_forces());
  EXPECT_THROW(none.SampleForces(0.1), std::logic_error);
  FullBodyReference short_one = ref;
  short_one.forces.pop_back();
  EXPECT_THROW(short_one.Validate(), std::invalid_argument);
  FullBodyReference narrow = ref;
  narrow.forces[2] = Eigen::Matrix3Xd::Zero(3, 3);
  EXPECT_THROW(narrow.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace caper::opt
