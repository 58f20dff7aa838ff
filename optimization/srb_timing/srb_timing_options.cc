#include "optimization/srb_timing/srb_timing_options.h"

#include "models/a1/a1_parameters.h"
#include "models/a1/a1_srb_model.h"

namespace caper::opt {

SrbTimingOptions::SrbTimingOptions()
    : solver(DefaultSrbSolverOptions()),
      model(a1::MakeA1SrbModel()),
      foot_radius(a1::A1Parameters{}.foot_radius) {}

SolverOptions DefaultSrbSolverOptions() {
  SolverOptions options;
  options.tolerance = 1e-6;
  options.constraint_tolerance = 1e-6;
  options.max_iterations = 3000;
  options.string_options["mu_strategy"] = "adaptive";
  options.string_options["linear_solver"] = "mumps";
  options.double_options["constr_viol_tol"] = 1e-8;
  options.double_options["acceptable_tol"] = 1e-4;
  options.double_options["acceptable_constr_viol_tol"] = 1e-8;
  options.int_options["acceptable_iter"] = 10;
  return options;
}

std::vector<FootWorkspace> DefaultA1FootWorkspaces() {
  constexpr double kHipX = 0.1805;
  constexpr double kFootY = 0.047 + 0.0838;
  constexpr double kDepth = 0.20;
  constexpr double kRadius = 0.11;
  return {
      {"FR", Eigen::Vector3d(kHipX, -kFootY, -kDepth), kRadius},
      {"FL", Eigen::Vector3d(kHipX, kFootY, -kDepth), kRadius},
      {"RR", Eigen::Vector3d(-kHipX, -kFootY, -kDepth), kRadius},
      {"RL", Eigen::Vector3d(-kHipX, kFootY, -kDepth), kRadius},
  };
}

}  // namespace caper::opt
