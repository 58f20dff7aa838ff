#include "optimization/full_body/full_body_dynamics_constraint.h"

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

ContactGeneralizedForce MakeContact(std::shared_ptr<const FullBodyKnotData> data,
                                    const std::vector<FullBodyDynamicsConstraint::Knot>& knots) {
  ContactGeneralizedForce f;
  f.data = std::move(data);
  for (const auto& k : knots) {
    for (const int frame : k.foot_frames) {
      f.knots.push_back(k.interval);
      f.foot_frames.push_back(frame);
    }
  }
  return f;
}

}  // namespace

FullBodyDynamicsConstraint::FullBodyDynamicsConstraint(std::string name,
                                                       std::vector<std::string> variable_sets,
                                                       std::shared_ptr<const FullBodyKnotData> data,
                                                       std::vector<Knot> knots,
                                                       JacobianMethod method)
    : ConstraintSet(std::move(name), 18 * static_cast<int>(knots.size()), std::move(variable_sets)),
      knots_(std::move(knots)),
      method_(method),
      rnea_(MakeRnea(data, knots_)),
      contact_(MakeContact(data, knots_)),
      analytic_(data) {
  int entry = 0;
  for (const Knot& k : knots_) {
    contact_entry_.push_back(entry);
    entry += static_cast<int>(k.foot_frames.size());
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
    g.segment<18>(18 * j) = out_;
  }
}

SparsityPattern FullBodyDynamicsConstraint::JacobianPattern() const {
  SparsityPattern pattern;
  for (int j = 0; j < static_cast<int>(knots_.size()); ++j) {
    const Knot& k = knots_[j];
    const int row = 18 * j;
    for (int r = 0; r < 18; ++r) {
      for (int c = 0; c < 18; ++c) pattern.push_back({row + r, k.q + c});
      for (int c = 0; c < 18; ++c) pattern.push_back({row + r, k.v + c});
      for (int c = 0; c < 18; ++c) pattern.push_back({row + r, k.v_next + c});
    }
    for (int i = 0; i < 12; ++i) pattern.push_back({row + 6 + i, k.tau + i});
    for (const int f : k.forces) {
      for (int r = 0; r < 18; ++r) {
        for (int c = 0; c < 3; ++c) pattern.push_back({row + r, f + c});
      }
    }
  }
  return pattern;
}

void FullBodyDynamicsConstraint::EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                                                  Eigen::Ref<Eigen::VectorXd> values) const {
  if (method_ == JacobianMethod::kAnalytic) {
    AnalyticJacobian(x_local, values);
    return;
  }
  Eigen::Index v = 0;
  for (int j = 0; j < static_cast<int>(knots_.size()); ++j) {
    const Knot& knot = knots_[j];
    GatherRnea(x_local, knot);
    rnea_.ValueAndJacobian(j, rnea_in_, out_, *rnea_jac_);
    const Eigen::Index start = v;
    for (int r = 0; r < 18; ++r) {
      for (int c = 0; c < 54; ++c) values[v++] = (*rnea_jac_)(r, c);
    }
    for (int i = 0; i < 12; ++i) values[v++] = -1.0;
    for (int s = 0; s < static_cast<int>(knot.forces.size()); ++s) {
      GatherContact(x_local, knot, s);
      contact_.ValueAndJacobian(contact_entry_[j] + s, contact_in_, contact_out_, *contact_jac_);
      for (int r = 0; r < 18; ++r) {
        for (int c = 0; c < 18; ++c) values[start + 54 * r + c] -= (*contact_jac_)(r, c);
        for (int c = 0; c < 3; ++c) values[v++] = -(*contact_jac_)(r, 18 + c);
      }
    }
  }
}

// The same layout as the AutoDiff path above, from AnalyticDynamicsJacobian.
void FullBodyDynamicsConstraint::AnalyticJacobian(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                                                  Eigen::Ref<Eigen::VectorXd> values) const {
  Eigen::Index v = 0;
  for (int j = 0; j < static_cast<int>(knots_.size()); ++j) {
    const Knot& knot = knots_[j];
    GatherRnea(x_local, knot);
    analytic_.Rnea(knot.interval, rnea_in_, out_, *rnea_jac_);
    const Eigen::Index start = v;
    for (int r = 0; r < 18; ++r) {
      for (int c = 0; c < 54; ++c) values[v++] = (*rnea_jac_)(r, c);
    }
    for (int i = 0; i < 12; ++i) values[v++] = -1.0;
    for (int s = 0; s < static_cast<int>(knot.forces.size()); ++s) {
      analytic_.Contact(knot.foot_frames[s], x_local.segment<3>(knot.forces[s]), contact_out_,
                        *contact_jac_);
      for (int r = 0; r < 18; ++r) {
        for (int c = 0; c < 18; ++c) values[start + 54 * r + c] -= (*contact_jac_)(r, c);
        for (int c = 0; c < 3; ++c) values[v++] = -(*contact_jac_)(r, 18 + c);
      }
    }
  }
}

}  // namespace caper::opt
