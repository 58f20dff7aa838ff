// MultibodyPlant against closed forms: static penetration of a resting box, creep and sliding on a
// slope, free-flight conservation of the A1, the joint torque law, ports and crash detection.

#include <cmath>
#include <memory>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "framework/core/diagram_builder.h"
#include "framework/primitives/constant_vector_source.h"
#include "framework/simulator/arkode_integrator.h"
#include "framework/simulator/rk4_integrator.h"
#include "framework/simulator/simulator.h"
#include "models/contact/contact_law.h"
#include "models/multibody/crba.h"
#include "models/multibody/kinematics.h"
#include "models/multibody/urdf_parser.h"
#include "systems/plant/a1_plant.h"
#include "systems/plant/multibody_plant.h"

namespace caper {
namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;

constexpr double kBoxMass = 2.0;
constexpr double kSphereRadius = 0.01;
constexpr double kHalfX = 0.1, kHalfY = 0.08, kHalfZ = 0.04;

// A free-floating box with a collision sphere at each bottom corner (the "feet" c0_foot..c3_foot).
std::string BoxUrdf() {
  std::ostringstream urdf;
  const double ixx = kBoxMass / 12.0 * (4 * kHalfY * kHalfY + 4 * kHalfZ * kHalfZ);
  const double iyy = kBoxMass / 12.0 * (4 * kHalfX * kHalfX + 4 * kHalfZ * kHalfZ);
  const double izz = kBoxMass / 12.0 * (4 * kHalfX * kHalfX + 4 * kHalfY * kHalfY);
  urdf << "<robot name=\"box\"><link name=\"box\"><inertial><origin xyz=\"0 0 0\"/><mass value=\""
       << kBoxMass << "\"/><inertia ixx=\"" << ixx << "\" iyy=\"" << iyy << "\" izz=\"" << izz
       << "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
  for (int k = 0; k < 4; ++k) {
    const double x = (k & 1) ? kHalfX : -kHalfX, y = (k & 2) ? kHalfY : -kHalfY;
    urdf << "<collision name=\"c" << k << "_foot\"><origin xyz=\"" << x << " " << y << " "
         << -kHalfZ << "\"/><geometry><sphere radius=\"" << kSphereRadius
         << "\"/></geometry></collision>";
  }
  urdf << "</link></robot>";
  return urdf.str();
}

MultibodyPlant MakeBoxPlant(const Vector3d& gravity) {
  multibody::Model model = multibody::ModelFromUrdfString(BoxUrdf());
  model.gravity = gravity;
  return MultibodyPlant(std::move(model), contact::Terrain());
}

// The box at rest with its spheres `clearance` above the ground.
VectorXd BoxConfiguration(double clearance) {
  VectorXd q = VectorXd::Zero(7);
  q[2] = kHalfZ + kSphereRadius + clearance;
  q[6] = 1.0;
  return q;
}

Vector3d WorldLinearVelocity(const VectorXd& state) {
  const Eigen::Quaterniond quat(state[6], state[3], state[4], state[5]);
  return quat.toRotationMatrix() * state.segment<3>(7);
}

TEST(MultibodyPlant, BoxFindsItsFourFeetAndNoActuators) {
  const MultibodyPlant plant = MakeBoxPlant(Vector3d(0, 0, -9.81));
  EXPECT_EQ(plant.num_feet(), 4);
  EXPECT_EQ(plant.num_actuators(), 0);
  EXPECT_EQ(plant.GetOutputPort("contact_forces").size(), 12);
  EXPECT_EQ(plant.GetOutputPort("state").size(), 13);
  EXPECT_EQ(plant.foot_names()[2], "c2_foot");
  EXPECT_FALSE(plant.HasDirectFeedthrough(0, plant.GetOutputPort("contact_forces").get_index()));
}

TEST(MultibodyPlant, RestingBoxSinksByTheStaticPenetration) {
  const double g = 9.81;
  const MultibodyPlant plant = MakeBoxPlant(Vector3d(0, 0, -g));
  Simulator simulator(plant);
  Context& context = simulator.get_mutable_context();
  plant.get_input_port(0).FixValue(&context, VectorXd(0));
  plant.SetDefaultState(&context, BoxConfiguration(1e-3), VectorXd::Zero(6));
  IntegratorSettings settings;
  settings.max_step = 1e-3;
  simulator.set_integrator(std::make_unique<ArkodeIntegrator>(settings));
  simulator.AdvanceTo(1.0);

  const double expected =
      contact::StaticPenetration(kBoxMass * g / 4.0, plant.default_config().contact.stiffness);
  const auto& results = plant.GetOutputPort("contact_results").Eval<PlantContactResults>(context);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(-results.signed_distance[k], expected, 0.01 * expected) << "corner " << k;
  }
  const VectorXd& forces = plant.GetOutputPort("contact_forces").EvalVector(context);
  EXPECT_NEAR(forces[2] + forces[5] + forces[8] + forces[11], kBoxMass * g, 1e-3 * kBoxMass * g);
  EXPECT_EQ(plant.GetOutputPort("body_contact").EvalVector(context)[0], 0.0);
}

