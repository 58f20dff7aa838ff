// A user's own diagram: the paper's Fig. 2 for one jump, built from the planner blocks to the
// plant with AddJumpPipeline, with one block swapped: the landing QP replaced by a plain
// posture-holding joint PD (the landing ablation's PosturePdController; any block with the ports
// `state`, `contact`, `q_des` -> `tau` fits). Runs the closed loop and prints the landing.
//
//   custom_jump_diagram [TASK]   (a built-in task name or a YAML file; default: lateral_jump)
//
// The planners run inside the diagram: the first evaluation of `joint_plan` solves both
// optimizations (solve times: benchmarks/RESULTS.md, "The pipeline in closed loop").

#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include "framework/core/diagram_builder.h"
#include "framework/math/so3.h"
#include "framework/simulator/simulator.h"
#include "optimization/jump_task/jump_task_loader.h"
#include "systems/controllers/posture_pd_controller.h"
#include "systems/pipeline/jump_pipeline.h"
#include "systems/plant/plant_integrator.h"

int main(int argc, char** argv) {
  using namespace caper;
  try {
    const opt::JumpTask task = opt::LoadTask(argc > 1 ? argv[1] : "lateral_jump");

    DiagramBuilder builder("custom_jump");
    JumpPipelineBlocks blocks;
    // The one swapped block.
    blocks.landing_controller = std::make_unique<PosturePdController>(
        JointStateLayout::FloatingBase(12), 4, /*kp=*/40.0, /*kd=*/1.0);
    const JumpPipeline pipeline = AddJumpPipeline(&builder, task, std::move(blocks));
    const std::unique_ptr<Diagram> diagram = builder.Build();

    Simulator simulator(*diagram);
    simulator.set_integrator(MakePlantIntegrator());
    std::printf("optimizing %s (SRB timing, then full body) ...\n", task.name.c_str());
    SetJumpInitialState(*diagram, pipeline, &simulator.get_mutable_context());
    simulator.AdvanceTo(2.0);

    const Context& plant = diagram->GetSubsystemContext(*pipeline.plant, simulator.get_context());
    const Eigen::VectorXd x = pipeline.plant->GetOutputPort("state").EvalVector(plant);
    const Eigen::Matrix3d r = math::QuaternionToRotation(x.segment<4>(3));
    std::printf("at t = 2 s: base (%.3f, %.3f, %.3f) m, tilt %.1f deg; task target (%.3f, %.3f)\n",
                x[0], x[1], x[2], std::acos(std::clamp(r(2, 2), -1.0, 1.0)) * 180.0 / M_PI,
                task.target_position.x(), task.target_position.y());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "custom_jump_diagram: %s\n", e.what());
    return 1;
  }
}
