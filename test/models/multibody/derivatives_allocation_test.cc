// The analytic RNEA and ABA derivatives do not touch the heap (double, preallocated
// DerivativeData). malloc is interposed for this test executable (glibc forwards to __libc_malloc);
// operator new and Eigen's aligned allocator both end up here. Counting is on only inside
// AllocationCounter.

#include <cmath>
#include <cstddef>
#include <random>

#include <gtest/gtest.h>

#include "test/support/allocation_counter.h"

#include "models/multibody/configuration.h"
#include "models/multibody/derivatives.h"
#include "test/models/multibody/test_models.h"

namespace caper::multibody {
namespace {

using test::AllocationCounter;

TEST(DerivativesAllocation, CounterSeesAllocations) {
  long count = 0;
  {
    AllocationCounter counter;
    Eigen::VectorXd v(100);
    v.setZero();
    count = counter.count();
  }
  EXPECT_GE(count, 1);
}

TEST(DerivativesAllocation, AnalyticDerivativesDoNotAllocate) {
  const Model model = ModelFromUrdfFile(testing::A1Path());
  DerivativeData dd(model);
  std::mt19937 rng(5);
  const Eigen::VectorXd q = RandomConfiguration(model, rng);
  const Eigen::VectorXd v = Eigen::VectorXd::Random(model.nv);
  const Eigen::VectorXd a = Eigen::VectorXd::Random(model.nv);
  double sum = 0;
  long count = 0;
  {
    AllocationCounter counter;
    for (int k = 0; k < 3; ++k) {
      ComputeRneaDerivatives(model, dd, q, v, a);
      sum += dd.dtau_dq.sum() + dd.dtau_dv.sum();
      ComputeAbaDerivatives(model, dd, q, v, a);
      sum += dd.ddq_dq.sum() + dd.ddq_dv.sum();
    }
    count = counter.count();
  }
  EXPECT_EQ(count, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace caper::multibody