// A slope of angle θ is the flat ground under gravity tilted by θ about y: the box slides along +x.
VectorXd SlideOnSlope(double theta, double duration, double* speed_before = nullptr) {
  const double g = 9.81;
  const MultibodyPlant plant = MakeBoxPlant(g * Vector3d(std::sin(theta), 0, -std::cos(theta)));
  Simulator simulator(plant);
  Context& context = simulator.get_mutable_context();
  plant.get_input_port(0).FixValue(&context, VectorXd(0));
  const double sink = contact::StaticPenetration(kBoxMass * g * std::cos(theta) / 4.0,
                                                 plant.default_config().contact.stiffness);
  plant.SetDefaultState(&context, BoxConfiguration(-sink), VectorXd::Zero(6));
  IntegratorSettings settings;
  settings.max_step = 1e-3;
  simulator.set_integrator(std::make_unique<ArkodeIntegrator>(settings));
  if (speed_before != nullptr) {
    simulator.AdvanceTo(duration - 0.2);
    *speed_before = WorldLinearVelocity(plant.GetOutputPort("state").EvalVector(context)).x();
  }
  simulator.AdvanceTo(duration);
  return plant.GetOutputPort("state").EvalVector(context);
}

TEST(MultibodyPlant, BlockBelowTheFrictionAngleCreepsNoFasterThanTheCreepSpeed) {
  const contact::ContactParameters parameters;
  const double theta = std::atan(0.5 * parameters.friction_coefficient);  // half the cone
  const double creep =
      contact::CreepSpeed(parameters.friction_coefficient, theta, parameters.slip_velocity);
  const VectorXd state = SlideOnSlope(theta, 1.0);
  const Vector3d velocity = WorldLinearVelocity(state);
  EXPECT_LT(velocity.x(), creep * (1.0 + 1e-3));
  EXPECT_GT(velocity.x(), 0.9 * creep);  // it does creep, at (nearly) the steady speed
  EXPECT_LT(std::abs(velocity.z()), 1e-3 * creep);
}

TEST(MultibodyPlant, BlockAboveTheFrictionAngleAcceleratesAtTheCoulombRate) {
  const contact::ContactParameters parameters;
  const double mu = parameters.friction_coefficient;
  const double theta = std::atan(1.5 * mu);
  double speed_before = 0.0;
  const VectorXd state = SlideOnSlope(theta, 0.8, &speed_before);
  const double acceleration = (WorldLinearVelocity(state).x() - speed_before) / 0.2;
  const double expected = 9.81 * (std::sin(theta) - mu * std::cos(theta));
  EXPECT_NEAR(acceleration, expected, 0.02 * expected);
}

// World-frame spatial momentum at the origin and kinetic energy, from the plant's state.
void MomentumAndEnergy(const multibody::Model& model, const VectorXd& state,
                       multibody::Vector6<double>* momentum, double* energy) {
  multibody::Data data(model);
  const VectorXd q = state.head(model.nq), v = state.tail(model.nv);
  multibody::ForwardKinematics(model, data, q, v);
  momentum->setZero();
  for (int i = 1; i < model.njoints; ++i) {
    *momentum += data.oMi[i].ActForce(model.inertia[i].Apply(data.v[i]));
  }
  *energy = 0.5 * v.dot(multibody::Crba(model, data, q) * v);
}

