#include "optimization/nlp/derivative_checker.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace caper::opt {

double DerivativeCheckReport::max_rel_error() const {
  const DerivativeCheckEntry* worst = Worst();
  return worst == nullptr ? 0.0 : worst->max_rel_error;
}

const DerivativeCheckEntry* DerivativeCheckReport::Worst() const {
  const DerivativeCheckEntry* worst = nullptr;
  for (const auto& e : entries) {
    if (worst == nullptr || e.max_rel_error > worst->max_rel_error) worst = &e;
  }
  return worst;
}

bool DerivativeCheckReport::Passed(double tolerance) const { return max_rel_error() <= tolerance; }

std::string DerivativeCheckReport::ToString() const {
  std::ostringstream out;
  for (const auto& e : entries) {
    out << e.block << " " << e.kind << ": abs " << e.max_abs_error << ", rel " << e.max_rel_error
        << " at (" << e.row << ", " << e.col << "), analytic " << e.analytic << " vs fd "
        << e.finite_difference << "\n";
  }
  return out.str();
}

namespace {

using Evaluate = std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&)>;

// Compares the sparse matrix (pattern, values) of size rows × x.size() with central
// differences of `evaluate`, one column at a time.
DerivativeCheckEntry Compare(const std::string& block, const std::string& kind, int rows,
                             const Eigen::VectorXd& x, const Evaluate& evaluate,
                             const SparsityPattern& pattern, const Eigen::VectorXd& values,
                             double step) {
  const Eigen::Index n = x.size();
  std::vector<std::vector<std::pair<int, double>>> columns(static_cast<size_t>(n));
  for (size_t k = 0; k < pattern.size(); ++k) {
    columns[pattern[k].col].push_back({pattern[k].row, values[static_cast<Eigen::Index>(k)]});
  }
  DerivativeCheckEntry entry{block, kind};
  Eigen::VectorXd plus(rows), minus(rows), analytic = Eigen::VectorXd::Zero(rows);
  Eigen::VectorXd xp = x;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double h = step * std::max(1.0, std::abs(x[j]));
    xp[j] = x[j] + h;
    evaluate(xp, plus);
    xp[j] = x[j] - h;
    evaluate(xp, minus);
    xp[j] = x[j];
    for (const auto& [row, value] : columns[j]) analytic[row] += value;
    for (int i = 0; i < rows; ++i) {
      const double fd = (plus[i] - minus[i]) / (2.0 * h);
      const double abs_error = std::abs(analytic[i] - fd);
      const double rel_error = abs_error / std::max(1.0, std::abs(fd));
      entry.max_abs_error = std::max(entry.max_abs_error, abs_error);
      if (entry.row < 0 || rel_error > entry.max_rel_error) {
        entry.max_rel_error = rel_error;
        entry.row = i;
        entry.col = static_cast<int>(j);
        entry.analytic = analytic[i];
        entry.finite_difference = fd;
      }
    }
    for (const auto& [row, value] : columns[j]) analytic[row] = 0.0;
  }
  return entry;
}

// The symmetric matrix behind a lower/upper-triangle pattern, as a full pattern.
void Symmetrize(const SparsityPattern& pattern, const Eigen::VectorXd& values,
                SparsityPattern& full, Eigen::VectorXd& full_values) {
  full.clear();
  std::vector<double> v;
  for (size_t k = 0; k < pattern.size(); ++k) {
    const double value = values[static_cast<Eigen::Index>(k)];
    full.push_back(pattern[k]);
    v.push_back(value);
    if (pattern[k].row != pattern[k].col) {
      full.push_back({pattern[k].col, pattern[k].row});
      v.push_back(value);
    }
  }
  full_values = Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// Jᵀλ from a sparse Jacobian.
void TransposeTimes(const SparsityPattern& pattern, const Eigen::VectorXd& values,
                    const Eigen::VectorXd& lambda, Eigen::VectorXd& out) {
  out.setZero();
  for (size_t k = 0; k < pattern.size(); ++k) {
    out[pattern[k].col] += values[static_cast<Eigen::Index>(k)] * lambda[pattern[k].row];
  }
}

Eigen::VectorXd TestMultipliers(int size) {
  Eigen::VectorXd lambda(size);
  for (int i = 0; i < size; ++i) lambda[i] = std::sin(1.0 + 2.3 * i);
  return lambda;
}

}  // namespace

DerivativeChecker::DerivativeChecker(double step) : step_(step) {
  if (!(step > 0.0)) {
    throw std::invalid_argument("DerivativeChecker: step " + std::to_string(step) +
                                " is not positive");
  }
}

DerivativeCheckEntry DerivativeChecker::CheckJacobian(const ConstraintSet& set,
                                                      const Eigen::VectorXd& x_local) const {
  const SparsityPattern pattern = set.JacobianPattern();
  Eigen::VectorXd values(static_cast<Eigen::Index>(pattern.size()));
  set.EvaluateJacobian(x_local, values);
  return Compare(
      set.name(), "jacobian", set.size(), x_local,
      [&](const Eigen::VectorXd& x, Eigen::VectorXd& g) { set.Evaluate(x, g); }, pattern, values,
      step_);
}

