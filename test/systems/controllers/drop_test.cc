// The landing controller on the A1 plant (the rig is in landing_drop_rig.h): a level drop, a drop
// with one foot landing 50 ms before the others, and 5 s of standing still. (The last two could
// move to a drop_slow_test.cc, which caper_add_tests leaves out of the default run.)

#include <gtest/gtest.h>

#include "test/systems/controllers/landing_drop_rig.h"

namespace caper::drop_test {
namespace {

TEST(LandingDrop, CrouchedA1DroppedFromFortyCentimetresLandsAndStands) {
  const a1::A1Parameters a1;
  const Eigen::VectorXd q0 = CrouchedAt(0.4, a1.crouch_leg_pose);
  DropRig rig(q0, q0.tail(12));
  rig.SetSetpoint({0.0, 0.0, 0.0, 0.27});
  const DropResult r = rig.Run(1.0);
  ExpectLandedAndStanding(r);
  // All four feet touch within a few ms of each other (a level drop).
  for (int i = 0; i < 4; ++i) EXPECT_LT(r.contact_time[i] - r.touchdown, 0.01) << "foot " << i;
}

TEST(LandingDrop, OneFootFiftyMillisecondsEarlyAlsoRecovers) {
  // FR extended to the standing pose: its foot hangs 9.6 cm below the others and lands ~50 ms
  // before them (free fall from 0.4 m).
  const a1::A1Parameters a1;
  const Eigen::VectorXd q0 = CrouchedAt(0.4, a1.standing_leg_pose);
  DropRig rig(q0, q0.tail(12));
  rig.SetSetpoint({0.0, 0.0, 0.0, 0.27});
  const DropResult r = rig.Run(1.0);
  ExpectLandedAndStanding(r);
  double others = 1e9;
  for (int i = 1; i < 4; ++i) others = std::min(others, r.contact_time[i]);
  EXPECT_NEAR(r.contact_time[0], r.touchdown, 1e-9);  // FR first
  EXPECT_GT(others - r.touchdown, 0.04);
}

TEST(LandingDrop, StandsStillForFiveSeconds) {
  const a1::A1Parameters a1;
  auto plant = MakeA1Plant();
  const Eigen::VectorXd q0 = A1RestingConfiguration(*plant, a1.standing_leg_pose, 0.0);
  DropRig rig(q0, q0.tail(12));
  const LandingSetpoint setpoint{0.0, 0.0, 0.0, a1.standing_height};
  rig.SetSetpoint(setpoint);
  const DropResult r = rig.Run(0.0, /*standing=*/true, 5.0);
  EXPECT_LT(r.max_height_error_standing, 0.005);
  EXPECT_LT(r.max_horizontal_error, 0.005);
  EXPECT_LT(r.max_tilt_standing_deg, 0.5);
  EXPECT_FALSE(r.body_contact);
  EXPECT_EQ(r.constraint_violations, 0);
  EXPECT_EQ(r.swing_force_ticks, 0);
  EXPECT_EQ(r.qp_failures, 0.0);
}

}  // namespace
}  // namespace caper::drop_test