TEST(MultibodyPlant, FreeFlyingA1ConservesMomentumAndEnergy) {
  MultibodyPlantConfig config;
  config.gravity = false;
  config.joint_damping = false;
  config.joint_friction = false;
  config.joint_limits = false;  // the joints pass their limits within the second; stops damp
  config.contact_points.feet = config.contact_points.knees = false;
  config.contact_points.trunk_corners = false;
  const std::unique_ptr<MultibodyPlant> plant = MakeA1Plant(contact::Terrain(), config);
  EXPECT_EQ(plant->contact_points().size(), 0u);
  Simulator simulator(*plant);
  Context& context = simulator.get_mutable_context();
  plant->get_input_port(0).FixValue(&context, VectorXd::Zero(12));
  const a1::A1Parameters a1;
  VectorXd q = A1RestingConfiguration(*MakeA1Plant(), a1.standing_leg_pose, 1.0);
  q.segment<4>(3) = Eigen::Vector4d(0.1, -0.2, 0.3, 0.9).normalized();
  VectorXd v(18);
  v << 0.3, -0.2, 0.5, 1.0, -2.0, 1.5, VectorXd::LinSpaced(12, -3.0, 3.0);
  plant->SetDefaultState(&context, q, v);
  IntegratorSettings settings;
  settings.fixed_step = 1e-4;
  simulator.set_integrator(std::make_unique<Rk4Integrator>(settings));

  multibody::Vector6<double> momentum0, momentum1;
  double energy0 = 0, energy1 = 0;
  MomentumAndEnergy(plant->model(), plant->GetOutputPort("state").EvalVector(context), &momentum0,
                    &energy0);
  simulator.AdvanceTo(1.0);
  const VectorXd& state = plant->GetOutputPort("state").EvalVector(context);
  MomentumAndEnergy(plant->model(), state, &momentum1, &energy1);
  EXPECT_LT(std::abs(energy1 - energy0), 1e-6 * energy0);
  EXPECT_LT((momentum1 - momentum0).norm(), 1e-6 * momentum0.norm());
  // The base has turned (the test is not trivial) and the raw quaternion stayed unit.
  EXPECT_GT((state.segment<4>(3) - q.segment<4>(3)).norm(), 0.1);
  EXPECT_NEAR(context.as_leaf().get_continuous_state().segment<4>(3).norm(), 1.0, 1e-9);
}

TEST(MultibodyPlant, JointTorqueLawSaturatesDampsAndRubs) {
  const std::unique_ptr<MultibodyPlant> plant = MakeA1Plant();
  MultibodyPlantConfig config = plant->default_config();
  VectorXd tau = VectorXd::Zero(12);
  tau[0] = 100.0;  // beyond the 33.5 N·m effort limit
  tau[1] = -5.0;
  VectorXd qd = VectorXd::Zero(12);
  qd[0] = 2.0;
  qd[1] = -0.005;
  VectorXd out(12);
  const VectorXd q = plant->model().lower_position_limit.tail(12) * 0.5 +
                     plant->model().upper_position_limit.tail(12) * 0.5;  // inside the limits
  plant->CalcJointTorques(config, tau, q, qd, out);
  const double eps = config.joint_friction_regularization;
  EXPECT_NEAR(out[0], 33.5 - 0.01 * 2.0 - 0.2 * 2.0 / std::sqrt(4.0 + eps * eps), 1e-12);
  EXPECT_NEAR(out[1], -5.0 + 0.01 * 0.005 + 0.2 * 0.005 / std::sqrt(0.005 * 0.005 + eps * eps),
              1e-12);
  EXPECT_EQ(out[2], 0.0);

  config.joint_damping = config.joint_friction = false;
  config.speed_dependent_limits = true;
  qd[0] = 15.0;  // above the ~9.9 rad/s where the voltage bound drops below the gearbox cap
  plant->CalcJointTorques(config, tau, q, qd, out);
  EXPECT_NEAR(out[0], config.actuator.TorqueLimit(15.0), 1e-12);
  EXPECT_LT(out[0], 33.5);
  qd[0] = 40.0;  // beyond what the motor can follow: the strongest braking the cap allows
  plant->CalcJointTorques(config, tau, q, qd, out);
  EXPECT_EQ(out[0], -33.5);

  config.effort_limits = false;
  config.speed_dependent_limits = false;
  plant->CalcJointTorques(config, tau, q, qd, out);
  EXPECT_EQ(out[0], 100.0);
}

