#include "optimization/full_body/full_body_dynamics_constraint.h"

#include <stdexcept>
#include <utility>

namespace caper::opt {
namespace {

InverseDynamicsResidual MakeRnea(std::shared_ptr<const FullBodyKnotData> data,
                                 const std::vector<FullBodyDynamicsConstraint::Knot>& knots) {
  InverseDynamicsResidual f;
  f.data = std::move(data);
  for (const auto& k : knots) f.knots.push_back(k.interval);
  return f;
}

}  // namespace

FullBodyDynamicsConstraint::FullBodyDynamicsConstraint(std::string name,
                                                       std::vector<std::string> variable_sets,
                                                       std::shared_ptr<const FullBodyKnotData> data,
                                                       std::vector<Knot> knots,
                                                       JacobianMethod method, bool exact_hessian,
                                                       Rows rows)
    : ConstraintSet(std::move(name),
                    (rows == Rows::kAll ? 18 : 12) * static_cast<int>(knots.size()),
                    std::move(variable_sets)),
      knots_(std::move(knots)),
      method_(method),
      first_row_(rows == Rows::kAll ? 0 : 6),
      rows_(18 - first_row_),
      rnea_(MakeRnea(data, knots_)),
      contact_(PerStanceFoot<ContactGeneralizedForce>(data, knots_)),
      analytic_(data),
      exact_hessian_(exact_hessian),
      hessian_(exact_hessian ? std::make_unique<AnalyticDynamicsHessian>(data) : nullptr) {
  int entry = 0;
  for (const Knot& k : knots_) {
    contact_entry_.push_back(entry);
    entry += static_cast<int>(k.foot_frames.size());
    if (exact_hessian && static_cast<int>(k.forces.size()) > AnalyticDynamicsHessian::kMaxFeet) {
      throw std::invalid_argument("constraint set '" + this->name() +
                                  "': the exact Hessian takes at most 4 stance feet per interval");
    }
  }
}

void FullBodyDynamicsConstraint::GatherRnea(const Eigen::Ref<const Eigen::VectorXd>& x,
                                            const Knot& knot) const {
  rnea_in_.segment<18>(0) = x.segment<18>(knot.q);
  rnea_in_.segment<18>(18) = x.segment<18>(knot.v);
  rnea_in_.segment<18>(36) = x.segment<18>(knot.v_next);
}

void FullBodyDynamicsConstraint::GatherContact(const Eigen::Ref<const Eigen::VectorXd>& x,
                                               const Knot& knot, int s) const {
  contact_in_.segment<18>(0) = x.segment<18>(knot.q);
  contact_in_.segment<3>(18) = x.segment<3>(knot.forces[s]);
}

void FullBodyDynamicsConstraint::Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                                          Eigen::Ref<Eigen::VectorXd> g) const {
  for (int j = 0; j < static_cast<int>(knots_.size()); ++j) {
    const Knot& knot = knots_[j];
    GatherRnea(x_local, knot);
    rnea_.Value(j, rnea_in_, out_);
    out_.tail<12>() -= x_local.segment<12>(knot.tau);
    for (int s = 0; s < static_cast<int>(knot.forces.size()); ++s) {
      GatherContact(x_local, knot, s);
      contact_.Value(contact_entry_[j] + s, contact_in_, contact_out_);
      out_ -= contact_out_;
    }
    g.segment(rows_ * j, rows_) = out_.tail(rows_);
  }
}

SparsityPattern FullBodyDynamicsConstraint::JacobianPattern() const {
  SparsityPattern pattern;
  for (int j = 0; j < static_cast<int>(knots_.size()); ++j) {
    const Knot& k = knots_[j];
    const int row = rows_ * j - first_row_;  // + r for RNEA row r
    for (int r = first_row_; r < 18; ++r) {
      for (int c = 0; c < 18; ++c) pattern.push_back({row + r, k.q + c});
      for (int c = 0; c < 18; ++c) pattern.push_back({row + r, k.v + c});
      for (int c = 0; c < 18; ++c) pattern.push_back({row + r, k.v_next + c});
    }
    for (int i = 0; i < 12; ++i) pattern.push_back({row + 6 + i, k.tau + i});
    for (const int f : k.forces) {
      for (int r = first_row_; r < 18; ++r) {
        for (int c = 0; c < 3; ++c) pattern.push_back({row + r, f + c});
      }
    }
  }
  return pattern;
}

void FullBodyDynamicsConstraint::EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                                                  Eigen::Ref<Eigen::VectorXd> values) const {
  Eigen::Index v = 0;
  for (int j = 0; j < static_cast<int>(knots_.size()); ++j) {
    WriteJacobian(knots_[j], j, method_ == JacobianMethod::kAnalytic, x_local, v, values);
  }
}

// One interval's values in JacobianPattern() order, from AnalyticDynamicsJacobian or AutoDiff.
void FullBodyDynamicsConstraint::WriteJacobian(const Knot& knot, int j, bool analytic,
                                               const Eigen::Ref<const Eigen::VectorXd>& x,
                                               Eigen::Index& v,
                                               Eigen::Ref<Eigen::VectorXd> values) const {
  GatherRnea(x, knot);
  if (analytic) {
    analytic_.Rnea(knot.interval, rnea_in_, out_, *rnea_jac_);
  } else {
    rnea_.ValueAndJacobian(j, rnea_in_, out_, *rnea_jac_);
  }
  const Eigen::Index start = v;
  for (int r = first_row_; r < 18; ++r) {
    for (int c = 0; c < 54; ++c) values[v++] = (*rnea_jac_)(r, c);
  }
  for (int i = 0; i < 12; ++i) values[v++] = -1.0;
  for (int s = 0; s < static_cast<int>(knot.forces.size()); ++s) {
    if (analytic) {
      analytic_.Contact(knot.foot_frames[s], x.segment<3>(knot.forces[s]), contact_out_,
                        *contact_jac_);
    } else {
      GatherContact(x, knot, s);
      contact_.ValueAndJacobian(contact_entry_[j] + s, contact_in_, contact_out_, *contact_jac_);
    }
    for (int r = first_row_; r < 18; ++r) {
      for (int c = 0; c < 18; ++c)
        values[start + 54 * (r - first_row_) + c] -= (*contact_jac_)(r, c);
      for (int c = 0; c < 3; ++c) values[v++] = -(*contact_jac_)(r, 18 + c);
    }
  }
}

