// The free-flying A1 without gravity or damping: energy and world-frame spatial momentum are
// conserved along the ABA dynamics. The robot is wrapped in a small LeafSystem (continuous state
// [q; v]: q̇ from v with the quaternion rate, v̇ = ABA(q, v, 0)) and integrated by the framework's
// Simulator with the fixed-step RK4 (h = 0.1 ms) for 1 s.

#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "framework/core/leaf_system.h"
#include "framework/simulator/rk4_integrator.h"
#include "framework/simulator/simulator.h"
#include "models/multibody/aba.h"
#include "models/multibody/configuration.h"
#include "models/multibody/crba.h"
#include "models/multibody/kinematics.h"
#include "test/models/multibody/test_models.h"

namespace caper::multibody {
namespace {

using Eigen::VectorXd;

// ẋ for x = [q; v] of a model whose only multi-dof joint is a free joint (q = [p; x y z w]):
//   ṗ = R v_lin (v_lin in the body frame), quat' = 1/2 quat ⊗ (ω, 0), 1-dof joints q̇ = v,
//   v̇ = ABA(q, v, 0). The quaternion is normalized before use (RK4 in the embedding space lets its
// norm drift at O(h^4) per step).
class FreeFlyingRobot final : public LeafSystem {
 public:
  FreeFlyingRobot(const Model& model, const VectorXd& q0, const VectorXd& v0)
      : model_(model), data_(model), tau_(VectorXd::Zero(model.nv)) {
    VectorXd x0(model.nq + model.nv);
    x0 << q0, v0;
    DeclareContinuousState(x0);
  }

  static VectorXd Configuration(const Model& model, const VectorXd& x) {
    VectorXd q = x.head(model.nq);
    NormalizeConfiguration(model, q);
    return q;
  }

 private:
  void DoCalcTimeDerivatives(const Context& context,
                             Eigen::Ref<Eigen::VectorXd> xdot) const override {
    const VectorXd& x = context.as_leaf().get_continuous_state();
    const VectorXd q = Configuration(model_, x);
    const VectorXd v = x.tail(model_.nv);
    for (int j = 1; j < model_.njoints; ++j) {
      const int iq = model_.idx_q[j], iv = model_.idx_v[j];
      if (model_.joint_type[j] != JointType::kFree) {
        xdot[iq] = v[iv];
        continue;
      }
      const Eigen::Vector4d quat = q.segment<4>(iq + 3);  // x, y, z, w
      const Eigen::Vector3d u = quat.head<3>(), w = v.segment<3>(iv + 3);
      xdot.segment<3>(iq) =
          QuaternionToRotation(quat[0], quat[1], quat[2], quat[3]) * v.segment<3>(iv);
      xdot.segment<3>(iq + 3) = 0.5 * (quat[3] * w + u.cross(w));
      xdot[iq + 6] = -0.5 * u.dot(w);
    }
    xdot.tail(model_.nv) = Aba(model_, data_, q, v, tau_);
  }

  const Model& model_;
  mutable Data data_;
  VectorXd tau_;
};

Vector6<double> WorldMomentum(const Model& model, Data& data, const VectorXd& q,
                              const VectorXd& v) {
  ForwardKinematics(model, data, q, v);
  Vector6<double> momentum = Vector6<double>::Zero();
  for (int i = 1; i < model.njoints; ++i) {
    momentum += data.oMi[i].ActForce(model.inertia[i].Apply(data.v[i]));
  }
  return momentum;
}

double Energy(const Model& model, Data& data, const VectorXd& q, const VectorXd& v) {
  return 0.5 * v.dot(Crba(model, data, q) * v);
}

TEST(Conservation, FreeFlyingA1ConservesEnergyAndMomentum) {
  Model model = ModelFromUrdfFile(testing::A1Path());
  model.gravity.setZero();
  Data data(model);
  std::mt19937 rng(31);
  const VectorXd q0 = RandomConfiguration(model, rng);
  const VectorXd v0 = VectorXd::Random(model.nv);
  const double energy0 = Energy(model, data, q0, v0);
  const Vector6<double> momentum0 = WorldMomentum(model, data, q0, v0);

  FreeFlyingRobot robot(model, q0, v0);
  Simulator simulator(robot);
  IntegratorSettings settings;
  settings.fixed_step = 1e-4;
  simulator.set_integrator(std::make_unique<Rk4Integrator>(settings));
  const SimulatorStatus status = simulator.AdvanceTo(1.0);
  EXPECT_TRUE(status.reached_final_time);
  const long steps = simulator.get_integrator().statistics().steps;
  EXPECT_GE(steps, 10000);  // 1 s / 0.1 ms (one more if 1 / 1e-4 rounds up)
  EXPECT_LE(steps, 10001);

  const VectorXd& x = simulator.get_context().as_leaf().get_continuous_state();
  const VectorXd q1 = FreeFlyingRobot::Configuration(model, x);
  const VectorXd v1 = x.tail(model.nv);
  // The motion is not trivial: the base has turned and moved.
  EXPECT_GT(Difference(model, q0, q1).norm(), 0.1);
  const double energy1 = Energy(model, data, q1, v1);
  const Vector6<double> momentum1 = WorldMomentum(model, data, q1, v1);
  EXPECT_LT(std::abs(energy1 - energy0), 1e-6 * energy0);
  EXPECT_LT((momentum1 - momentum0).norm(), 1e-6 * momentum0.norm());
}

}  // namespace
}  // namespace caper::multibody
