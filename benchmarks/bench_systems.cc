// systems benchmarks.
//
// BM_DropAndLand/<integrator>: the A1 plant dropped from 0.4 m (feet 0.4 m above the ground) onto
// flat ground, 2 s of simulated time, under a closed loop with the real rates: a JointPdController
// at 10 kHz holding the crouch posture (constant q_des, v_des = 0) and a 1 kHz ZeroOrderHold
// feeding its tau_ff (zero, from a constant source). The landing QP controller is not used (it is
// another block). Counters: rtf = simulated seconds per CPU second (real-time factor),
// evals_per_sim_s = plant derivative evaluations per simulated second, restarts = integrator
// re-initializations, final_z = base height at the end (the outcome, to compare integrators).
//
// BM_PlantDerivatives: one evaluation of the plant's time derivatives (kinematics, 16 contact
// points against the terrain, joint torque law, ABA with external forces), A1 standing on 4 feet.
// BM_AbaOnly: the bare ABA at the same state, for reference.

#include <array>
#include <memory>

#include <benchmark/benchmark.h>

#include "framework/core/diagram_builder.h"
#include "framework/primitives/constant_vector_source.h"
#include "framework/primitives/zero_order_hold.h"
#include "framework/simulator/simulator.h"
#include "models/multibody/aba.h"
#include "systems/controllers/joint_pd_controller.h"
#include "systems/plant/a1_plant.h"
#include "systems/plant/plant_integrator.h"

namespace caper {
namespace {

using Eigen::VectorXd;

struct DropDiagram {
  std::unique_ptr<Diagram> diagram;
  MultibodyPlant* plant = nullptr;
};

DropDiagram BuildDropDiagram() {
  DiagramBuilder builder("drop_and_land");
  DropDiagram out;
  out.plant = builder.AddSystem(MakeA1Plant());
  const a1::A1Parameters a1;
  auto* pd = builder.AddSystem(std::make_unique<JointPdController>(
      out.plant->joint_state_layout(), VectorXd::Constant(12, 60.0), VectorXd::Constant(12, 1.5),
      1e-4));
  auto* hold = builder.AddSystem(std::make_unique<ZeroOrderHold>(1e-3, 12));
  auto* q_des = builder.AddSystem(
      std::make_unique<ConstantVectorSource>(VectorXd(a1.AllLegs(a1.crouch_leg_pose))));
  auto* zero = builder.AddSystem(std::make_unique<ConstantVectorSource>(VectorXd::Zero(12)));
  builder.Connect(zero->get_output_port(0), hold->GetInputPort("u"));
  builder.Connect(hold->GetOutputPort("y"), pd->GetInputPort("tau_ff"));
  builder.Connect(q_des->get_output_port(0), pd->GetInputPort("q_des"));
  builder.Connect(zero->get_output_port(0), pd->GetInputPort("v_des"));
  builder.Connect(out.plant->GetOutputPort("state"), pd->GetInputPort("state"));
  builder.Connect(pd->GetOutputPort("tau"), out.plant->GetInputPort("tau"));
  out.diagram = builder.Build();
  return out;
}

void BM_DropAndLand(benchmark::State& state) {
  const auto kind = static_cast<PlantIntegrator>(state.range(0));
  state.SetLabel(PlantIntegratorName(kind));
  const DropDiagram drop = BuildDropDiagram();
  const a1::A1Parameters a1;
  constexpr double kDuration = 2.0;
  long evaluations = 0, restarts = 0;
  double final_z = 0.0;
  for (auto _ : state) {
    Simulator simulator(*drop.diagram);
    simulator.set_integrator(MakePlantIntegrator(kind));
    Context& plant_context =
        drop.diagram->GetMutableSubsystemContext(*drop.plant, &simulator.get_mutable_context());
    VectorXd q = A1RestingConfiguration(*drop.plant, a1.crouch_leg_pose, 0.4);
    drop.plant->SetDefaultState(&plant_context, q, VectorXd::Zero(18));
    simulator.AdvanceTo(kDuration);
    evaluations += simulator.get_integrator().statistics().derivative_evaluations;
    restarts += simulator.get_integrator().statistics().reinitializations;
    final_z = drop.plant->GetOutputPort("state").EvalVector(plant_context)[2];
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["rtf"] = benchmark::Counter(kDuration * n, benchmark::Counter::kIsRate);
  state.counters["evals_per_sim_s"] = static_cast<double>(evaluations) / (n * kDuration);
  state.counters["restarts"] = static_cast<double>(restarts) / n;
  state.counters["final_z"] = final_z;
}
BENCHMARK(BM_DropAndLand)
    ->Arg(static_cast<int>(PlantIntegrator::kArkodeExplicit))
    ->Arg(static_cast<int>(PlantIntegrator::kArkodeExplicitMaxStep))
    ->Arg(static_cast<int>(PlantIntegrator::kCvodeBdf))
    ->Arg(static_cast<int>(PlantIntegrator::kRk4))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

void BM_PlantDerivatives(benchmark::State& state) {
  const std::unique_ptr<MultibodyPlant> plant = MakeA1Plant();
  std::unique_ptr<Context> context = plant->CreateDefaultContext();
  plant->get_input_port(0).FixValue(context.get(), VectorXd::Constant(12, 1.0));
  const a1::A1Parameters a1;
  const VectorXd q = A1RestingConfiguration(*plant, a1.standing_leg_pose, 0.0);
  VectorXd v = VectorXd::Constant(18, 0.05);
  plant->SetDefaultState(context.get(), q, v);
  VectorXd xdot(37);
  for (auto _ : state) {
    plant->CalcTimeDerivatives(*context, xdot);
    benchmark::DoNotOptimize(xdot.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_PlantDerivatives);

void BM_AbaOnly(benchmark::State& state) {
  const std::unique_ptr<MultibodyPlant> plant = MakeA1Plant();
  const multibody::Model& model = plant->model();
  multibody::Data data(model);
  const a1::A1Parameters a1;
  const VectorXd q = A1RestingConfiguration(*plant, a1.standing_leg_pose, 0.0);
  const VectorXd v = VectorXd::Constant(18, 0.05);
  const VectorXd tau = VectorXd::Constant(18, 1.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(multibody::Aba(model, data, q, v, tau).data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_AbaOnly);

}  // namespace
}  // namespace caper

BENCHMARK_MAIN();
