#pragma once

// Helpers for the QP tests: random strictly convex QPs with a known optimum, the same QP as an
// NLP Program (for Ipopt), and an independent KKT check.

#include <algorithm>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>

#include "optimization/nlp/constraint_set.h"
#include "optimization/nlp/cost_term.h"
#include "optimization/nlp/infinity.h"
#include "optimization/nlp/program.h"
#include "optimization/qp/dense_qp.h"
#include "optimization/qp/dense_qp_solution.h"

namespace caper::opt::testing {

// [A_eq; A_in] x with bounds [b_eq, b_eq] and [-inf, b_in].
class LinearRows final : public ConstraintSet {
 public:
  explicit LinearRows(const DenseQp& qp)
      : ConstraintSet("linear_rows", qp.num_equalities() + qp.num_inequalities(), {"x"}) {
    matrix_.resize(size(), qp.num_variables());
    matrix_ << qp.equality_matrix, qp.inequality_matrix;
    Eigen::VectorXd lower(size()), upper(size());
    lower << qp.equality_rhs, Eigen::VectorXd::Constant(qp.num_inequalities(), -kInf);
    upper << qp.equality_rhs, qp.inequality_rhs;
    SetBounds(lower, upper);
  }
  void Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x,
                Eigen::Ref<Eigen::VectorXd> g) const override {
    g.noalias() = matrix_ * x;
  }
  SparsityPattern JacobianPattern() const override {
    SparsityPattern p;
    for (int r = 0; r < matrix_.rows(); ++r) {
      for (int c = 0; c < matrix_.cols(); ++c) p.push_back({r, c});
    }
    return p;
  }
  void EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>&,
                        Eigen::Ref<Eigen::VectorXd> v) const override {
    int k = 0;
    for (int r = 0; r < matrix_.rows(); ++r) {
      for (int c = 0; c < matrix_.cols(); ++c) v[k++] = matrix_(r, c);
    }
  }
  bool HasHessian() const override { return true; }  // linear: zero Hessian, empty pattern
  void EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>&,
                       const Eigen::Ref<const Eigen::VectorXd>&,
                       Eigen::Ref<Eigen::VectorXd>) const override {}

 private:
  Eigen::MatrixXd matrix_;
};

class QuadraticCost final : public CostTerm {
 public:
  explicit QuadraticCost(const DenseQp& qp)
      : CostTerm("quadratic", {"x"}), hessian_(qp.hessian), gradient_(qp.gradient) {}
  double Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x) const override {
    return 0.5 * x.dot(hessian_ * x) + gradient_.dot(x);
  }
  void EvaluateGradient(const Eigen::Ref<const Eigen::VectorXd>& x,
                        Eigen::Ref<Eigen::VectorXd> g) const override {
    g.noalias() = hessian_ * x + gradient_;
  }
  bool HasHessian() const override { return true; }
  SparsityPattern HessianPattern() const override {
    SparsityPattern p;
    for (int r = 0; r < hessian_.rows(); ++r) {
      for (int c = 0; c <= r; ++c) p.push_back({r, c});
    }
    return p;
  }
  void EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>&, double s,
                       Eigen::Ref<Eigen::VectorXd> v) const override {
    int k = 0;
    for (int r = 0; r < hessian_.rows(); ++r) {
      for (int c = 0; c <= r; ++c) v[k++] = s * hessian_(r, c);
    }
  }

 private:
  Eigen::MatrixXd hessian_;
  Eigen::VectorXd gradient_;
};

inline void BuildQpProgram(const DenseQp& qp, Program& program) {
  const int n = qp.num_variables();
  program.AddVariableSet(
      VariableSet("x", qp.lower.size() == n ? qp.lower : Eigen::VectorXd::Constant(n, -kInf),
                  qp.upper.size() == n ? qp.upper : Eigen::VectorXd::Constant(n, kInf),
                  Eigen::VectorXd::Zero(n)));
  program.AddConstraintSet(std::make_unique<LinearRows>(qp));
  program.AddCostTerm(std::make_unique<QuadraticCost>(qp));
}

// KKT conditions of DenseQpSolution's convention, checked from the problem data alone.
inline void ExpectKkt(const DenseQp& qp, const DenseQpSolution& s, double tol) {
  const int n = qp.num_variables();
  Eigen::VectorXd residual = qp.hessian * s.x + qp.gradient + s.bound_multipliers;
  if (qp.num_equalities() > 0) residual += qp.equality_matrix.transpose() * s.equality_multipliers;
  if (qp.num_inequalities() > 0) {
    residual += qp.inequality_matrix.transpose() * s.inequality_multipliers;
  }
  EXPECT_LT(residual.lpNorm<Eigen::Infinity>(), tol) << "stationarity";
  if (qp.num_equalities() > 0) {
    EXPECT_LT((qp.equality_matrix * s.x - qp.equality_rhs).lpNorm<Eigen::Infinity>(), tol);
  }
  for (int i = 0; i < qp.num_inequalities(); ++i) {
    const double slack = qp.inequality_rhs[i] - qp.inequality_matrix.row(i).dot(s.x);
    EXPECT_GT(slack, -tol) << "row " << i;
    EXPECT_GT(s.inequality_multipliers[i], -tol) << "row " << i;
    EXPECT_LT(std::abs(slack * s.inequality_multipliers[i]), tol) << "row " << i;
  }
  for (int j = 0; j < n; ++j) {
    const double lower = qp.lower.size() ? qp.lower[j] : -kInf;
    const double upper = qp.upper.size() ? qp.upper[j] : kInf;
    EXPECT_GT(s.x[j] - lower, -tol) << "lower bound " << j;
    EXPECT_GT(upper - s.x[j], -tol) << "upper bound " << j;
    const double y = s.bound_multipliers[j];
    if (y > tol) {
      EXPECT_LT(std::abs(upper - s.x[j]) * y, tol) << "upper bound " << j;
    }
    if (y < -tol) {
      EXPECT_LT(std::abs(s.x[j] - lower) * -y, tol) << "lower bound " << j;
    }
  }
}

