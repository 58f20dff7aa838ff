#include "optimization/full_body/centroidal_momentum_constraint.h"

#include <utility>

namespace caper::opt {

namespace {

// Consecutive intervals share a knot: the second starts where the first ends, so its h (and
// ∂h) are the first's end values.
bool SharesKnot(const CentroidalMomentumConstraint::Knot& previous,
                const CentroidalMomentumConstraint::Knot& knot) {
  return previous.q_next == knot.q && previous.v_next == knot.v;
}

}  // namespace

CentroidalMomentumConstraint::CentroidalMomentumConstraint(
    std::string name, std::vector<std::string> variable_sets,
    std::shared_ptr<const FullBodyKnotData> data, std::vector<Knot> knots)
    : ConstraintSet(std::move(name), 6 * static_cast<int>(knots.size()), std::move(variable_sets)),
      data_(data),
      knots_(std::move(knots)),
      momentum_(KnotMomentum{data, &velocity_}),
      wrench_(PerStanceFoot<ContactWrench>(data, knots_)),
      work_(*data->model) {
  int entry = 0;
  for (const Knot& k : knots_) {
    wrench_entry_.push_back(entry);
    entry += static_cast<int>(k.foot_frames.size());
  }
}

void CentroidalMomentumConstraint::KnotTerms(const Eigen::Ref<const Eigen::VectorXd>& x, int k,
                                             int q, int v, Vector6& h, Jacobian6* jx,
                                             Jacobian6* jv) const {
  velocity_ = x.segment<18>(v);
  x_in_ = x.segment<18>(q);
  if (jx == nullptr) {
    momentum_.Value(k, x_in_, h);
    return;
  }
  momentum_.ValueAndJacobian(k, x_in_, h, *jx);
  *jv = multibody::CentroidalMomentumMatrix(*data_->model, work_,
                                            data_->Configuration<double>(k, x_in_));
}

void CentroidalMomentumConstraint::GatherWrench(const Eigen::Ref<const Eigen::VectorXd>& x,
                                                const Knot& knot, int s) const {
  wrench_in_.segment<18>(0) = x.segment<18>(knot.q);
  wrench_in_.segment<3>(18) = x.segment<3>(knot.forces[s]);
}

void CentroidalMomentumConstraint::Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                                            Eigen::Ref<Eigen::VectorXd> g) const {
  const Eigen::Vector3d weight = data_->model->TotalMass() * data_->model->gravity;
  for (int j = 0; j < static_cast<int>(knots_.size()); ++j) {
    const Knot& knot = knots_[j];
    if (j > 0 && SharesKnot(knots_[j - 1], knot)) {
      h0_ = h1_;
    } else {
      KnotTerms(x_local, knot.interval, knot.q, knot.v, h0_, nullptr, nullptr);
    }
    KnotTerms(x_local, knot.interval + 1, knot.q_next, knot.v_next, h1_, nullptr, nullptr);
    out_ = (h1_ - h0_) / data_->Dt(knot.interval);
    out_.head<3>() -= weight;
    for (int s = 0; s < static_cast<int>(knot.forces.size()); ++s) {
      GatherWrench(x_local, knot, s);
      wrench_.Value(wrench_entry_[j] + s, wrench_in_, wrench_out_);
      out_ -= wrench_out_;
    }
    g.segment<6>(6 * j) = out_;
  }
}

SparsityPattern CentroidalMomentumConstraint::JacobianPattern() const {
  SparsityPattern pattern;
  for (int j = 0; j < static_cast<int>(knots_.size()); ++j) {
    const Knot& k = knots_[j];
    const int row = 6 * j;
    for (int r = 0; r < 6; ++r) {
      for (const int first : {k.q, k.v, k.q_next, k.v_next}) {
        for (int c = 0; c < 18; ++c) pattern.push_back({row + r, first + c});
      }
    }
    for (const int f : k.forces) {
      for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < 3; ++c) pattern.push_back({row + r, f + c});
      }
    }
  }
  return pattern;
}

void CentroidalMomentumConstraint::EvaluateJacobian(
    const Eigen::Ref<const Eigen::VectorXd>& x_local, Eigen::Ref<Eigen::VectorXd> values) const {
  Eigen::Index v = 0;
  for (int j = 0; j < static_cast<int>(knots_.size()); ++j) {
    const Knot& knot = knots_[j];
    const double inv_dt = 1.0 / data_->Dt(knot.interval);
    if (j > 0 && SharesKnot(knots_[j - 1], knot)) {
      jx0_ = jx1_;
      jv0_ = jv1_;
    } else {
      KnotTerms(x_local, knot.interval, knot.q, knot.v, h0_, &jx0_, &jv0_);
    }
    KnotTerms(x_local, knot.interval + 1, knot.q_next, knot.v_next, h1_, &jx1_, &jv1_);
    const Eigen::Index start = v;
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 18; ++c) values[v++] = -jx0_(r, c) * inv_dt;
      for (int c = 0; c < 18; ++c) values[v++] = -jv0_(r, c) * inv_dt;
      for (int c = 0; c < 18; ++c) values[v++] = jx1_(r, c) * inv_dt;
      for (int c = 0; c < 18; ++c) values[v++] = jv1_(r, c) * inv_dt;
    }
    for (int s = 0; s < static_cast<int>(knot.forces.size()); ++s) {
      GatherWrench(x_local, knot, s);
      wrench_.functor().ValueAndJacobian(wrench_entry_[j] + s, wrench_in_, wrench_out_,
                                         *wrench_jac_);
      for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < 18; ++c) values[start + 72 * r + c] -= (*wrench_jac_)(r, c);
        for (int c = 0; c < 3; ++c) values[v++] = -(*wrench_jac_)(r, 18 + c);
      }
    }
  }
}

}  // namespace caper::opt
