#include "optimization/nlp/ipopt_solver.h"

#include <dlfcn.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "optimization/nlp/derivative_checker.h"
#include "optimization/nlp/knot_constraint_set.h"
#include "optimization/nlp/knot_cost_term.h"
#include "test/optimization/nlp/test_problems.h"

namespace caper::opt {
namespace {

using testing::BuildHs071;
using testing::BuildHs071AutoDiff;
using testing::BuildRosenbrockDisk;

SolverOptions Quiet() {
  SolverOptions options;
  options.tolerance = 1e-9;
  return options;
}

void ExpectHs071(const SolverResult& result) {
  ASSERT_TRUE(result.success) << result.backend_status;
  EXPECT_EQ(result.status, SolverStatus::kSolved);
  EXPECT_NEAR(result.objective, testing::kHs071Objective, 1e-6);
  EXPECT_TRUE(result.x.isApprox(Eigen::VectorXd(testing::Hs071Solution()), 1e-6))
      << result.x.transpose();
  // Ipopt relaxes bounds by bound_relax_factor (1e-8) by default.
  EXPECT_LE(result.max_constraint_violation, 1e-7);
  EXPECT_GT(result.iterations, 0);
  EXPECT_GE(result.wall_time_s, 0.0);
}

TEST(IpoptSolverTest, Hs071ExactHessian) {
  Program program;
  BuildHs071(program);
  IpoptSolver solver;
  const SolverResult result = solver.Solve(program, Quiet());
  ExpectHs071(result);
  EXPECT_EQ(result.backend_status, "Ipopt: Solve_Succeeded");
  // Stationarity with Ipopt's sign convention: ∇f + Jᵀλ - z_L + z_U = 0.
  Eigen::VectorXd gradient(4);
  program.EvaluateCostGradient(result.x, gradient);
  Eigen::VectorXd values(static_cast<Eigen::Index>(program.jacobian_pattern().size()));
  program.EvaluateJacobian(result.x, values);
  Eigen::VectorXd residual =
      gradient - result.lower_bound_multipliers + result.upper_bound_multipliers;
  for (size_t k = 0; k < program.jacobian_pattern().size(); ++k) {
    const Nonzero& nz = program.jacobian_pattern()[k];
    residual[nz.col] +=
        values[static_cast<Eigen::Index>(k)] * result.constraint_multipliers[nz.row];
  }
  EXPECT_LT(residual.lpNorm<Eigen::Infinity>(), 1e-6);
}

// SolverOptions::single_threaded_blas: the loaded OpenBLAS (Debian's libopenblas0, the BLAS
// alternative scripts/install-deps installs) runs one thread after a solve.
TEST(IpoptSolverTest, SolveRunsOpenBlasOnOneThread) {
  void* get = dlsym(RTLD_DEFAULT, "openblas_get_num_threads");
  void* set = dlsym(RTLD_DEFAULT, "openblas_set_num_threads");
  if (get == nullptr || set == nullptr) GTEST_SKIP() << "the loaded BLAS is not OpenBLAS";
  const auto threads = reinterpret_cast<int (*)()>(get);
  const auto set_threads = reinterpret_cast<void (*)(int)>(set);
  const int original = threads();
  set_threads(2);  // whatever an earlier solve in this process or the environment left
  ASSERT_EQ(threads(), 2) << "this OpenBLAS was built for one thread";
  Program program;
  BuildHs071(program);
  SolverOptions options = Quiet();
  options.single_threaded_blas = false;
  ExpectHs071(IpoptSolver().Solve(program, options));
  EXPECT_EQ(threads(), 2);  // left alone
  options.single_threaded_blas = true;
  ExpectHs071(IpoptSolver().Solve(program, options));
  EXPECT_EQ(threads(), 1);
  set_threads(original);
}

TEST(IpoptSolverTest, Hs071LimitedMemory) {
  Program program;
  BuildHs071(program);
  SolverOptions options = Quiet();
  options.hessian = HessianMode::kLimitedMemory;
  ExpectHs071(IpoptSolver().Solve(program, options));
}

TEST(IpoptSolverTest, Hs071AutoDiffBlocksMatchHandWritten) {
  Program program;
  BuildHs071AutoDiff(program);
  ASSERT_NO_THROW(program.Build());
  EXPECT_TRUE(program.HasExactHessian());
  const DerivativeCheckReport report =
      DerivativeChecker().Check(program, Eigen::Vector4d(1.3, 4.1, 3.7, 1.9));
  EXPECT_TRUE(report.Passed(1e-6)) << report.ToString();
  ExpectHs071(IpoptSolver().Solve(program, Quiet()));
}

TEST(IpoptSolverTest, AutoDiffWithoutHessianUsesLimitedMemory) {
  Program program;
  BuildHs071AutoDiff(program, /*exact_hessian=*/false);
  program.Build();
  EXPECT_FALSE(program.HasExactHessian());
  ExpectHs071(IpoptSolver().Solve(program, Quiet()));
  SolverOptions exact = Quiet();
  exact.hessian = HessianMode::kExact;
  EXPECT_THROW(IpoptSolver().Solve(program, exact), std::invalid_argument);
}

TEST(IpoptSolverTest, RosenbrockOnDisk) {
  for (HessianMode mode : {HessianMode::kExact, HessianMode::kLimitedMemory}) {
    Program program;
    BuildRosenbrockDisk(program);
    SolverOptions options = Quiet();
    options.hessian = mode;
    const SolverResult result = IpoptSolver().Solve(program, options);
    ASSERT_TRUE(result.success) << result.backend_status;
    EXPECT_NEAR(result.x[0], testing::RosenbrockDiskSolution()[0], 1e-6);
    EXPECT_NEAR(result.x[1], testing::RosenbrockDiskSolution()[1], 1e-6);
    EXPECT_NEAR(result.objective, testing::kRosenbrockDiskObjective, 1e-8);
    EXPECT_NEAR(result.x.squaredNorm(), 1.0, 1e-8);  // the disk constraint is active
  }
}

TEST(IpoptSolverTest, InfeasibleProblemIsReported) {
  Program program;
  BuildRosenbrockDisk(program, /*infeasible=*/true);
  const SolverResult result = IpoptSolver().Solve(program, Quiet());
  EXPECT_FALSE(result.success);
  EXPECT_EQ(result.status, SolverStatus::kInfeasible) << result.backend_status;
  EXPECT_EQ(result.backend_status, "Ipopt: Infeasible_Problem_Detected");
  EXPECT_GT(result.max_constraint_violation, 0.1);
}

TEST(IpoptSolverTest, WarmStartFromSolutionConvergesQuickly) {
  Program program;
  BuildHs071(program);
  const SolverResult cold = IpoptSolver().Solve(program, Quiet());
  ASSERT_TRUE(cold.success);
  SolverOptions options = Quiet();
  options.warm_start = &cold;
  const SolverResult warm = IpoptSolver().Solve(program, options);
  ExpectHs071(warm);
  EXPECT_LT(warm.iterations, cold.iterations);
}

TEST(IpoptSolverTest, IterationCallbackSeesProgressAndCanStop) {
  Program program;
  BuildHs071(program);
  SolverOptions options = Quiet();
  int calls = 0;
  options.iteration_callback = [&](const IterationInfo& info) {
    EXPECT_EQ(info.iteration, calls);
    ++calls;
    return info.iteration < 3;
  };
  const SolverResult result = IpoptSolver().Solve(program, options);
  EXPECT_EQ(calls, 4);
  EXPECT_EQ(result.status, SolverStatus::kUserStop);
  EXPECT_FALSE(result.success);
  EXPECT_EQ(result.x.size(), 4);
}

// MUMPS through the MA57 adapter (the default) and through Ipopt's own interface: one problem per
// Hessian mode, the same optimum; only the adapter counts its calls, and with L-BFGS it solves
// several columns a call (the low-rank update's).
TEST(IpoptSolverTest, BothWaysOfCallingMumpsAgree) {
  for (HessianMode mode : {HessianMode::kExact, HessianMode::kLimitedMemory}) {
    SolverResult results[2];
    for (IpoptLinearSolver linear_solver :
         {IpoptLinearSolver::kMumpsAllColumns, IpoptLinearSolver::kMumpsOneColumn}) {
      Program program;
      BuildRosenbrockDisk(program);
      SolverOptions options = Quiet();
      options.hessian = mode;
      options.linear_solver = linear_solver;
      results[static_cast<int>(linear_solver)] = IpoptSolver().Solve(program, options);
    }
    for (const SolverResult& r : results) {
      ASSERT_TRUE(r.success) << r.backend_status;
      EXPECT_NEAR(r.objective, testing::kRosenbrockDiskObjective, 1e-8);
    }
    EXPECT_LE((results[0].x - results[1].x).cwiseAbs().maxCoeff(), 1e-7);
    EXPECT_GE(results[0].kkt_factorizations, results[0].iterations);
    EXPECT_GE(results[0].kkt_solve_calls, results[0].kkt_factorizations);
    if (mode == HessianMode::kLimitedMemory) {
      EXPECT_GT(results[0].kkt_solved_columns, results[0].kkt_solve_calls);
    }
    EXPECT_EQ(results[1].kkt_factorizations, 0);
    EXPECT_EQ(results[1].kkt_solve_calls, 0);
  }
}

// A pass-through `linear_solver ma57` goes through the adapter too (its session is always open).
TEST(IpoptSolverTest, PassThroughMa57UsesTheAdapter) {
  Program program;
  BuildHs071(program);
  SolverOptions options = Quiet();
  options.linear_solver = IpoptLinearSolver::kMumpsOneColumn;
  options.string_options["linear_solver"] = "ma57";
  options.string_options["linear_system_scaling"] = "none";
  const SolverResult result = IpoptSolver().Solve(program, options);
  ExpectHs071(result);
  EXPECT_GT(result.kkt_factorizations, 0);
}

TEST(IpoptSolverTest, PivotToleranceOutsideMa57sRangeThrows) {
  Program program;
  BuildHs071(program);
  SolverOptions options = Quiet();
  options.double_options["mumps_pivtol"] = 0.0;
  EXPECT_THAT([&] { IpoptSolver().Solve(program, options); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::StrEq(
                  "IpoptSolver: mumps_pivtol and mumps_pivtolmax must be in (0, 1) with MUMPS "
                  "through MA57 (SolverOptions::linear_solver kMumpsAllColumns), got 0.000000 "
                  "and 0.100000")));
  options.double_options["mumps_pivtol"] = 0.5;  // above the default maximum: raises it
  ExpectHs071(IpoptSolver().Solve(program, options));
}

TEST(IpoptSolverTest, OptionsArePassedThrough) {
  Program program;
  BuildHs071(program);
  SolverOptions options = Quiet();
  options.int_options["max_iter"] = 2;
  const SolverResult result = IpoptSolver().Solve(program, options);
  EXPECT_EQ(result.status, SolverStatus::kMaxIterations);
  EXPECT_EQ(result.iterations, 2);

  SolverOptions bad = Quiet();
  bad.string_options["no_such_option"] = "yes";
  try {
    IpoptSolver().Solve(program, bad);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "IpoptSolver: option 'no_such_option' rejected value 'yes'");
  }
}

TEST(IpoptSolverTest, WarmStartOfWrongSizeThrows) {
  Program program;
  BuildHs071(program);
  SolverResult wrong;
  wrong.x = Eigen::VectorXd::Zero(3);
  SolverOptions options = Quiet();
  options.warm_start = &wrong;
  EXPECT_THROW(IpoptSolver().Solve(program, options), std::invalid_argument);
}

// HS071 written in other units, y = u ⊙ x, with the cost ×100 and the equality row ×1000 so that
// Ipopt's gradient rule scales both down, plus a fixed variable. With VariableSet scales u the
// solver must see exactly the problem in x: the same iterates, so the same iteration count as HS071
// in x, and y = u ⊙ x*.
struct Hs071InUnits {
  Eigen::Vector4d u;
  template <class T>
  Eigen::Matrix<T, 4, 1> X(const Eigen::Matrix<T, 4, 1>& y) const {
    return y.cwiseQuotient(u.cast<T>());
  }
};
struct Hs071InUnitsConstraints : Hs071InUnits {
  static constexpr int kInputSize = 4;
  static constexpr int kOutputSize = 2;
  template <class T>
  void operator()(const Eigen::Matrix<T, 4, 1>& y, Eigen::Matrix<T, 2, 1>& g) const {
    const Eigen::Matrix<T, 4, 1> x = X(y);
    g[0] = x[0] * x[1] * x[2] * x[3];
    g[1] = T(1000.0) * x.squaredNorm();
  }
};
struct Hs071InUnitsCost : Hs071InUnits {
  template <class T>
  void operator()(const Eigen::Matrix<T, 4, 1>& y, Eigen::Matrix<T, 1, 1>& f) const {
    const Eigen::Matrix<T, 4, 1> x = X(y);
    f[0] = T(100.0) * (x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2]);
  }
};

