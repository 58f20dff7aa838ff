// Program's evaluation on several threads against one: the same numbers, bit for bit.

#include <cmath>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "optimization/nlp/knot_constraint_set.h"
#include "optimization/nlp/knot_cost_term.h"
#include "optimization/nlp/program.h"

namespace caper::opt {
namespace {

// A pendulum-like step residual, nonlinear enough that a change of summation order would show.
struct ThreadedStepFunction {
  static constexpr int kInputSize = 4;
  static constexpr int kOutputSize = 2;
  template <class T>
  void operator()(const Eigen::Matrix<T, 4, 1>& x, Eigen::Matrix<T, 2, 1>& g) const {
    using std::exp;
    using std::sin;
    g[0] = x[2] - x[0] - 0.1 * x[1] * exp(0.3 * x[3]);
    g[1] = x[3] - x[1] + 0.1 * sin(x[0]) * x[2];
  }
};

struct ThreadedSmoothCost {
  template <class T>
  void operator()(const Eigen::Matrix<T, 3, 1>& x, Eigen::Matrix<T, 1, 1>& f) const {
    using std::cos;
    f[0] = x.squaredNorm() + cos(x[0] * x[1]) * x[2];
  }
};

// A constraint set that fails: the program must report it, not lose it on another thread.
class ThrowingConstraint final : public ConstraintSet {
 public:
  ThrowingConstraint() : ConstraintSet("throwing", 1, {"p"}) {}
  void Evaluate(const Eigen::Ref<const Eigen::VectorXd>&,
                Eigen::Ref<Eigen::VectorXd>) const override {
    throw std::runtime_error("constraint set 'throwing': no value");
  }
  SparsityPattern JacobianPattern() const override { return {{0, 0}}; }
  void EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>&,
                        Eigen::Ref<Eigen::VectorXd> values) const override {
    values[0] = 1.0;
  }
};

// Six constraint sets over three variable sets, the odd ones reading them in orders of their
// own (so that each gathers a different copy), and three overlapping cost terms. Large enough
// that the blocks overlap in time on several threads.
void BuildThreadedChain(Program& program, int threads) {
  constexpr int kKnots = 3000;
  constexpr int kSize = kKnots + 1;
  program.AddVariableSet(VariableSet("p", kSize));
  program.AddVariableSet(VariableSet("v", kSize));
  program.AddVariableSet(VariableSet("w", kSize));
  // Per block: the variable sets it reads, and where p and v start in its x_local.
  struct Reads {
    std::vector<std::string> sets;
    int p, v;
  };
  const Reads reads[6] = {{{"p", "v"}, 0, kSize},      {{"v", "p"}, kSize, 0},
                          {{"p", "v", "w"}, 0, kSize}, {{"w", "v", "p"}, 2 * kSize, kSize},
                          {{"p", "v"}, 0, kSize},      {{"v", "w", "p"}, 2 * kSize, 0}};
  for (int s = 0; s < 6; ++s) {
    const int first = s * kKnots / 6, last = (s + 1) * kKnots / 6;
    const Reads& r = reads[s];
    Eigen::MatrixXi inputs(4, last - first);
    for (int k = first; k < last; ++k) {
      inputs.col(k - first) << r.p + k, r.v + k, r.p + k + 1, r.v + k + 1;
    }
    program.AddConstraintSet(
        MakeKnotConstraintSet("step_" + std::to_string(s), r.sets, inputs, ThreadedStepFunction{}));
  }
  for (int c = 0; c < 3; ++c) {
    Eigen::MatrixXi inputs(3, kKnots - 2);
    for (int k = 0; k < kKnots - 2; ++k) inputs.col(k) << k, k + 1 + c % 2, kSize + k;
    program.AddCostTerm(std::make_unique<KnotCostTerm<ThreadedSmoothCost, 3>>(
        "cost_" + std::to_string(c), std::vector<std::string>{"p", "v"}, inputs,
        ThreadedSmoothCost{}, true));
  }
  program.SetEvaluationThreads(threads);
  program.Build();
}

TEST(ProgramThreadsTest, ThreeThreadsGiveTheNumbersOfOneBitForBit) {
  Program serial, threaded;
  BuildThreadedChain(serial, 1);
  BuildThreadedChain(threaded, 3);
  EXPECT_EQ(serial.evaluation_threads(), 1);
  EXPECT_EQ(threaded.evaluation_threads(), 3);
  const int n = serial.num_variables(), m = serial.num_constraints();
  const Eigen::Index nj = static_cast<Eigen::Index>(serial.jacobian_pattern().size());
  const Eigen::Index nh = static_cast<Eigen::Index>(serial.hessian_pattern().size());
  for (int trial = 0; trial < 3; ++trial) {  // the later calls start in measured order
    const Eigen::VectorXd x = Eigen::VectorXd::Random(n) * (1.0 + trial);
    const Eigen::VectorXd lambda = Eigen::VectorXd::Random(m);
    Eigen::VectorXd g1(m), g2(m), j1(nj), j2(nj), d1(n), d2(n), h1(nh), h2(nh);
    serial.EvaluateConstraints(x, g1);
    threaded.EvaluateConstraints(x, g2);
    serial.EvaluateJacobian(x, j1);
    threaded.EvaluateJacobian(x, j2);
    serial.EvaluateCostGradient(x, d1);
    threaded.EvaluateCostGradient(x, d2);
    serial.EvaluateHessian(x, 0.7, lambda, h1);
    threaded.EvaluateHessian(x, 0.7, lambda, h2);
    EXPECT_EQ(serial.EvaluateCost(x), threaded.EvaluateCost(x));
    EXPECT_EQ(g1, g2);
    EXPECT_EQ(j1, j2);
    EXPECT_EQ(d1, d2);
    EXPECT_EQ(h1, h2);
    EXPECT_GT(d1.cwiseAbs().maxCoeff(), 0.0);
  }
  // Wall time and calls are counted per program call, and Build starts them again.
  const EvaluationStats& stats = threaded.evaluation_stats();
  EXPECT_EQ(stats.value_calls, 6);  // 3 × (constraints, cost)
  EXPECT_EQ(stats.derivative_calls, 6);
  EXPECT_EQ(stats.hessian_calls, 3);
  EXPECT_GT(stats.derivative_s, 0.0);
  threaded.Build();
  EXPECT_EQ(threaded.evaluation_stats().derivative_calls, 0);
  EXPECT_EQ(threaded.evaluation_stats().derivative_s, 0.0);
}

TEST(ProgramThreadsTest, ABlocksExceptionReachesTheCaller) {
  Program program;
  BuildThreadedChain(program, 2);
  program.AddConstraintSet(std::make_unique<ThrowingConstraint>());
  program.Build();
  Eigen::VectorXd g(program.num_constraints());
  EXPECT_THAT(
      [&] { program.EvaluateConstraints(Eigen::VectorXd::Zero(program.num_variables()), g); },
      ::testing::ThrowsMessage<std::runtime_error>(
          ::testing::StrEq("constraint set 'throwing': no value")));
}

TEST(ProgramThreadsTest, RejectsANegativeThreadCount) {
  Program program;
  EXPECT_THAT([&] { program.SetEvaluationThreads(-1); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::StrEq(
                  "program: evaluation threads must be >= 0 (0: one per core), got -1")));
  program.SetEvaluationThreads(0);
  program.Build();
  EXPECT_GE(program.evaluation_threads(), 1);
}

}  // namespace
}  // namespace caper::opt
