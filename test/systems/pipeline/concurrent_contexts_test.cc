// One diagram, two contexts, two threads: the blocks keep their workspaces in per-context scratch
// (LeafSystem::DeclareScratch), so two simulations of one diagram at once give what the same two
// simulations give one after the other, bit for bit. The diagram holds every block that needs a
// workspace: the A1 plant, the landing QP (warm-started QPs) and the Cartesian PD, with the
// contact detector between them.

#include <memory>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/diagram_builder.h"
#include "framework/primitives/constant_vector_source.h"
#include "framework/simulator/simulator.h"
#include "models/a1/a1_parameters.h"
#include "systems/controllers/cartesian_pd_controller.h"
#include "systems/controllers/contact_detector.h"
#include "systems/controllers/landing_qp_controller.h"
#include "systems/plant/a1_plant.h"
#include "systems/plant/plant_integrator.h"

namespace caper {
namespace {

const std::vector<std::string> kFeet{"FR_foot", "FL_foot", "RR_foot", "RL_foot"};

struct DropDiagram {
  std::unique_ptr<Diagram> diagram;
  MultibodyPlant* plant = nullptr;
  LandingQpController* landing = nullptr;
  CartesianPdController* cartesian = nullptr;
};

DropDiagram MakeDropDiagram(const Eigen::VectorXd& q_des) {
  DiagramBuilder builder("drop");
  DropDiagram d;
  d.plant = builder.AddNamedSystem("plant", MakeA1Plant());
  auto* detector = builder.AddNamedSystem("detector", std::make_unique<ContactDetector>(4, 8.0));
  d.landing = builder.AddNamedSystem(
      "landing", std::make_unique<LandingQpController>(d.plant->model(), kFeet));
  d.cartesian = builder.AddNamedSystem(
      "cartesian", std::make_unique<CartesianPdController>(d.plant->model(), kFeet,
                                                           Eigen::Vector3d::Constant(400.0),
                                                           Eigen::Vector3d::Constant(8.0)));
  const auto constant = [&](const char* name, const Eigen::VectorXd& value) -> const OutputPort& {
    return builder.AddNamedSystem(name, std::make_unique<ConstantVectorSource>(value))
        ->get_output_port(0);
  };
  // Feet 0.3 m under their hips: the Cartesian PD pulls every leg, landing QP or not.
  Eigen::VectorXd foot_des = Eigen::VectorXd::Zero(12);
  for (int i = 0; i < 4; ++i) foot_des[3 * i + 2] = -0.3;
  builder.Connect(constant("foot_pos_des", foot_des), d.cartesian->GetInputPort("foot_pos_des"));
  builder.Connect(constant("foot_vel_des", Eigen::VectorXd::Zero(12)),
                  d.cartesian->GetInputPort("foot_vel_des"));
  builder.Connect(constant("tau_des", Eigen::VectorXd::Zero(12)),
                  d.cartesian->GetInputPort("tau_des"));
  builder.Connect(d.plant->GetOutputPort("state"), d.cartesian->GetInputPort("state"));
  builder.Connect(d.plant->GetOutputPort("contact_forces"),
                  detector->GetInputPort("contact_forces"));
  builder.Connect(constant("posing_time", Eigen::VectorXd::Zero(1)),
                  detector->GetInputPort("posing_time"));
  builder.Connect(d.plant->GetOutputPort("state"), d.landing->GetInputPort("state"));
  builder.Connect(detector->GetOutputPort("contact"), d.landing->GetInputPort("contact"));
  builder.Connect(constant("q_des", q_des), d.landing->GetInputPort("q_des"));
  builder.Connect(d.landing->GetOutputPort("tau"), d.plant->GetInputPort("tau"));
  d.diagram = builder.Build();
  return d;
}

// The plant's state, the landing torque and the Cartesian PD's torque after `duration` s of a
// drop from q0, in a context of its own.
Eigen::VectorXd Drop(const DropDiagram& d, const Eigen::VectorXd& q0, double duration) {
  Simulator simulator(*d.diagram);
  simulator.set_integrator(MakePlantIntegrator());
  Context& root = simulator.get_mutable_context();
  d.plant->SetDefaultState(&d.diagram->GetMutableSubsystemContext(*d.plant, &root), q0,
                           Eigen::VectorXd::Zero(18));
  simulator.AdvanceTo(duration);
  const auto output = [&](const System& system, const char* port) {
    return system.GetOutputPort(port).EvalVector(d.diagram->GetSubsystemContext(system, root));
  };
  Eigen::VectorXd result(37 + 12 + 12);
  result << output(*d.plant, "state"), output(*d.landing, "tau"), output(*d.cartesian, "tau_ff");
  return result;
}

TEST(ConcurrentContexts, TwoThreadsOnOneDiagramMatchTwoSequentialRunsBitForBit) {
  const a1::A1Parameters a1;
  Eigen::VectorXd high = Eigen::VectorXd::Zero(19);
  high[2] = 0.40;
  high[6] = 1.0;
  high.tail(12) = a1.AllLegs(a1.crouch_leg_pose);
  Eigen::VectorXd tilted = high;
  tilted[2] = 0.33;
  tilted.segment<4>(3) = Eigen::Vector4d(0.06, -0.04, 0.0, 1.0).normalized();
  const DropDiagram d = MakeDropDiagram(high.tail(12));
  constexpr double kDuration = 0.4;  // s: falls, touches down, the QP runs with its warm start

  const Eigen::VectorXd first = Drop(d, high, kDuration);
  const Eigen::VectorXd second = Drop(d, tilted, kDuration);
  ASSERT_GT((first - second).cwiseAbs().maxCoeff(), 1e-3) << "the two runs must differ";

  Eigen::VectorXd first_threaded, second_threaded;
  std::thread a([&] { first_threaded = Drop(d, high, kDuration); });
  std::thread b([&] { second_threaded = Drop(d, tilted, kDuration); });
  a.join();
  b.join();
  EXPECT_TRUE(first_threaded == first) << (first_threaded - first).transpose();
  EXPECT_TRUE(second_threaded == second) << (second_threaded - second).transpose();
}

TEST(ConcurrentContexts, ScratchIsPerContext) {
  const DropDiagram d = MakeDropDiagram(Eigen::VectorXd::Zero(12));
  const std::unique_ptr<Context> one = d.diagram->CreateDefaultContext();
  const std::unique_ptr<Context> two = d.diagram->CreateDefaultContext();
  const Context& plant_one = d.diagram->GetSubsystemContext(*d.plant, *one);
  const Context& plant_two = d.diagram->GetSubsystemContext(*d.plant, *two);
  EXPECT_NE(&plant_one.as_leaf().scratch(0), &plant_two.as_leaf().scratch(0));
  EXPECT_THAT([&] { plant_one.as_leaf().scratch(1); },
              testing::ThrowsMessage<std::out_of_range>(
                  testing::StrEq("System 'plant': no scratch 1 (it declares 1)")));
}

}  // namespace
}  // namespace caper
