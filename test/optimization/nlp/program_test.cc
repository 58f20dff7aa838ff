#include "optimization/nlp/program.h"

#include <gtest/gtest.h>

#include "optimization/nlp/derivative_checker.h"
#include "test/optimization/nlp/test_problems.h"

namespace caper::opt {
namespace {

// g = [a0 * b1, b0 + c0]: reads the sets in an order different from the program's.
class MixedConstraint final : public ConstraintSet {
 public:
  MixedConstraint() : ConstraintSet("mixed", 2, {"b", "a"}) {}
  void Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x,
                Eigen::Ref<Eigen::VectorXd> g) const override {
    // x = [b0, b1, a0]
    g[0] = x[2] * x[1];
    g[1] = x[0] * x[0];
  }
  SparsityPattern JacobianPattern() const override { return {{0, 2}, {0, 1}, {1, 0}}; }
  void EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>& x,
                        Eigen::Ref<Eigen::VectorXd> v) const override {
    v[0] = x[1];
    v[1] = x[2];
    v[2] = 2.0 * x[0];
  }
  bool HasHessian() const override { return true; }
  // (2, 1) in local indices is (a0, b1): upper triangle in global indices, must be swapped.
  SparsityPattern HessianPattern() const override { return {{2, 1}, {0, 0}}; }
  void EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>&,
                       const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       Eigen::Ref<Eigen::VectorXd> v) const override {
    v[0] = lambda[0];
    v[1] = 2.0 * lambda[1];
  }
};

class SquareCost final : public CostTerm {
 public:
  SquareCost() : CostTerm("square", {"b"}) {}
  double Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x) const override {
    return x.squaredNorm();
  }
  void EvaluateGradient(const Eigen::Ref<const Eigen::VectorXd>& x,
                        Eigen::Ref<Eigen::VectorXd> g) const override {
    g = 2.0 * x;
  }
  bool HasHessian() const override { return true; }
  SparsityPattern HessianPattern() const override { return {{0, 0}, {1, 1}}; }
  void EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>&, double s,
                       Eigen::Ref<Eigen::VectorXd> v) const override {
    v.setConstant(2.0 * s);
  }
};

void BuildMixed(Program& program) {
  program.AddVariableSet(VariableSet("a", 1));
  program.AddVariableSet(VariableSet("c", 3));
  program.AddVariableSet(VariableSet("b", 2));
  program.AddConstraintSet(std::make_unique<MixedConstraint>());
  program.AddCostTerm(std::make_unique<SquareCost>());
  program.Build();
}

TEST(ProgramTest, AssignsIndexRangesAndMapsPatterns) {
  Program program;
  BuildMixed(program);
  EXPECT_EQ(program.num_variables(), 6);
  EXPECT_EQ(program.num_constraints(), 2);
  EXPECT_EQ(program.VariableOffset("a"), 0);
  EXPECT_EQ(program.VariableOffset("c"), 1);
  EXPECT_EQ(program.VariableOffset("b"), 4);
  const SparsityPattern expected_jacobian = {{0, 0}, {0, 5}, {1, 4}};
  EXPECT_EQ(program.jacobian_pattern(), expected_jacobian);
  ASSERT_TRUE(program.HasExactHessian());
  const SparsityPattern expected_hessian = {{5, 0}, {4, 4}, {4, 4}, {5, 5}};
  EXPECT_EQ(program.hessian_pattern(), expected_hessian);

  Eigen::VectorXd x(6);
  x << 3.0, 0.0, 0.0, 0.0, 5.0, 7.0;  // a0 = 3, b = (5, 7)
  Eigen::VectorXd g(2);
  program.EvaluateConstraints(x, g);
  EXPECT_DOUBLE_EQ(g[0], 21.0);
  EXPECT_DOUBLE_EQ(g[1], 25.0);
  EXPECT_DOUBLE_EQ(program.EvaluateCost(x), 74.0);
  EXPECT_EQ(program.Values(x, "b"), Eigen::Vector2d(5.0, 7.0));
}

