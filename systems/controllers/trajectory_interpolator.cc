#include "systems/controllers/trajectory_interpolator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace caper {

// Discrete state layout: [q_des | v_des | tau_des | foot_pos_des | foot_vel_des].
TrajectoryInterpolator::TrajectoryInterpolator(int num_joints, int num_feet, double period)
    : num_joints_(num_joints), num_feet_(num_feet) {
  set_name("trajectory_interpolator");
  DeclareAbstractInputPort<opt::JointPlan>("joint_plan");
  const int nj = num_joints, nf3 = 3 * num_feet;
  DeclareDiscreteState(3 * nj + 2 * nf3);
  const int offsets[] = {0, nj, 2 * nj, 3 * nj, 3 * nj + nf3};
  const int sizes[] = {nj, nj, nj, nf3, nf3};
  const char* names[] = {"q_des", "v_des", "tau_des", "foot_pos_des", "foot_vel_des"};
  for (int i = 0; i < 5; ++i) {
    const int offset = offsets[i], size = sizes[i];
    DeclareVectorOutputPort(names[i], size,
                            [this, offset, size](const Context& c, Eigen::VectorXd* y) {
                              CalcSlice(c, offset, size, y);
                            },
                            {DependencyTicket::DiscreteState()});
  }
  DeclareVectorOutputPort("posing_time", 1,
                          [this](const Context& c, Eigen::VectorXd* y) {
                            (*y)[0] = get_input_port(0).Eval<opt::JointPlan>(c).posing_time;
                          },
                          {DependencyTicket::Input(0)});
  DeclarePeriodicDiscreteUpdateEvent(period, 0.0, &TrajectoryInterpolator::Sample);
  // Sampled at initialization too: the controllers' updates at t = 0 read the references from
  // before that instant, which would otherwise be zeros (a 17-33 N·m kick at the first tick).
  DeclareInitializationDiscreteUpdateEvent(&TrajectoryInterpolator::Sample);
}

void TrajectoryInterpolator::CalcSlice(const Context& context, int offset, int size,
                                       Eigen::VectorXd* out) const {
  *out = context.as_leaf().get_discrete_state().segment(offset, size);
}

void TrajectoryInterpolator::Sample(const Context& context, DiscreteValues* next) const {
  const opt::JointPlan& plan = get_input_port(0).Eval<opt::JointPlan>(context);
  const int nj = num_joints_, nf3 = 3 * num_feet_;
  if (plan.num_joints() != nj || plan.num_feet() != num_feet_ || plan.num_knots() < 1 ||
      plan.v.cols() != plan.num_knots() || plan.foot_positions.rows() != nf3 ||
      plan.foot_velocities.rows() != nf3) {
    throw std::invalid_argument(
        "TrajectoryInterpolator '" + get_name() + "': the plan has " +
        std::to_string(plan.num_joints()) + " joints, " + std::to_string(plan.num_feet()) +
        " feet and " + std::to_string(plan.num_knots()) + " knots; the block expects " +
        std::to_string(nj) + " joints and " + std::to_string(num_feet_) + " feet");
  }
  Eigen::VectorXd& x = (*next)[0];
  const int last = plan.num_knots() - 1;
  const double t = context.get_time();
  if (t >= plan.duration()) {
    x.segment(0, nj) = plan.q.col(last).tail(nj);
    x.segment(nj, 2 * nj).setZero();
    x.segment(3 * nj, nf3) = plan.foot_positions.col(last);
    x.segment(3 * nj + nf3, nf3).setZero();
    return;
  }
  const double u = std::max(0.0, t) / plan.dt;
  const int k = std::min(static_cast<int>(std::floor(u)), last - 1);
  const double s = u - k;
  auto lerp = [k, s](const Eigen::MatrixXd& m, int row, int rows) {
    return (1.0 - s) * m.block(row, k, rows, 1) + s * m.block(row, k + 1, rows, 1);
  };
  const int nq = static_cast<int>(plan.q.rows()), nv = static_cast<int>(plan.v.rows());
  x.segment(0, nj) = lerp(plan.q, nq - nj, nj);
  x.segment(nj, nj) = lerp(plan.v, nv - nj, nj);
  x.segment(2 * nj, nj) = lerp(plan.joint_torques, 0, nj);
  x.segment(3 * nj, nf3) = lerp(plan.foot_positions, 0, nf3);
  x.segment(3 * nj + nf3, nf3) = lerp(plan.foot_velocities, 0, nf3);
}

}  // namespace caper