struct RandomQp {
  DenseQp qp;
  Eigen::VectorXd solution;
};

// A strictly convex QP whose optimum `solution` is known by construction: a set of constraints
// is made active at x* with positive multipliers, g chosen so that the KKT conditions hold.
// `degenerate` adds duplicated and linearly dependent active rows and a duplicated equality.
inline RandomQp MakeRandomQp(std::mt19937& rng, int n, bool degenerate) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0), positive(0.2, 2.0), slack(0.1, 1.0);
  std::uniform_int_distribution<int> coin(0, 2);
  RandomQp out;
  const Eigen::MatrixXd m = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return unit(rng); });
  const Eigen::MatrixXd h = m.transpose() * m + 0.1 * Eigen::MatrixXd::Identity(n, n);
  const Eigen::VectorXd x = Eigen::VectorXd::NullaryExpr(n, [&] { return unit(rng); });
  const int me = n / 5;
  const int num_active_bounds = n / 5;
  const int num_active_rows = std::max(1, n - me - num_active_bounds - 1);
  const int num_inactive_rows = n;
  std::vector<Eigen::VectorXd> in_rows;
  std::vector<double> in_rhs, in_multiplier;
  for (int i = 0; i < num_active_rows + num_inactive_rows; ++i) {
    const Eigen::VectorXd a = Eigen::VectorXd::NullaryExpr(n, [&] { return unit(rng); });
    const bool active = i < num_active_rows;
    in_rows.push_back(a);
    in_rhs.push_back(a.dot(x) + (active ? 0.0 : slack(rng)));
    in_multiplier.push_back(active ? positive(rng) : 0.0);
  }
  Eigen::MatrixXd a_eq = Eigen::MatrixXd::NullaryExpr(me, n, [&] { return unit(rng); });
  Eigen::VectorXd y_eq = Eigen::VectorXd::NullaryExpr(me, [&] { return unit(rng); });
  if (degenerate) {
    // Duplicate the first active row, add the sum of the first two, both with zero multiplier.
    in_rows.push_back(in_rows[0]);
    in_rhs.push_back(in_rhs[0]);
    in_multiplier.push_back(0.0);
    if (num_active_rows >= 2) {
      in_rows.push_back(in_rows[0] + in_rows[1]);
      in_rhs.push_back(in_rhs[0] + in_rhs[1]);
      in_multiplier.push_back(0.0);
    }
    if (me > 0) {
      a_eq.conservativeResize(me + 1, n);
      a_eq.row(me) = 2.0 * a_eq.row(0);
      y_eq.conservativeResize(me + 1);
      y_eq[me] = 0.0;
    }
  }
  // Shuffle the rows so active ones are not all first.
  std::vector<int> order(in_rows.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::shuffle(order.begin(), order.end(), rng);
  const int mi = static_cast<int>(in_rows.size());
  out.qp.Resize(n, static_cast<int>(a_eq.rows()), mi);
  out.qp.hessian = h;
  out.qp.equality_matrix = a_eq;
  out.qp.equality_rhs = a_eq * x;
  Eigen::VectorXd y_in(mi);
  for (int i = 0; i < mi; ++i) {
    out.qp.inequality_matrix.row(i) = in_rows[order[i]].transpose();
    out.qp.inequality_rhs[i] = in_rhs[order[i]];
    y_in[i] = in_multiplier[order[i]];
  }
  Eigen::VectorXd y_bound = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < n; ++j) {
    if (j < num_active_bounds) {
      if (coin(rng) == 0) {
        out.qp.lower[j] = x[j];
        y_bound[j] = -positive(rng);
      } else {
        out.qp.upper[j] = x[j];
        y_bound[j] = positive(rng);
      }
    } else if (coin(rng) != 0) {
      out.qp.lower[j] = x[j] - slack(rng);
      out.qp.upper[j] = x[j] + slack(rng);
    }
  }
  out.qp.gradient = -h * x - out.qp.inequality_matrix.transpose() * y_in - y_bound;
  if (a_eq.rows() > 0) out.qp.gradient -= a_eq.transpose() * y_eq;
  out.solution = x;
  return out;
}

}  // namespace caper::opt::testing