// The joint stops: a spring-damper beyond the URDF limits that pushes back and never pulls.
TEST(MultibodyPlant, JointStopsPushBackBeyondTheLimitsOnly) {
  const std::unique_ptr<MultibodyPlant> plant = MakeA1Plant();
  MultibodyPlantConfig config = plant->default_config();
  config.joint_damping = config.joint_friction = false;
  const VectorXd lower = plant->model().lower_position_limit.tail(12);
  const VectorXd upper = plant->model().upper_position_limit.tail(12);
  const double k = config.joint_limit_stiffness, d = config.joint_limit_damping;
  const VectorXd tau = VectorXd::Zero(12);
  VectorXd q = 0.5 * (lower + upper), qd = VectorXd::Zero(12), out(12);
  q[2] = lower[2] - 0.02;  // FR calf folded 0.02 rad past its limit, still folding at 1 rad/s
  qd[2] = -1.0;
  q[5] = upper[5] + 0.01;  // FL calf 0.01 rad past its upper limit, leaving it fast: no pull
  qd[5] = -5.0;
  q[1] = upper[1] - 0.01;  // FR thigh inside, moving: nothing
  qd[1] = 3.0;
  plant->CalcJointTorques(config, tau, q, qd, out);
  EXPECT_NEAR(out[2], k * 0.02 + d * 1.0, 1e-9);
  EXPECT_EQ(out[5], 0.0);
  EXPECT_EQ(out[1], 0.0);
  q[5] = upper[5] + 0.01;
  qd[5] = 0.0;
  plant->CalcJointTorques(config, tau, q, qd, out);
  EXPECT_NEAR(out[5], -k * 0.01, 1e-9);
  config.joint_limits = false;
  plant->CalcJointTorques(config, tau, q, qd, out);
  EXPECT_EQ(out[2], 0.0);
  config.joint_limit_stiffness = -1.0;
  EXPECT_THROW(config.Validate(), std::invalid_argument);
}

TEST(MultibodyPlant, A1PortsContactPointsAndJointOrder) {
  const std::unique_ptr<MultibodyPlant> plant = MakeA1Plant();
  EXPECT_EQ(plant->num_actuators(), 12);
  EXPECT_EQ(plant->num_feet(), 4);
  const std::vector<std::string> feet = plant->foot_names();
  ASSERT_EQ(feet.size(), 4u);
  EXPECT_NE(feet[0].find("FR"), std::string::npos);
  EXPECT_NE(feet[3].find("RL"), std::string::npos);
  int knees = 0, corners = 0;
  for (const PlantContactPoint& p : plant->contact_points()) {
    knees += p.kind == PlantContactPoint::Kind::kKnee;
    corners += p.kind == PlantContactPoint::Kind::kTrunkCorner;
  }
  EXPECT_EQ(knees, 4);
  EXPECT_EQ(corners, 8);
  const a1::A1Parameters a1;
  const auto names = a1.JointNames();
  const std::vector<std::string> actuated = plant->model().ActuatedJointNames();
  ASSERT_EQ(actuated.size(), 12u);
  for (int j = 0; j < 12; ++j) EXPECT_EQ(actuated[j], names[j]);
  const JointStateLayout layout = plant->joint_state_layout();
  EXPECT_EQ(layout.joint_position_offset, 7);
  EXPECT_EQ(layout.state_size(), 37);
}

TEST(MultibodyPlant, StandingA1RestsOnItsFeetAndATrunkOnTheGroundIsACrash) {
  const std::unique_ptr<MultibodyPlant> plant = MakeA1Plant();
  std::unique_ptr<Context> context = plant->CreateDefaultContext();
  plant->get_input_port(0).FixValue(context.get(), VectorXd::Zero(12));
  const a1::A1Parameters a1;
  VectorXd q = A1RestingConfiguration(*plant, a1.standing_leg_pose, 0.0);
  plant->SetDefaultState(context.get(), q, VectorXd::Zero(18));
  const VectorXd& forces = plant->GetOutputPort("contact_forces").EvalVector(*context);
  const double weight = plant->model().TotalMass() * 9.81;
  for (int foot = 0; foot < 4; ++foot) {
    EXPECT_NEAR(forces[3 * foot + 2], weight / 4.0, 1e-6 * weight) << "foot " << foot;
  }
  EXPECT_EQ(plant->GetOutputPort("body_contact").EvalVector(*context)[0], 0.0);

  q[2] = 0.03;  // trunk box (0.114 m tall) half a box below its resting height: corners buried
  plant->SetDefaultState(context.get(), q, VectorXd::Zero(18));
  EXPECT_EQ(plant->GetOutputPort("body_contact").EvalVector(*context)[0], 1.0);
  // The `state` output normalizes the quaternion.
  q[2] = 1.0;
  q.segment<4>(3) *= 3.0;
  plant->SetDefaultState(context.get(), q, VectorXd::Zero(18));
  EXPECT_NEAR(plant->GetOutputPort("state").EvalVector(*context).segment<4>(3).norm(), 1.0, 1e-15);
}

