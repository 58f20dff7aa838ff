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
    std::shared_ptr<const FullBodyKnotData> data, std::vector<Knot> knots, bool com_step)
    : ConstraintSet(std::move(name), (com_step ? 9 : 6) * static_cast<int>(knots.size()),
                    std::move(variable_sets)),
      data_(data),
      knots_(std::move(knots)),
      rows_(com_step ? 9 : 6),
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
                                             int q, int v, Vector9& hc, Jacobian9* jx,
                                             Jacobian6* jv) const {
  velocity_ = x.segment<18>(v);
  x_in_ = x.segment<18>(q);
  if (jx == nullptr) {
    momentum_.Value(k, x_in_, hc);
    return;
  }
  momentum_.ValueAndJacobian(k, x_in_, hc, *jx);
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
  const double mass = data_->model->TotalMass();
  const Eigen::Vector3d weight = mass * data_->model->gravity;
  for (int j = 0; j < static_cast<int>(knots_.size()); ++j) {
    const Knot& knot = knots_[j];
    if (j > 0 && SharesKnot(knots_[j - 1], knot)) {
      h0_ = h1_;
    } else {
      KnotTerms(x_local, knot.interval, knot.q, knot.v, h0_, nullptr, nullptr);
    }
    KnotTerms(x_local, knot.interval + 1, knot.q_next, knot.v_next, h1_, nullptr, nullptr);
    const double dt = data_->Dt(knot.interval);
    out_ = (h1_.head<6>() - h0_.head<6>()) / dt;
    out_.head<3>() -= weight;
    for (int s = 0; s < static_cast<int>(knot.forces.size()); ++s) {
      GatherWrench(x_local, knot, s);
      wrench_.Value(wrench_entry_[j] + s, wrench_in_, wrench_out_);
      out_ -= wrench_out_;
    }
    g.segment<6>(rows_ * j) = out_;
    if (rows_ == 9) {
      g.segment<3>(rows_ * j + 6) =
          h1_.tail<3>() - h0_.tail<3>() - (0.5 * dt / mass) * (h0_.head<3>() + h1_.head<3>());
    }
  }
}

SparsityPattern CentroidalMomentumConstraint::JacobianPattern() const {
  SparsityPattern pattern;
  for (int j = 0; j < static_cast<int>(knots_.size()); ++j) {
    const Knot& k = knots_[j];
    const int row = rows_ * j;
    for (int r = 0; r < rows_; ++r) {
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
  const double mass = data_->model->TotalMass();
  Eigen::Index v = 0;
  for (int j = 0; j < static_cast<int>(knots_.size()); ++j) {
    const Knot& knot = knots_[j];
    const double dt = data_->Dt(knot.interval);
    const double inv_dt = 1.0 / dt;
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
    if (rows_ == 9) {  // the COM step: c rows 6-8 of [h; c], l rows 0-2
      const double s = 0.5 * dt / mass;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 18; ++c) values[v++] = -jx0_(6 + r, c) - s * jx0_(r, c);
        for (int c = 0; c < 18; ++c) values[v++] = -s * jv0_(r, c);
        for (int c = 0; c < 18; ++c) values[v++] = jx1_(6 + r, c) - s * jx1_(r, c);
        for (int c = 0; c < 18; ++c) values[v++] = -s * jv1_(r, c);
      }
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
