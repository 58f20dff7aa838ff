#include "mass_spring_damper_diagram.h"

#include "discrete_pd_controller.h"
#include "framework/core/diagram_builder.h"
#include "framework/primitives/constant_vector_source.h"
#include "framework/primitives/vector_log_sink.h"
#include "mass_spring_damper.h"

namespace caper::examples {

std::unique_ptr<Diagram> BuildMassSpringDamperDiagram(const MassSpringDamperSetup& s) {
  DiagramBuilder builder("mass_spring_damper");
  auto* plant = builder.AddNamedSystem(
      "plant", std::make_unique<MassSpringDamper>(s.mass, s.stiffness, s.damping));
  auto* outer = builder.AddNamedSystem(
      "outer_pd",
      std::make_unique<DiscretePdController>(s.outer_period, s.outer_kp, s.outer_kd, s.setpoint));
  auto* inner = builder.AddNamedSystem(
      "inner_pd",
      std::make_unique<DiscretePdController>(s.inner_period, s.inner_kp, s.inner_kd, s.setpoint));
  auto* zero = builder.AddNamedSystem(
      "zero_feedforward", std::make_unique<ConstantVectorSource>(Eigen::VectorXd::Zero(1)));
  auto* log = builder.AddNamedSystem(
      "log", std::make_unique<VectorLogSink>(2, s.log_period, s.log_reserve));
  builder.Connect(plant->GetOutputPort("state"), outer->GetInputPort("state"));
  builder.Connect(plant->GetOutputPort("state"), inner->GetInputPort("state"));
  builder.Connect(zero->GetOutputPort("y"), outer->GetInputPort("feedforward"));
  builder.Connect(outer->GetOutputPort("force"), inner->GetInputPort("feedforward"));
  builder.Connect(inner->GetOutputPort("force"), plant->GetInputPort("force"));
  builder.Connect(plant->GetOutputPort("state"), log->GetInputPort("u"));
  builder.ExportOutput(plant->GetOutputPort("state"));
  return builder.Build();
}

}  // namespace caper::examples
