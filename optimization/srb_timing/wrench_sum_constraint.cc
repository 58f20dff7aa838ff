#include "optimization/srb_timing/wrench_sum_constraint.h"

#include <utility>

#include <Eigen/Geometry>

namespace caper::opt {

namespace {

int TotalRows(const std::vector<WrenchSumConstraint::Interval>& intervals) {
  return 6 * static_cast<int>(intervals.size());
}

}  // namespace

WrenchSumConstraint::WrenchSumConstraint(std::string name, std::vector<std::string> variable_sets,
                                         std::vector<Interval> intervals)
    : ConstraintSet(std::move(name), TotalRows(intervals), std::move(variable_sets)),
      intervals_(std::move(intervals)) {}

void WrenchSumConstraint::Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x,
                                   Eigen::Ref<Eigen::VectorXd> g) const {
  for (size_t k = 0; k < intervals_.size(); ++k) {
    const Interval& in = intervals_[k];
    Eigen::Vector3d force = x.segment<3>(in.total_force);
    Eigen::Vector3d moment = x.segment<3>(in.total_moment);
    for (const Foot& foot : in.feet) {
      const Eigen::Vector3d f = x.segment<3>(foot.force);
      force -= f;
      moment -= x.segment<3>(foot.position).cross(f);
    }
    g.segment<3>(6 * static_cast<Eigen::Index>(k)) = force;
    g.segment<3>(6 * static_cast<Eigen::Index>(k) + 3) = moment;
  }
}

SparsityPattern WrenchSumConstraint::JacobianPattern() const {
  SparsityPattern pattern;
  for (size_t k = 0; k < intervals_.size(); ++k) {
    const Interval& in = intervals_[k];
    const int row = 6 * static_cast<int>(k);
    for (int r = 0; r < 3; ++r) {
      pattern.push_back({row + r, in.total_force + r});
      for (const Foot& foot : in.feet) pattern.push_back({row + r, foot.force + r});
    }
    for (int r = 0; r < 3; ++r) {
      pattern.push_back({row + 3 + r, in.total_moment + r});
      for (const Foot& foot : in.feet) {
        for (int c = 0; c < 3; ++c) pattern.push_back({row + 3 + r, foot.force + c});
        for (int c = 0; c < 3; ++c) pattern.push_back({row + 3 + r, foot.position + c});
      }
    }
  }
  return pattern;
}

void WrenchSumConstraint::EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>& x,
                                           Eigen::Ref<Eigen::VectorXd> values) const {
  Eigen::Index v = 0;
  for (const Interval& in : intervals_) {
    for (int r = 0; r < 3; ++r) {
      values[v++] = 1.0;
      for (size_t s = 0; s < in.feet.size(); ++s) values[v++] = -1.0;
    }
    for (int r = 0; r < 3; ++r) {
      values[v++] = 1.0;
      for (const Foot& foot : in.feet) {
        const Eigen::Vector3d p = x.segment<3>(foot.position);
        const Eigen::Vector3d f = x.segment<3>(foot.force);
        // Row r of -hat(p) and of hat(f).
        const Eigen::Matrix3d hat_p =
            (Eigen::Matrix3d() << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0).finished();
        const Eigen::Matrix3d hat_f =
            (Eigen::Matrix3d() << 0, -f.z(), f.y(), f.z(), 0, -f.x(), -f.y(), f.x(), 0).finished();
        for (int c = 0; c < 3; ++c) values[v++] = -hat_p(r, c);
        for (int c = 0; c < 3; ++c) values[v++] = hat_f(r, c);
      }
    }
  }
}

SparsityPattern WrenchSumConstraint::HessianPattern() const {
  SparsityPattern pattern;
  for (const Interval& in : intervals_) {
    for (const Foot& foot : in.feet) {
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) pattern.push_back({foot.position + i, foot.force + j});
      }
    }
  }
  return pattern;
}

void WrenchSumConstraint::EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>&,
                                          const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                          Eigen::Ref<Eigen::VectorXd> values) const {
  Eigen::Index v = 0;
  for (size_t k = 0; k < intervals_.size(); ++k) {
    const Eigen::Vector3d l = lambda.segment<3>(6 * static_cast<Eigen::Index>(k) + 3);
    const Eigen::Matrix3d hat_l =
        (Eigen::Matrix3d() << 0, -l.z(), l.y(), l.z(), 0, -l.x(), -l.y(), l.x(), 0).finished();
    for (size_t s = 0; s < intervals_[k].feet.size(); ++s) {
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) values[v++] = hat_l(i, j);
      }
    }
  }
}

}  // namespace caper::opt
