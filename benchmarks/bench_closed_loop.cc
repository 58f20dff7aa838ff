// The Fig. 2 closed loop's speed: one task planned once (through the pipeline's planners and a
// memory plan cache), then its closed loop simulated with each plant integrator, `--repeat`
// times, interleaved. Prints per integrator the median wall time, the real-time factor
// (simulated / wall seconds), the plant derivative evaluations per simulated second and the
// landing (COM error), so that a faster integrator is also seen to land the same.
//
//   bench_closed_loop [TASK] [--repeat N] [--integrator NAME]
//     TASK: a built-in name or a YAML file (default lateral_jump); N runs of each (default 3);
//     NAME: one integrator only (PlantIntegratorName), default every one

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "optimization/jump_task/jump_task_loader.h"
#include "systems/pipeline/jump_simulation.h"
#include "systems/planners/plan_cache.h"

int main(int argc, char** argv) {
  using namespace caper;
  std::string task_name = "lateral_jump";
  int repeat = 3;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--integrator") == 0 && i + 1 < argc) {
      only = argv[++i];
    } else {
      task_name = argv[i];
    }
  }
  try {
    const opt::JumpTask task = opt::LoadTask(task_name);
    JumpSimulationOptions options;
    options.pipeline.plan_cache = std::make_shared<MemoryPlanCache>();
    {
      JumpSimulation plan(task, options);
      plan.joint_plan();  // plans once; every run below answers from the cache
    }
    std::vector<PlantIntegrator> kinds;
    for (const PlantIntegrator kind : AllPlantIntegrators()) {
      if (only.empty() || PlantIntegratorName(kind) == only) kinds.push_back(kind);
    }
    if (kinds.empty())
      throw std::invalid_argument("--integrator: unknown integrator '" + only + "'");
    std::vector<std::vector<double>> wall(kinds.size());
    std::vector<double> simulated(kinds.size()), evaluations(kinds.size()), steps(kinds.size()),
        error(kinds.size());
    for (int r = 0; r < repeat; ++r) {
      for (std::size_t k = 0; k < kinds.size(); ++k) {
        options.integrator = kinds[k];
        JumpSimulation jump(task, options);
        const JumpSimulationResult result = jump.Run();
        wall[k].push_back(result.outcome.wall_time_s);
        simulated[k] = result.outcome.simulated_time_s;
        const IntegratorStatistics& stats = jump.simulator().get_integrator().statistics();
        evaluations[k] = static_cast<double>(stats.derivative_evaluations);
        steps[k] = static_cast<double>(stats.steps);
        error[k] = result.outcome.success ? result.outcome.final_position_error_m : -1.0;
      }
    }
    std::printf("task %s, %d runs each (median wall time)\n", task.name.c_str(), repeat);
    std::printf("%-18s %9s %9s %8s %14s %14s %s\n", "integrator", "sim (s)", "wall (s)", "RTF",
                "evals/sim s", "steps/sim s", "COM error (m; -1: failed)");
    for (std::size_t k = 0; k < kinds.size(); ++k) {
      std::vector<double> w = wall[k];
      std::sort(w.begin(), w.end());
      const double median = w[w.size() / 2];
      std::printf("%-18s %9.3f %9.3f %8.2f %14.0f %14.0f %.4f\n",
                  PlantIntegratorName(kinds[k]).c_str(), simulated[k], median,
                  simulated[k] / median, evaluations[k] / simulated[k], steps[k] / simulated[k],
                  error[k]);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_closed_loop: %s\n", e.what());
    return 1;
  }
}
