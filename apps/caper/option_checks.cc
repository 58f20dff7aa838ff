#include "apps/caper/option_checks.h"

#include <cmath>
#include <string>

#include "optimization/jump_task/jump_task_validator.h"

namespace caper::cli {

CLI::Validator FiniteRange(double lo, double hi) {
  const std::string range =
      "[" + CLI::detail::to_string(lo) + ", " + CLI::detail::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](const std::string& text) -> std::string {
        double x = 0.0;
        if (!CLI::detail::lexical_cast(text, x) || !std::isfinite(x) || x < lo || x > hi) {
          return "Value " + text + " is not a number in " + range;
        }
        return "";
      },
      "FLOAT in " + range);
}

CLI::Validator KnotStepValidator() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        double dt = -1.0;
        if (!CLI::detail::lexical_cast(text, dt) || !(dt == 0.0 || opt::IsFullBodyKnotStep(dt))) {
          return "Value " + text + " is neither 0 (the task's steps) nor in " +
                 opt::FullBodyKnotStepRange();
        }
        return "";
      },
      "0 OR " + opt::FullBodyKnotStepRange());
}

}  // namespace caper::cli
