#include "optimization/qp/dense_qp_solver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "optimization/nlp/infinity.h"

namespace caper::opt {

const char* ToString(QpStatus status) {
  switch (status) {
    case QpStatus::kOptimal:
      return "optimal";
    case QpStatus::kInfeasible:
      return "infeasible";
    case QpStatus::kMaxIterations:
      return "max iterations";
    case QpStatus::kNonConvex:
      return "non-convex";
  }
  return "unknown";
}

DenseQpSolver::DenseQpSolver(int max_variables, int max_equalities, int max_inequalities)
    : DenseQpSolver(max_variables, max_equalities, max_inequalities, Options{}) {}

DenseQpSolver::DenseQpSolver(int max_variables, int max_equalities, int max_inequalities,
                             Options options)
    : max_n_(max_variables), max_eq_(max_equalities), max_in_(max_inequalities), options_(options) {
  if (max_variables < 0 || max_equalities < 0 || max_inequalities < 0) {
    throw std::invalid_argument(
        "DenseQpSolver: negative maximum size (" + std::to_string(max_variables) + ", " +
        std::to_string(max_equalities) + ", " + std::to_string(max_inequalities) + ")");
  }
  const int n = max_n_;
  const int total = max_eq_ + max_in_ + 2 * n;
  J_.setZero(n, n);
  R_.setZero(n, n);
  L_.setZero(n, n);
  x_.setZero(n);
  d_.setZero(n);
  z_.setZero(n);
  r_.setZero(n);
  u_.setZero(n);
  work_.setZero(n);
  row_norm_.setZero(max_in_);
  active_.assign(static_cast<size_t>(n), -1);
  is_active_.assign(static_cast<size_t>(total), 0);
  skipped_equalities_.assign(static_cast<size_t>(max_eq_), -1);
  warm_active_.assign(static_cast<size_t>(n), -1);
}

DenseQpSolver::Kind DenseQpSolver::KindOf(int id) const {
  if (id < me_) return Kind::kEquality;
  if (id < me_ + mi_) return Kind::kRow;
  if (id < me_ + mi_ + n_) return Kind::kLower;
  return Kind::kUpper;
}

int DenseQpSolver::IndexOf(int id) const {
  switch (KindOf(id)) {
    case Kind::kEquality:
      return id;
    case Kind::kRow:
      return id - me_;
    case Kind::kLower:
      return id - me_ - mi_;
    case Kind::kUpper:
      return id - me_ - mi_ - n_;
  }
  return -1;
}

bool DenseQpSolver::IsFinite(const DenseQp& qp, int id) const {
  switch (KindOf(id)) {
    case Kind::kLower:
      return qp.lower.size() > 0 && std::isfinite(qp.lower[IndexOf(id)]);
    case Kind::kUpper:
      return qp.upper.size() > 0 && std::isfinite(qp.upper[IndexOf(id)]);
    default:
      return true;
  }
}

// b of the constraint nᵀx >= b.
double DenseQpSolver::Rhs(const DenseQp& qp, int id) const {
  const int i = IndexOf(id);
  switch (KindOf(id)) {
    case Kind::kEquality:
      return qp.equality_rhs[i];
    case Kind::kRow:
      return -qp.inequality_rhs[i];
    case Kind::kLower:
      return qp.lower[i];
    case Kind::kUpper:
      return -qp.upper[i];
  }
  return 0.0;
}

// nᵀx - b.
double DenseQpSolver::Slack(const DenseQp& qp, int id) const {
  const int i = IndexOf(id);
  switch (KindOf(id)) {
    case Kind::kEquality: {
      double s = -qp.equality_rhs[i];
      for (int j = 0; j < n_; ++j) s += qp.equality_matrix(i, j) * x_[j];
      return s;
    }
    case Kind::kRow: {
      double s = qp.inequality_rhs[i];
      for (int j = 0; j < n_; ++j) s -= qp.inequality_matrix(i, j) * x_[j];
      return s;
    }
    case Kind::kLower:
      return x_[i] - qp.lower[i];
    case Kind::kUpper:
      return qp.upper[i] - x_[i];
  }
  return 0.0;
}

// d = Jᵀn.
void DenseQpSolver::ComputeD(const DenseQp& qp, int id) {
  const int i = IndexOf(id);
  switch (KindOf(id)) {
    case Kind::kEquality:
    case Kind::kRow: {
      const bool equality = KindOf(id) == Kind::kEquality;
      const Eigen::MatrixXd& a = equality ? qp.equality_matrix : qp.inequality_matrix;
      const double sign = equality ? 1.0 : -1.0;
      for (int k = 0; k < n_; ++k) work_[k] = sign * a(i, k);
      for (int j = 0; j < n_; ++j) {
        double s = 0.0;
        for (int k = 0; k < n_; ++k) s += J_(k, j) * work_[k];
        d_[j] = s;
      }
      return;
    }
    case Kind::kLower:
      for (int j = 0; j < n_; ++j) d_[j] = J_(i, j);
      return;
    case Kind::kUpper:
      for (int j = 0; j < n_; ++j) d_[j] = -J_(i, j);
      return;
  }
}

bool DenseQpSolver::IsDependent() const {
  double total = 0.0, outside = 0.0;
  for (int j = 0; j < n_; ++j) {
    total += d_[j] * d_[j];
    if (j >= q_) outside += d_[j] * d_[j];
  }
  const double tol = options_.dependence_tolerance;
  return outside <= tol * tol * total;
}

// H + ρI = LLᵀ, then J = L⁻ᵀ (upper triangular) and q = 0.
bool DenseQpSolver::Factorize(const DenseQp& qp) {
  const int n = n_;
  for (int j = 0; j < n; ++j) {
    double diag = qp.hessian(j, j) + options_.regularization;
    for (int k = 0; k < j; ++k) diag -= L_(j, k) * L_(j, k);
    if (!(diag > 0.0)) return false;
    const double ljj = std::sqrt(diag);
    L_(j, j) = ljj;
    for (int i = j + 1; i < n; ++i) {
      double s = qp.hessian(i, j);
      for (int k = 0; k < j; ++k) s -= L_(i, k) * L_(j, k);
      L_(i, j) = s / ljj;
    }
  }
  // Solve Lᵀ J = I column by column (back substitution; J(i, c) = 0 for i > c).
  for (int c = 0; c < n; ++c) {
    for (int i = n - 1; i >= 0; --i) {
      if (i > c) {
        J_(i, c) = 0.0;
        continue;
      }
      double s = i == c ? 1.0 : 0.0;
      for (int k = i + 1; k <= c; ++k) s -= L_(k, i) * J_(k, c);
      J_(i, c) = s / L_(i, i);
    }
  }
  q_ = 0;
  return true;
}

void DenseQpSolver::AddToFactorization(int id) {
  // Rotate d's tail into position q_, applying the same rotations to J's columns.
  for (int j = n_ - 1; j > q_; --j) {
    const double a = d_[j - 1], b = d_[j];
    if (b == 0.0) continue;
    const double h = std::hypot(a, b);
    const double c = a / h, s = b / h;
    d_[j - 1] = h;
    d_[j] = 0.0;
    for (int i = 0; i < n_; ++i) {
      const double left = J_(i, j - 1), right = J_(i, j);
      J_(i, j - 1) = c * left + s * right;
      J_(i, j) = -s * left + c * right;
    }
  }
  for (int i = 0; i <= q_; ++i) R_(i, q_) = d_[i];
  active_[q_] = id;
  is_active_[id] = 1;
  ++q_;
}

void DenseQpSolver::DropFromFactorization(int position) {
  is_active_[active_[position]] = 0;
  // Remove column `position` of R (shift the rest left) and of u.
  for (int col = position; col < q_ - 1; ++col) {
    for (int i = 0; i <= col + 1; ++i) R_(i, col) = R_(i, col + 1);
    active_[col] = active_[col + 1];
    u_[col] = u_[col + 1];
  }
  // R is now upper Hessenberg from `position` on: restore triangularity by rotating rows.
  for (int j = position; j < q_ - 1; ++j) {
    const double a = R_(j, j), b = R_(j + 1, j);
    if (b == 0.0) continue;
    const double h = std::hypot(a, b);
    const double c = a / h, s = b / h;
    R_(j, j) = h;
    R_(j + 1, j) = 0.0;
    for (int col = j + 1; col < q_ - 1; ++col) {
      const double top = R_(j, col), bottom = R_(j + 1, col);
      R_(j, col) = c * top + s * bottom;
      R_(j + 1, col) = -s * top + c * bottom;
    }
    for (int i = 0; i < n_; ++i) {
      const double left = J_(i, j), right = J_(i, j + 1);
      J_(i, j) = c * left + s * right;
      J_(i, j + 1) = -s * left + c * right;
    }
  }
  --q_;
  active_[q_] = -1;
}

// With N the active normals and b their right-hand sides:
//   u = R⁻¹(R⁻ᵀ b + J₁ᵀ g),  x = J₁ R⁻ᵀ b - J₂ J₂ᵀ g.
void DenseQpSolver::SolveActiveSetProblem(const DenseQp& qp) {
  const int q = q_;
  // r_ <- w = R⁻ᵀ b (forward substitution with Rᵀ).
  for (int i = 0; i < q; ++i) {
    double s = Rhs(qp, active_[i]);
    for (int k = 0; k < i; ++k) s -= R_(k, i) * r_[k];
    r_[i] = s / R_(i, i);
  }
  // work_ <- Jᵀ g.
  for (int j = 0; j < n_; ++j) {
    double s = 0.0;
    for (int k = 0; k < n_; ++k) s += J_(k, j) * qp.gradient[k];
    work_[j] = s;
  }
  // u = R⁻¹ (w + J₁ᵀ g) (back substitution).
  for (int i = q - 1; i >= 0; --i) {
    double s = r_[i] + work_[i];
    for (int k = i + 1; k < q; ++k) s -= R_(i, k) * u_[k];
    u_[i] = s / R_(i, i);
  }
  // x = J₁ w - J₂ (J₂ᵀ g).
  for (int i = 0; i < n_; ++i) {
    double s = 0.0;
    for (int k = 0; k < q; ++k) s += J_(i, k) * r_[k];
    for (int k = q; k < n_; ++k) s -= J_(i, k) * work_[k];
    x_[i] = s;
  }
}

void DenseQpSolver::Validate(const DenseQp& qp) const {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("DenseQpSolver: " + what);
  };
  const Eigen::Index n = qp.gradient.size();
  if (n > max_n_) {
    fail(std::to_string(n) + " variables exceed the maximum " + std::to_string(max_n_));
  }
  if (qp.hessian.rows() != n || qp.hessian.cols() != n) {
    fail("hessian is " + std::to_string(qp.hessian.rows()) + " x " +
         std::to_string(qp.hessian.cols()) + ", expected " + std::to_string(n) + " x " +
         std::to_string(n));
  }
  if (qp.equality_rhs.size() > max_eq_) {
    fail(std::to_string(qp.equality_rhs.size()) + " equalities exceed the maximum " +
         std::to_string(max_eq_));
  }
  if (qp.equality_matrix.rows() != qp.equality_rhs.size() ||
      (qp.equality_matrix.rows() > 0 && qp.equality_matrix.cols() != n)) {
    fail("equality_matrix is " + std::to_string(qp.equality_matrix.rows()) + " x " +
         std::to_string(qp.equality_matrix.cols()) + ", expected " +
         std::to_string(qp.equality_rhs.size()) + " x " + std::to_string(n));
  }
  if (qp.inequality_rhs.size() > max_in_) {
    fail(std::to_string(qp.inequality_rhs.size()) + " inequalities exceed the maximum " +
         std::to_string(max_in_));
  }
  if (qp.inequality_matrix.rows() != qp.inequality_rhs.size() ||
      (qp.inequality_matrix.rows() > 0 && qp.inequality_matrix.cols() != n)) {
    fail("inequality_matrix is " + std::to_string(qp.inequality_matrix.rows()) + " x " +
         std::to_string(qp.inequality_matrix.cols()) + ", expected " +
         std::to_string(qp.inequality_rhs.size()) + " x " + std::to_string(n));
  }
  if ((qp.lower.size() != 0 && qp.lower.size() != n) ||
      (qp.upper.size() != 0 && qp.upper.size() != n)) {
    fail("lower/upper have sizes " + std::to_string(qp.lower.size()) + "/" +
         std::to_string(qp.upper.size()) + ", expected 0 or " + std::to_string(n));
  }
  if (qp.lower.size() == n && qp.upper.size() == n) {
    for (Eigen::Index j = 0; j < n; ++j) {
      if (qp.lower[j] > qp.upper[j]) {
        fail("bounds of variable " + std::to_string(j) + " have lower " +
             std::to_string(qp.lower[j]) + " > upper " + std::to_string(qp.upper[j]));
      }
    }
  }
}