DerivativeCheckEntry DerivativeChecker::CheckHessian(const ConstraintSet& set,
                                                     const Eigen::VectorXd& x_local) const {
  const SparsityPattern jacobian_pattern = set.JacobianPattern();
  const SparsityPattern pattern = set.HessianPattern();
  const Eigen::VectorXd lambda = TestMultipliers(set.size());
  Eigen::VectorXd values(static_cast<Eigen::Index>(pattern.size()));
  set.EvaluateHessian(x_local, lambda, values);
  SparsityPattern full;
  Eigen::VectorXd full_values;
  Symmetrize(pattern, values, full, full_values);
  Eigen::VectorXd jacobian(static_cast<Eigen::Index>(jacobian_pattern.size()));
  return Compare(
      set.name(), "hessian", static_cast<int>(x_local.size()), x_local,
      [&](const Eigen::VectorXd& x, Eigen::VectorXd& gradient) {
        set.EvaluateJacobian(x, jacobian);
        TransposeTimes(jacobian_pattern, jacobian, lambda, gradient);
      },
      full, full_values, step_);
}

DerivativeCheckEntry DerivativeChecker::CheckGradient(const CostTerm& term,
                                                      const Eigen::VectorXd& x_local) const {
  const Eigen::Index n = x_local.size();
  Eigen::VectorXd gradient(n);
  term.EvaluateGradient(x_local, gradient);
  SparsityPattern pattern;
  for (int j = 0; j < n; ++j) pattern.push_back({0, j});
  return Compare(
      term.name(), "gradient", 1, x_local,
      [&](const Eigen::VectorXd& x, Eigen::VectorXd& f) { f[0] = term.Evaluate(x); }, pattern,
      gradient, step_);
}

DerivativeCheckEntry DerivativeChecker::CheckHessian(const CostTerm& term,
                                                     const Eigen::VectorXd& x_local) const {
  const SparsityPattern pattern = term.HessianPattern();
  Eigen::VectorXd values(static_cast<Eigen::Index>(pattern.size()));
  term.EvaluateHessian(x_local, 1.0, values);
  SparsityPattern full;
  Eigen::VectorXd full_values;
  Symmetrize(pattern, values, full, full_values);
  return Compare(
      term.name(), "hessian", static_cast<int>(x_local.size()), x_local,
      [&](const Eigen::VectorXd& x, Eigen::VectorXd& gradient) {
        term.EvaluateGradient(x, gradient);
      },
      full, full_values, step_);
}

DerivativeCheckReport DerivativeChecker::Check(Program& program, const Eigen::VectorXd& x) const {
  program.Build();
  if (x.size() != program.num_variables()) {
    throw std::invalid_argument("DerivativeChecker: x has size " + std::to_string(x.size()) +
                                ", the program has " + std::to_string(program.num_variables()) +
                                " variables");
  }
  DerivativeCheckReport report;
  for (const auto& set : program.constraint_sets()) {
    const Eigen::VectorXd local = program.LocalValues(*set, x);
    report.entries.push_back(CheckJacobian(*set, local));
    if (set->HasHessian()) report.entries.push_back(CheckHessian(*set, local));
  }
  for (const auto& term : program.cost_terms()) {
    const Eigen::VectorXd local = program.LocalValues(*term, x);
    report.entries.push_back(CheckGradient(*term, local));
    if (term->HasHessian()) report.entries.push_back(CheckHessian(*term, local));
  }

  // The assembled NLP, which also checks the index bookkeeping of the Program.
  const int n = program.num_variables();
  const int m = program.num_constraints();
  Eigen::VectorXd jacobian(static_cast<Eigen::Index>(program.jacobian_pattern().size()));
  program.EvaluateJacobian(x, jacobian);
  report.entries.push_back(Compare(
      "program", "jacobian", m, x,
      [&](const Eigen::VectorXd& xx, Eigen::VectorXd& g) { program.EvaluateConstraints(xx, g); },
      program.jacobian_pattern(), jacobian, step_));
  Eigen::VectorXd gradient(n);
  program.EvaluateCostGradient(x, gradient);
  SparsityPattern dense_row;
  for (int j = 0; j < n; ++j) dense_row.push_back({0, j});
  report.entries.push_back(Compare(
      "program", "gradient", 1, x,
      [&](const Eigen::VectorXd& xx, Eigen::VectorXd& f) { f[0] = program.EvaluateCost(xx); },
      dense_row, gradient, step_));
  if (program.HasExactHessian()) {
    const Eigen::VectorXd lambda = TestMultipliers(m);
    const double obj_factor = 0.7;
    Eigen::VectorXd values(static_cast<Eigen::Index>(program.hessian_pattern().size()));
    program.EvaluateHessian(x, obj_factor, lambda, values);
    SparsityPattern full;
    Eigen::VectorXd full_values;
    Symmetrize(program.hessian_pattern(), values, full, full_values);
    Eigen::VectorXd jac(jacobian.size()), grad(n);
    report.entries.push_back(Compare(
        "program", "hessian", n, x,
        [&](const Eigen::VectorXd& xx, Eigen::VectorXd& out) {
          program.EvaluateJacobian(xx, jac);
          program.EvaluateCostGradient(xx, grad);
          TransposeTimes(program.jacobian_pattern(), jac, lambda, out);
          out += obj_factor * grad;
        },
        full, full_values, step_));
  }
  return report;
}

}  // namespace caper::opt