// A constant of the objective through a fixed variable: its large derivative must not count in
// the gradient rule (Ipopt removes fixed variables before applying its own).
struct FixedOffsetCost {
  template <class T>
  void operator()(const Eigen::Matrix<T, 1, 1>& z, Eigen::Matrix<T, 1, 1>& f) const {
    f[0] = T(1e5) * z[0];
  }
};

void BuildHs071InUnits(Program& program, const Eigen::Vector4d& u, bool scaled) {
  VariableSet& y = program.AddVariableSet(
      VariableSet("y", u, 5.0 * u, u.cwiseProduct(Eigen::Vector4d(1.0, 5.0, 5.0, 1.0))));
  if (scaled) {
    for (int i = 0; i < 4; ++i) y.SetScale(i, u[i]);
  }
  Eigen::MatrixXi inputs(4, 1);
  inputs << 0, 1, 2, 3;
  auto& g = program.AddConstraintSet(
      MakeKnotConstraintSet("constraints", {"y"}, inputs, Hs071InUnitsConstraints{{u}}));
  g.SetBounds(Eigen::Vector2d(25.0, 40000.0), Eigen::Vector2d(opt::kInf, 40000.0));
  program.AddCostTerm(std::make_unique<KnotCostTerm<Hs071InUnitsCost, 4>>(
      "cost", std::vector<std::string>{"y"}, inputs, Hs071InUnitsCost{{u}}));
  program.AddVariableSet(VariableSet("z", Eigen::VectorXd::Ones(1), Eigen::VectorXd::Ones(1),
                                     Eigen::VectorXd::Ones(1)));
  program.AddCostTerm(std::make_unique<KnotCostTerm<FixedOffsetCost, 1>>(
      "fixed_offset", std::vector<std::string>{"z"}, Eigen::MatrixXi::Zero(1, 1),
      FixedOffsetCost{}));
}