void DenseQpSolver::WriteSolution(const DenseQp& qp, QpStatus status, int iterations,
                                  DenseQpSolution& solution) {
  solution.status = status;
  solution.iterations = iterations;
  if (solution.x.size() != n_) solution.x.resize(n_);
  if (solution.equality_multipliers.size() != me_) solution.equality_multipliers.resize(me_);
  if (solution.inequality_multipliers.size() != mi_) solution.inequality_multipliers.resize(mi_);
  if (solution.bound_multipliers.size() != n_) solution.bound_multipliers.resize(n_);
  solution.x = x_.head(n_);
  solution.equality_multipliers.setZero();
  solution.inequality_multipliers.setZero();
  solution.bound_multipliers.setZero();
  solution.num_active = 0;
  for (int k = 0; k < q_; ++k) {
    const int id = active_[k];
    const int i = IndexOf(id);
    switch (KindOf(id)) {
      case Kind::kEquality:
        solution.equality_multipliers[i] = -u_[k];
        break;
      case Kind::kRow:
        solution.inequality_multipliers[i] = u_[k];
        ++solution.num_active;
        break;
      case Kind::kLower:
        solution.bound_multipliers[i] -= u_[k];
        ++solution.num_active;
        break;
      case Kind::kUpper:
        solution.bound_multipliers[i] += u_[k];
        ++solution.num_active;
        break;
    }
  }
  double objective = 0.0;
  for (int i = 0; i < n_; ++i) {
    double hx = 0.0;
    for (int j = 0; j < n_; ++j) hx += (i >= j ? qp.hessian(i, j) : qp.hessian(j, i)) * x_[j];
    objective += x_[i] * (0.5 * hx + qp.gradient[i]);
  }
  solution.objective = objective;
}

