#include "optimization/full_body/analytic_dynamics_jacobian.h"

#include <stdexcept>

namespace caper::opt {

const multibody::Model& CheckedDynamicsModel(const std::shared_ptr<const FullBodyKnotData>& data) {
  if (!data || !data->model) throw std::invalid_argument("AnalyticDynamicsJacobian: no model");
  const multibody::Model& m = *data->model;
  bool ok = m.nv == kFbVelocitySize && m.nq == kFbKnotSize + 1 && m.njoints >= 2 &&
            m.joint_type[1] == multibody::JointType::kFree && m.idx_v[1] == 0 && m.idx_q[1] == 0;
  for (int i = 2; ok && i < m.njoints; ++i) ok = m.nv_joint[i] == 1;
  if (!ok) {
    throw std::invalid_argument(
        "AnalyticDynamicsJacobian: the model must be a free base (joint 1) with 12 one-dof joints");
  }
  return m;
}

template class AnalyticDynamicsJacobianTpl<double>;

}  // namespace caper::opt