TEST(ProgramTest, DerivativeCheckerPassesOnCorrectBlocks) {
  Program program;
  BuildMixed(program);
  Eigen::VectorXd x(6);
  x << 0.3, -1.0, 2.0, 0.5, 1.5, -0.7;
  const DerivativeCheckReport report = DerivativeChecker().Check(program, x);
  EXPECT_TRUE(report.Passed(1e-7)) << report.ToString();
  // Blocks: mixed jacobian + hessian, square gradient + hessian, program x3.
  EXPECT_EQ(report.entries.size(), 7u);
}

TEST(ProgramTest, DerivativeCheckerCatchesWrongJacobian) {
  Program program;
  testing::BuildHs071(program, /*wrong_jacobian=*/true);
  const DerivativeCheckReport report =
      DerivativeChecker().Check(program, Eigen::Vector4d(1.0, 4.0, 4.0, 1.5));
  EXPECT_FALSE(report.Passed(1e-4));
  const DerivativeCheckEntry* worst = report.Worst();
  ASSERT_NE(worst, nullptr);
  EXPECT_EQ(worst->kind, "jacobian");
  EXPECT_TRUE(worst->block == "hs071_constraints" || worst->block == "program");
  EXPECT_EQ(worst->row, 1);  // the corrupted entry is ∂g1/∂x1
  EXPECT_EQ(worst->col, 1);
  EXPECT_NEAR(worst->max_abs_error, 0.01 * 8.0, 1e-6);

  Program right;
  testing::BuildHs071(right);
  EXPECT_TRUE(DerivativeChecker().Check(right, Eigen::Vector4d(1.0, 4.0, 4.0, 1.5)).Passed(1e-7));
}

TEST(ProgramTest, DerivativeCheckerCatchesMissingPatternEntry) {
  class Missing final : public ConstraintSet {
   public:
    Missing() : ConstraintSet("missing", 1, {"x"}) {}
    void Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> g) const override {
      g[0] = x[0] * x[1];
    }
    SparsityPattern JacobianPattern() const override { return {{0, 0}}; }  // forgets ∂/∂x1
    void EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>& x,
                          Eigen::Ref<Eigen::VectorXd> v) const override {
      v[0] = x[1];
    }
  };
  const Missing set;
  const DerivativeCheckEntry entry = DerivativeChecker().CheckJacobian(set, Eigen::Vector2d(2, 3));
  EXPECT_NEAR(entry.max_abs_error, 2.0, 1e-6);
  EXPECT_EQ(entry.col, 1);
}

TEST(ProgramTest, ErrorsNameTheBlock) {
  Program program;
  program.AddVariableSet(VariableSet("a", 1));
  EXPECT_THROW(program.AddVariableSet(VariableSet("a", 2)), std::invalid_argument);
  program.AddConstraintSet(std::make_unique<MixedConstraint>());
  try {
    program.Build();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "program: constraint set 'mixed' reads unknown variable set 'b'");
  }
  EXPECT_THROW(program.AddConstraintSet(std::make_unique<MixedConstraint>()),
               std::invalid_argument);
  try {
    VariableSet("v", Eigen::Vector2d(0, 2), Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 0));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "variable set 'v': bounds of variable 1 are invalid (lower 2.000000, upper "
                 "1.000000)");
  }
  Program unbuilt;
  EXPECT_THROW(unbuilt.EvaluateCost(Eigen::VectorXd()), std::logic_error);
}

TEST(ProgramTest, MaxConstraintViolationIncludesVariableBounds) {
  Program program;
  testing::BuildHs071(program);
  program.Build();
  // Feasible for g (product 25 < 36, Σx² = 40 fails: 1+4+... ) : check the bound part alone.
  Eigen::Vector4d x(0.5, 4.74299963, 3.82114998, 1.37940829);
  EXPECT_GE(program.MaxConstraintViolation(x), 0.5);
  EXPECT_NEAR(program.MaxConstraintViolation(Eigen::VectorXd(testing::Hs071Solution())), 0.0, 1e-6);
}

}  // namespace
}  // namespace caper::opt