namespace {

constexpr int kU = AnalyticDynamicsHessian::kDirections;
constexpr int kKnotU = AnalyticDynamicsHessian::kKnotDirections;  // u's entries of knot k
// (v_{k+1}'s base entry c, ω_{k+1} entry e) pairs, each unordered pair once: ν with every ω,
// ω with ω at or below it.
constexpr int kTurnPairs = 3 * 3 + 6;

// The global index of Hessian direction d (u = [δ_k; q_j,k; v_k]) of a knot.
int DirectionIndex(const FullBodyDynamicsConstraint::Knot& k, int d) {
  return d < 3 + kFbJoints ? k.q + 3 + d : k.v + (d - 3 - kFbJoints);
}

}  // namespace

// Per knot, in AnalyticDynamicsHessian's local order: (u_c, u_d) for d <= c over knot k's u,
// (ν_{k+1}, ω_{k+1}) and (ω_{k+1}, ω_{k+1}) (the Exp(ω dt) ν of knot_step.h), (v_{k+1,c}, u_d) and
// (F_s,c, u_d) for d over [δ; q_j] (their pairs with v_k are zero), the joint speeds of v_{k+1}
// with themselves.
SparsityPattern FullBodyDynamicsConstraint::HessianPattern() const {
  if (!exact_hessian_) return {};
  constexpr int kConfiguration = 3 + kFbJoints;
  SparsityPattern pattern;
  for (const Knot& k : knots_) {
    for (int c = 0; c < kKnotU; ++c) {
      for (int d = 0; d <= c; ++d) pattern.push_back({DirectionIndex(k, c), DirectionIndex(k, d)});
    }
    for (int c = 0; c < 6; ++c) {
      for (int e = 0; e < 3 && (c < 3 || e <= c - 3); ++e) {
        pattern.push_back({k.v_next + c, k.v_next + 3 + e});
      }
    }
    for (int c = 0; c < kFbVelocitySize; ++c) {
      for (int d = 0; d < kConfiguration; ++d) {
        pattern.push_back({k.v_next + c, DirectionIndex(k, d)});
      }
    }
    for (int i = 0; i < kFbJoints; ++i) pattern.push_back({k.v_next + 6 + i, k.v_next + 6 + i});
    for (const int f : k.forces) {
      for (int c = 0; c < 3; ++c) {
        for (int d = 0; d < kConfiguration; ++d) pattern.push_back({f + c, DirectionIndex(k, d)});
      }
    }
  }
  return pattern;
}

void FullBodyDynamicsConstraint::EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                                                 const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                                 Eigen::Ref<Eigen::VectorXd> values) const {
  if (!exact_hessian_) ConstraintSet::EvaluateHessian(x_local, lambda, values);
  constexpr int kConfiguration = 3 + kFbJoints;
  Eigen::Index v = 0;
  for (int j = 0; j < static_cast<int>(knots_.size()); ++j) {
    const Knot& knot = knots_[j];
    const int num_feet = static_cast<int>(knot.forces.size());
    const int count = kKnotU * (kKnotU + 1) / 2 + kTurnPairs + kFbVelocitySize * kConfiguration +
                      kFbJoints + 3 * kConfiguration * num_feet;
    AnalyticDynamicsHessian::Multipliers l = AnalyticDynamicsHessian::Multipliers::Zero();
    l.tail(rows_) = lambda.segment(rows_ * j, rows_);  // the rows this set keeps
    if (l.isZero(0.0)) {
      values.segment(v, count).setZero();
      v += count;
      continue;
    }
    GatherRnea(x_local, knot);
    hessian_->Rnea(knot.interval, rnea_in_, l);
    for (int s = 0; s < num_feet; ++s) {
      hessian_->AddContact(s, knot.foot_frames[s], x_local.segment<3>(knot.forces[s]), l);
    }
    const AnalyticDynamicsHessian::Rows& rows = hessian_->rows();
    for (int c = 0; c < kKnotU; ++c) {
      for (int d = 0; d <= c; ++d) values[v++] = rows(c, d);
    }
    for (int c = 0; c < 6; ++c) {
      for (int e = 0; e < 3 && (c < 3 || e <= c - 3); ++e) values[v++] = rows(kU + c, kKnotU + e);
    }
    for (int c = 0; c < kFbVelocitySize; ++c) {
      for (int d = 0; d < kConfiguration; ++d) values[v++] = rows(kU + c, d);
    }
    for (int i = 0; i < kFbJoints; ++i) values[v++] = hessian_->friction_diagonal()[i];
    for (int s = 0; s < num_feet; ++s) {
      for (int c = 0; c < 3; ++c) {
        for (int d = 0; d < kConfiguration; ++d) {
          values[v++] = rows(kU + kFbVelocitySize + 3 * s + c, d);
        }
      }
    }
  }
}

}  // namespace caper::opt
