#include <gtest/gtest.h>

#include "models/a1/a1_srb_model.h"

namespace caper::a1 {
namespace {

TEST(A1SrbModelTest, OptionsAreConsistent) {
  const srb::SrbModel<double> crouch = MakeA1SrbModel();
  const srb::SrbModel<double> trunk = MakeA1SrbModel(A1SrbInertia::kTrunkOnly);
  EXPECT_DOUBLE_EQ(crouch.mass(), 4.713 + 4 * 1.935);
  // Table I of the paper, which truncates to three decimals.
  EXPECT_NEAR(trunk.inertia()(0, 0), 0.017, 1e-3);
  EXPECT_NEAR(trunk.inertia()(1, 1), 0.056, 1e-3);
  EXPECT_NEAR(trunk.inertia()(2, 2), 0.065, 1e-3);
  // The composite inertia includes the trunk's and is several times larger.
  for (int i = 0; i < 3; ++i) EXPECT_GT(crouch.inertia()(i, i), 5 * trunk.inertia()(i, i));
}

}  // namespace
}  // namespace caper::a1
