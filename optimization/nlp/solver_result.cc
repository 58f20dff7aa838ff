#include "optimization/nlp/solver_result.h"

namespace caper::opt {

const char* ToString(SolverStatus status) {
  switch (status) {
    case SolverStatus::kSolved:
      return "solved";
    case SolverStatus::kAcceptable:
      return "acceptable";
    case SolverStatus::kInfeasible:
      return "infeasible";
    case SolverStatus::kMaxIterations:
      return "max iterations";
    case SolverStatus::kMaxTime:
      return "max time";
    case SolverStatus::kUserStop:
      return "user stop";
    case SolverStatus::kNumericalFailure:
      return "numerical failure";
    case SolverStatus::kInvalidProblem:
      return "invalid problem";
  }
  return "unknown";
}

}  // namespace caper::opt