TEST(IpoptSolverTest, VariableScalesUndoUnits) {
  const Eigen::Vector4d u(1.0, 1000.0, 1e-3, 1.0);
  Program plain, in_units;
  BuildHs071InUnits(plain, Eigen::Vector4d::Ones(), /*scaled=*/false);
  BuildHs071InUnits(in_units, u, /*scaled=*/true);
  SolverOptions options = Quiet();
  options.double_options["bound_relax_factor"] = 0.0;
  options.constraint_tolerance = 1e-4;  // of a row of size 40000
  const SolverResult x = IpoptSolver().Solve(plain, options);
  const SolverResult y = IpoptSolver().Solve(in_units, options);
  ASSERT_TRUE(x.success) << x.backend_status << ", violation " << x.max_constraint_violation;
  ASSERT_TRUE(y.success) << y.backend_status << ", violation " << y.max_constraint_violation;
  EXPECT_TRUE(x.x.head<4>().isApprox(Eigen::VectorXd(testing::Hs071Solution()), 1e-6))
      << x.x.transpose();
  EXPECT_TRUE(y.x.head<4>().cwiseQuotient(u).isApprox(x.x.head<4>(), 1e-6)) << y.x.transpose();
  EXPECT_EQ(y.iterations, x.iterations);
}

TEST(IpoptSolverTest, VariableScaleMustBePositive) {
  VariableSet set("v", 2);
  EXPECT_THROW(
      {
        try {
          set.SetScale(1, 0.0);
        } catch (const std::invalid_argument& e) {
          EXPECT_STREQ(e.what(),
                       "variable set 'v': scale 0.000000 of variable 1 is not a "
                       "positive finite number");
          throw;
        }
      },
      std::invalid_argument);
  EXPECT_THROW(set.SetScale(-1.0), std::invalid_argument);
  EXPECT_THROW(set.SetScale(2, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace caper::opt
