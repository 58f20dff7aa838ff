// Benchmarks of the optimization layer: the dense QP on a landing-controller-shaped problem
// (the 1 kHz loop), and Ipopt on HS071 as a reference point.

#include <benchmark/benchmark.h>

#include <memory>

#include <Eigen/Core>

#include "optimization/nlp/infinity.h"
#include "optimization/nlp/ipopt_solver.h"
#include "optimization/nlp/knot_constraint_set.h"
#include "optimization/nlp/knot_cost_term.h"
#include "optimization/nlp/program.h"
#include "optimization/qp/dense_qp_solver.h"

namespace caper::opt {
namespace {

Eigen::Matrix3d Hat(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// 4 feet × 3 forces; friction pyramid (4 rows per foot) and normal-force bounds:
// min ‖A f - b‖²_S + α‖f‖²_W with A = [I I I I; r̂1 r̂2 r̂3 r̂4] (6 × 12).
DenseQp LandingQp() {
  const double mass = 12.0, mu = 0.6, alpha = 1e-3;
  const Eigen::Vector3d feet[4] = {
      {0.18, -0.13, -0.3}, {0.18, 0.13, -0.3}, {-0.18, -0.13, -0.3}, {-0.18, 0.13, -0.3}};
  Eigen::Matrix<double, 6, 12> a;
  for (int i = 0; i < 4; ++i) {
    a.block<3, 3>(0, 3 * i).setIdentity();
    a.block<3, 3>(3, 3 * i) = Hat(feet[i]);
  }
  Eigen::Matrix<double, 6, 1>
      wrench;  // decelerate a body landing forward: friction and force limits bind
  wrench << 200.0, -80.0, mass * (9.81 + 15.0), 0.8, -1.2, 0.3;
  Eigen::Matrix<double, 6, 1> weights;
  weights << 1, 1, 10, 20, 20, 10;
  DenseQp qp;
  qp.Resize(12, 0, 16);
  qp.hessian = 2.0 * a.transpose() * weights.asDiagonal() * a +
               2.0 * alpha * Eigen::MatrixXd::Identity(12, 12);
  qp.gradient = -2.0 * a.transpose() * weights.asDiagonal() * wrench;
  for (int i = 0; i < 4; ++i) {
    const int x = 3 * i, y = x + 1, z = x + 2;
    qp.inequality_matrix(4 * i + 0, x) = 1.0;
    qp.inequality_matrix(4 * i + 1, x) = -1.0;
    qp.inequality_matrix(4 * i + 2, y) = 1.0;
    qp.inequality_matrix(4 * i + 3, y) = -1.0;
    for (int r = 0; r < 4; ++r) qp.inequality_matrix(4 * i + r, z) = -mu;
    qp.lower[z] = 10.0;
    qp.upper[z] = 60.0;  // active: the wanted deceleration needs more than 4 × 60 N
  }
  return qp;
}

void BM_LandingQpCold(benchmark::State& state) {
  const DenseQp qp = LandingQp();
  DenseQpSolver solver(12, 0, 16);
  DenseQpSolution solution;
  for (auto _ : state) {
    solver.ResetWarmStart();
    solver.Solve(qp, solution);
    benchmark::DoNotOptimize(solution.x.data());
  }
  if (solution.status != QpStatus::kOptimal) state.SkipWithError("landing QP not optimal");
  state.counters["iterations"] = solution.iterations;
  state.counters["active"] = solution.num_active;
}
BENCHMARK(BM_LandingQpCold)->Unit(benchmark::kMicrosecond);

void BM_LandingQpWarm(benchmark::State& state) {
  DenseQp qp = LandingQp();
  const Eigen::VectorXd gradient = qp.gradient;
  DenseQpSolver solver(12, 0, 16);
  DenseQpSolution solution;
  solver.Solve(qp, solution);
  int tick = 0;
  for (auto _ : state) {
    // The next controller tick: a slightly different wanted wrench.
    qp.gradient = gradient * (1.0 + 1e-3 * (tick++ % 7));
    solver.Solve(qp, solution);
    benchmark::DoNotOptimize(solution.x.data());
  }
  if (solution.status != QpStatus::kOptimal) state.SkipWithError("landing QP not optimal");
  state.counters["iterations"] = solution.iterations;
}
BENCHMARK(BM_LandingQpWarm)->Unit(benchmark::kMicrosecond);

struct Hs071Constraints {
  static constexpr int kInputSize = 4;
  static constexpr int kOutputSize = 2;
  template <class T>
  void operator()(const Eigen::Matrix<T, 4, 1>& x, Eigen::Matrix<T, 2, 1>& g) const {
    g[0] = x[0] * x[1] * x[2] * x[3];
    g[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
  }
};
struct Hs071Cost {
  template <class T>
  void operator()(const Eigen::Matrix<T, 4, 1>& x, Eigen::Matrix<T, 1, 1>& f) const {
    f[0] = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
  }
};

void BM_IpoptHs071(benchmark::State& state) {
  Program program;
  program.AddVariableSet(VariableSet("x", Eigen::Vector4d::Constant(1.0),
                                     Eigen::Vector4d::Constant(5.0),
                                     Eigen::Vector4d(1.0, 5.0, 5.0, 1.0)));
  Eigen::MatrixXi inputs(4, 1);
  inputs << 0, 1, 2, 3;
  auto& g = program.AddConstraintSet(
      MakeKnotConstraintSet("hs071_constraints", {"x"}, inputs, Hs071Constraints{}));
  g.SetBounds(Eigen::Vector2d(25.0, 40.0), Eigen::Vector2d(kInf, 40.0));
  program.AddCostTerm(std::make_unique<KnotCostTerm<Hs071Cost, 4>>(
      "hs071_cost", std::vector<std::string>{"x"}, inputs, Hs071Cost{}));
  IpoptSolver solver;
  SolverOptions options;
  SolverResult result;
  for (auto _ : state) {
    result = solver.Solve(program, options);
    benchmark::DoNotOptimize(result.objective);
  }
  if (!result.success) state.SkipWithError("HS071 not solved");
  state.counters["iterations"] = result.iterations;
}
BENCHMARK(BM_IpoptHs071)->Unit(benchmark::kMicrosecond);

// One AutoDiff Jacobian + Hessian sweep of a knot constraint set (1000 knots, 4 -> 2).
struct Defect {
  static constexpr int kInputSize = 4;
  static constexpr int kOutputSize = 2;
  template <class T>
  void operator()(const Eigen::Matrix<T, 4, 1>& v, Eigen::Matrix<T, 2, 1>& out) const {
    using std::sin;
    out[0] = v[2] - v[0] - T(0.01) * v[1];
    out[1] = v[3] - v[1] + T(0.01) * sin(v[0]);
  }
};

void BM_KnotConstraintDerivatives(benchmark::State& state) {
  const int knots = 1000;
  Eigen::MatrixXi inputs(4, knots);
  for (int k = 0; k < knots; ++k) inputs.col(k) << k, knots + 1 + k, k + 1, knots + 2 + k;
  auto set = MakeKnotConstraintSet("defects", {"x"}, inputs, Defect{});
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(2 * knots + 2, -1.0, 1.0);
  const Eigen::VectorXd lambda = Eigen::VectorXd::Ones(2 * knots);
  Eigen::VectorXd jacobian(static_cast<Eigen::Index>(set->JacobianPattern().size()));
  Eigen::VectorXd hessian(static_cast<Eigen::Index>(set->HessianPattern().size()));
  for (auto _ : state) {
    set->EvaluateJacobian(x, jacobian);
    set->EvaluateHessian(x, lambda, hessian);
    benchmark::DoNotOptimize(jacobian.data());
    benchmark::DoNotOptimize(hessian.data());
  }
}
BENCHMARK(BM_KnotConstraintDerivatives)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace caper::opt

BENCHMARK_MAIN();