QpStatus DenseQpSolver::Solve(const DenseQp& qp, DenseQpSolution& solution) {
  Validate(qp);
  n_ = qp.num_variables();
  me_ = qp.num_equalities();
  mi_ = qp.num_inequalities();
  const int num_ids = me_ + mi_ + 2 * n_;
  std::fill(is_active_.begin(), is_active_.begin() + num_ids, 0);
  const bool warm = options_.warm_start && warm_count_ >= 0 && warm_n_ == n_ && warm_me_ == me_ &&
                    warm_mi_ == mi_;
  if (!warm) warm_count_ = -1;

  if (!Factorize(qp)) {
    x_.head(n_).setZero();
    q_ = 0;
    WriteSolution(qp, QpStatus::kNonConvex, 0, solution);
    warm_count_ = -1;
    return QpStatus::kNonConvex;
  }
  for (int i = 0; i < mi_; ++i) row_norm_[i] = std::max(qp.inequality_matrix.row(i).norm(), 1e-300);

  // Initial working set: the equalities, then the last optimal active set.
  num_skipped_ = 0;
  for (int id = 0; id < me_; ++id) {
    ComputeD(qp, id);
    if (IsDependent() || q_ == n_) {
      skipped_equalities_[num_skipped_++] = id;
    } else {
      AddToFactorization(id);
    }
  }
  if (warm) {
    for (int k = 0; k < warm_count_ && q_ < n_; ++k) {
      const int id = warm_active_[k];
      if (!IsFinite(qp, id)) continue;
      ComputeD(qp, id);
      if (!IsDependent()) AddToFactorization(id);
    }
  }
  SolveActiveSetProblem(qp);
  if (warm) {
    // Keep dual feasibility: drop warm constraints with negative multipliers, worst first.
    for (;;) {
      int worst = -1;
      double most_negative = 0.0;
      for (int k = 0; k < q_; ++k) {
        if (active_[k] >= me_ && u_[k] < most_negative) {
          most_negative = u_[k];
          worst = k;
        }
      }
      if (worst < 0) break;
      DropFromFactorization(worst);
      SolveActiveSetProblem(qp);
    }
  }
  for (int k = 0; k < num_skipped_; ++k) {
    const int id = skipped_equalities_[k];
    const double norm = std::max(qp.equality_matrix.row(id).norm(), 1e-300);
    if (std::abs(Slack(qp, id)) / norm > options_.feasibility_tolerance) {
      WriteSolution(qp, QpStatus::kInfeasible, 0, solution);
      warm_count_ = -1;
      return QpStatus::kInfeasible;
    }
  }

  int iterations = 0;
  QpStatus status = QpStatus::kOptimal;
  for (;;) {
    // Step 1: the most violated inactive inequality (slack scaled by its row norm).
    int p = -1;
    double worst = -options_.feasibility_tolerance;
    for (int id = me_; id < num_ids; ++id) {
      if (is_active_[id] || !IsFinite(qp, id)) continue;
      double s = Slack(qp, id);
      if (KindOf(id) == Kind::kRow) s /= row_norm_[id - me_];
      if (s < worst) {
        worst = s;
        p = id;
      }
    }
    if (p < 0) break;

    // Step 2: move towards satisfying p, dropping constraints as their multipliers hit zero.
    double u_p = 0.0;
    bool added = false;
    while (!added) {
      if (iterations >= options_.max_iterations) {
        status = QpStatus::kMaxIterations;
        break;
      }
      ++iterations;
      ComputeD(qp, p);
      // z = J₂ d₂ (primal direction), r = R⁻¹ d₁ (dual direction).
      for (int i = 0; i < n_; ++i) {
        double s = 0.0;
        for (int k = q_; k < n_; ++k) s += J_(i, k) * d_[k];
        z_[i] = s;
      }
      for (int i = q_ - 1; i >= 0; --i) {
        double s = d_[i];
        for (int k = i + 1; k < q_; ++k) s -= R_(i, k) * r_[k];
        r_[i] = s / R_(i, i);
      }
      // Partial step: the first active inequality whose multiplier reaches zero.
      double t1 = kInf;
      int drop = -1;
      for (int k = 0; k < q_; ++k) {
        if (active_[k] < me_ || r_[k] <= 0.0) continue;
        const double ratio = u_[k] / r_[k];
        if (ratio < t1) {
          t1 = ratio;
          drop = k;
        }
      }
      // Full step: the step that makes p active.
      double t2 = kInf;
      if (!IsDependent()) {
        double zn = 0.0;
        for (int k = q_; k < n_; ++k) zn += d_[k] * d_[k];  // zᵀn = ‖d₂‖²
        t2 = std::max(0.0, -Slack(qp, p) / zn);
      }
      const double t = std::min(t1, t2);
      if (t == kInf) {
        status = QpStatus::kInfeasible;
        break;
      }
      for (int k = 0; k < q_; ++k) u_[k] -= t * r_[k];
      u_p += t;
      if (t2 == kInf) {
        DropFromFactorization(drop);
        continue;
      }
      for (int i = 0; i < n_; ++i) x_[i] += t * z_[i];
      if (t2 <= t1) {
        AddToFactorization(p);
        u_[q_ - 1] = u_p;
        added = true;
      } else {
        DropFromFactorization(drop);
      }
    }
    if (status != QpStatus::kOptimal) break;
  }

  WriteSolution(qp, status, iterations, solution);
  if (status == QpStatus::kOptimal) {
    warm_n_ = n_;
    warm_me_ = me_;
    warm_mi_ = mi_;
    warm_count_ = 0;
    for (int k = 0; k < q_; ++k) {
      if (active_[k] >= me_) warm_active_[warm_count_++] = active_[k];
    }
  } else {
    warm_count_ = -1;
  }
  return status;
}

}  // namespace caper::opt
