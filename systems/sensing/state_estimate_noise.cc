#include "systems/sensing/state_estimate_noise.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include "framework/math/so3.h"

namespace caper {
namespace {

// The noise vector's layout: base position (3), base rotation vector (3), joint positions (nj),
// base linear velocity (3), base angular velocity (3), joint velocities (nj).
int NoiseSize(const JointStateLayout& layout) { return 12 + 2 * layout.num_joints; }

}  // namespace

StateEstimateNoise::StateEstimateNoise(const JointStateLayout& layout,
                                       const StateNoiseSigmas& sigmas, double period,
                                       std::uint64_t seed)
    : layout_(layout), sigmas_(sigmas) {
  set_name("state_noise");
  if (layout.joint_position_offset != 7 || layout.joint_velocity_offset != 6) {
    throw std::invalid_argument(
        "StateEstimateNoise: the state needs a floating base with a quaternion");
  }
  for (const double sigma :
       {sigmas.base_position, sigmas.base_rotation, sigmas.base_linear_velocity,
        sigmas.base_angular_velocity, sigmas.joint_position, sigmas.joint_velocity}) {
    if (!(sigma >= 0.0) || !std::isfinite(sigma)) {
      throw std::invalid_argument("StateEstimateNoise: a sigma must be finite and >= 0, not " +
                                  std::to_string(sigma));
    }
  }
  DeclareVectorInputPort("u", layout.state_size());
  DeclareDiscreteState(NoiseSize(layout));
  DeclareAbstractState(std::mt19937_64(seed));
  DeclareVectorOutputPort("y", layout.state_size(), &StateEstimateNoise::CalcSensed,
                          {DependencyTicket::Input(0), DependencyTicket::DiscreteState()});
  DeclarePeriodicUnrestrictedUpdateEvent(period, 0.0, &StateEstimateNoise::Draw);
}

void StateEstimateNoise::Draw(const Context& context, LeafState* next) const {
  (void)context;
  std::mt19937_64& generator = next->abstract[0]->get_mutable_value<std::mt19937_64>();
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd& noise = next->discrete[0];
  const int nj = layout_.num_joints;
  const StateNoiseSigmas& s = sigmas_;
  int i = 0;
  const auto draw = [&](int count, double sigma) {
    for (int k = 0; k < count; ++k) noise[i++] = sigma * normal(generator);
  };
  draw(3, s.base_position);
  draw(3, s.base_rotation);
  draw(nj, s.joint_position);
  draw(3, s.base_linear_velocity);
  draw(3, s.base_angular_velocity);
  draw(nj, s.joint_velocity);
}

void StateEstimateNoise::CalcSensed(const Context& context, Eigen::VectorXd* y) const {
  const Eigen::VectorXd& x = get_input_port(0).EvalVector(context);
  const Eigen::VectorXd& noise = context.as_leaf().get_discrete_state(0);
  const int nq = layout_.num_positions, nj = layout_.num_joints;
  *y = x;
  y->head<3>() += noise.head<3>();
  const Eigen::Matrix3d rotation =
      math::QuaternionToRotation(x.segment<4>(3)) * math::Exp(Eigen::Vector3d(noise.segment<3>(3)));
  y->segment<4>(3) = math::RotationToQuaternion(rotation);
  y->segment(7, nj) += noise.segment(6, nj);
  y->segment<6>(nq) += noise.segment<6>(6 + nj);
  y->segment(nq + 6, nj) += noise.segment(12 + nj, nj);
}

}  // namespace caper