TEST(MultibodyPlant, TorqueScaleIsAWeakerOrStrongerMotorAfterTheLimits) {
  const std::unique_ptr<MultibodyPlant> plant = MakeA1Plant();
  MultibodyPlantConfig config = plant->default_config();
  config.joint_damping = config.joint_friction = false;
  config.torque_scale = VectorXd::Constant(12, 1.0);
  config.torque_scale[0] = 0.9;
  config.torque_scale[1] = 1.1;
  VectorXd tau = VectorXd::Zero(12);
  tau[0] = 100.0;  // saturated at 33.5, then 10 % weaker
  tau[1] = -5.0;
  const VectorXd q = plant->model().lower_position_limit.tail(12) * 0.5 +
                     plant->model().upper_position_limit.tail(12) * 0.5;
  VectorXd out(12);
  plant->CalcJointTorques(config, tau, q, VectorXd::Zero(12), out);
  EXPECT_NEAR(out[0], 0.9 * 33.5, 1e-12);
  EXPECT_NEAR(out[1], -5.5, 1e-12);
  MultibodyPlantConfig wrong;
  wrong.torque_scale = VectorXd::Ones(5);
  EXPECT_THROW(MakeA1Plant(contact::Terrain(), wrong), std::invalid_argument);
  wrong.torque_scale = VectorXd::Zero(12);
  EXPECT_THROW(MakeA1Plant(contact::Terrain(), wrong), std::invalid_argument);
}

// The landing world switches in only once nothing touches, then the terrain is higher.
TEST(MultibodyPlant, TheLandingWorldSwitchesInTheAirAndRaisesTheTerrain) {
  MultibodyPlantConfig config;
  config.landing_world.enabled = true;
  config.landing_world.after_s = 0.002;
  config.landing_world.height_offset_m = 0.03;
  config.landing_world.friction_coefficient = 0.3;
  const a1::A1Parameters a1;
  const auto run = [&](double lift, double duration) {
    DiagramBuilder builder("landing_world");
    auto* plant = builder.AddNamedSystem("plant", MakeA1Plant(contact::Terrain(), config));
    auto* zero =
        builder.AddNamedSystem("zero", std::make_unique<ConstantVectorSource>(VectorXd::Zero(12)));
    builder.Connect(zero->get_output_port(0), plant->GetInputPort("tau"));
    auto diagram = builder.Build();
    Simulator simulator(*diagram);
    Context& context = diagram->GetMutableSubsystemContext(*plant, &simulator.get_mutable_context());
    VectorXd q = A1RestingConfiguration(*plant, a1.standing_leg_pose, 0.0);
    q[2] += lift;
    plant->SetDefaultState(&context, q, VectorXd::Zero(18));
    simulator.AdvanceTo(duration);
    const double flag = plant->GetOutputPort("landing_world").EvalVector(context)[0];
    const VectorXd forces = plant->GetOutputPort("contact_forces").EvalVector(context);
    return std::pair{flag, forces.reshaped(3, 4).row(2).sum()};
  };
  // Standing: the feet touch, so it never switches (not before after_s, nor after).
  EXPECT_EQ(run(0.0, 0.01).first, 0.0);
  // 0.1 m up: it switches at the first check from after_s on; the feet then meet the raised
  // terrain 0.03 m earlier, so after 0.12 s of free fall (7 cm) they already push on it.
  EXPECT_EQ(run(0.1, 0.001).first, 0.0);
  const auto [flag, force] = run(0.1, 0.125);
  EXPECT_EQ(flag, 1.0);
  EXPECT_GT(force, 10.0);
  config.landing_world.enabled = false;
  EXPECT_EQ(run(0.1, 0.125).second, 0.0);  // without it the feet are still 3 cm up
}

TEST(MultibodyPlant, RejectsBadConfigAndStateSizes) {
  MultibodyPlantConfig config;
  config.joint_friction_regularization = 0.0;
  EXPECT_THROW(MakeA1Plant(contact::Terrain(), config), std::invalid_argument);
  config = MultibodyPlantConfig();
  config.contact.stiffness = -1.0;
  EXPECT_THROW(MakeA1Plant(contact::Terrain(), config), std::invalid_argument);
  const std::unique_ptr<MultibodyPlant> plant = MakeA1Plant();
  std::unique_ptr<Context> context = plant->CreateDefaultContext();
  EXPECT_THROW(plant->SetDefaultState(context.get(), VectorXd::Zero(18), VectorXd::Zero(18)),
               std::invalid_argument);
}

}  // namespace
}  // namespace caper
