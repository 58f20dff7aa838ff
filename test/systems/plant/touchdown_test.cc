// A touchdown is never missed: the A1 dropped from 2 m (6.3 m/s at impact) with its legs extended,
// held by a 10 kHz joint PD (a piecewise-constant torque), under the default integrator. Every
// 0.1 ms step is checked: no foot sphere centre goes more than 3 mm below the ground, and the
// feet's contact force is seen.

#include <algorithm>
#include <memory>

#include <gtest/gtest.h>

#include "framework/core/diagram_builder.h"
#include "framework/primitives/constant_vector_source.h"
#include "framework/simulator/simulator.h"
#include "systems/controllers/joint_pd_controller.h"
#include "systems/plant/a1_plant.h"
#include "systems/plant/plant_integrator.h"

namespace caper {
namespace {

using Eigen::VectorXd;

TEST(MultibodyPlantTouchdown, DropFromTwoMetresNeverTunnels) {
  DiagramBuilder builder("drop");
  auto* plant = builder.AddSystem(MakeA1Plant());
  const a1::A1Parameters a1;
  const std::array<double, 3> extended{0.0, 0.6, -1.2};
  const VectorXd q_des = a1.AllLegs(extended);
  auto* pd = builder.AddSystem(
      std::make_unique<JointPdController>(plant->joint_state_layout(), VectorXd::Constant(12, 60.0),
                                          VectorXd::Constant(12, 1.5), 1e-4));
  auto* q_source = builder.AddSystem(std::make_unique<ConstantVectorSource>(q_des));
  auto* zero = builder.AddSystem(std::make_unique<ConstantVectorSource>(VectorXd::Zero(12)));
  builder.Connect(q_source->get_output_port(0), pd->GetInputPort("q_des"));
  builder.Connect(zero->get_output_port(0), pd->GetInputPort("v_des"));
  builder.Connect(zero->get_output_port(0), pd->GetInputPort("tau_ff"));
  builder.Connect(plant->GetOutputPort("state"), pd->GetInputPort("state"));
  builder.Connect(pd->GetOutputPort("tau"), plant->GetInputPort("tau"));
  auto diagram = builder.Build();

  Simulator simulator(*diagram);
  simulator.set_integrator(MakePlantIntegrator());
  Context& root = simulator.get_mutable_context();
  Context& plant_context = diagram->GetMutableSubsystemContext(*plant, &root);
  VectorXd q = A1RestingConfiguration(*plant, extended, 0.0);
  q[2] += 2.0;
  plant->SetDefaultState(&plant_context, q, VectorXd::Zero(18));

  double lowest_center = 1e9;
  double largest_normal_force = 0.0;
  double impact_speed = 0.0;
  long samples = 0;
  const auto& results_port = plant->GetOutputPort("contact_results");
  simulator.set_monitor([&](const Context& context) {
    const Context& pc = diagram->GetSubsystemContext(*plant, context);
    const auto& results = results_port.Eval<PlantContactResults>(pc);
    const VectorXd& state = plant->GetOutputPort("state").EvalVector(pc);
    for (const PlantContactPoint& point : plant->contact_points()) {
      if (point.foot < 0) continue;
      const std::size_t k = &point - plant->contact_points().data();
      // The force acts at centre − r·n; the centre is that point + r·n.
      const double center_z = results.point[k].z() + point.radius * results.normal[k].z();
      lowest_center = std::min(lowest_center, center_z);
      largest_normal_force = std::max(largest_normal_force, results.force[k].z());
    }
    if (largest_normal_force == 0.0) impact_speed = std::max(impact_speed, -state[19 + 2]);
    ++samples;
    return MonitorResult::Continue();
  });
  simulator.AdvanceTo(1.0);
  EXPECT_GE(samples, 10000);
  EXPECT_GT(impact_speed, 6.0);  // about sqrt(2 g 2 m) = 6.26 m/s (base-frame z ≈ world z here)
  EXPECT_GT(largest_normal_force, 100.0);
  EXPECT_GT(lowest_center, -0.003);
}

}  // namespace
}  // namespace caper
