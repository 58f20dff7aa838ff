#pragma once

#include <optional>
#include <string>
#include <vector>

#include "optimization/jump_task/jump_task.h"

namespace caper::opt {

/// The first inconsistency found in a task: where (a key path of the YAML schema, e.g.
/// "schedule[1].knots", so that the loader can point at a line) and what.
struct JumpTaskProblem {
  std::string key;
  std::string message;
};

/// Checks what the optimizations assume of a task: a known robot and its feet, a name that is a
/// plain file name (the default output folder is out/<name>), distinct phase names, positive knots
/// and durations within the size limits below with consistent
/// bounds, total-time bounds reachable by the phase bounds, stance feet among `feet`, a schedule
/// that starts on the ground and ends in flight, μ > 0, ordered force bounds, boxes of positive
/// size, COM heights above the clearance, and (when foot workspaces are given) the start feet over
/// the surface under the start COM and the landing feet over the surface under the target COM.
std::optional<JumpTaskProblem> FindJumpTaskProblem(const JumpTask& task);

/// Size limits no real task comes near, checked before anything is allocated for it: a task file
/// of at most kMaxTaskFileBytes, any list in it of at most kMaxListLength items, at most
/// kMaxPhaseKnots SRB knots a phase and kMaxTotalTime s of jump.
inline constexpr long kMaxTaskFileBytes = 1 << 20;
inline constexpr int kMaxListLength = 1000;
inline constexpr int kMaxPhaseKnots = 1000;
inline constexpr double kMaxTotalTime = 10.0;

/// The robots caper has a model of ("a1"), and of each its feet (leg names) and actuated joints.
struct KnownRobot {
  std::string name;
  std::vector<std::string> feet;
  int actuated_joints = 0;
};
const std::vector<KnownRobot>& KnownRobots();

/// The full-body knot steps a task may ask for (full_body.dt, phase_dt), in s.
inline constexpr double kMinFullBodyKnotStep = 0.002;
inline constexpr double kMaxFullBodyKnotStep = 0.05;
inline bool IsFullBodyKnotStep(double step) {
  return step >= kMinFullBodyKnotStep && step <= kMaxFullBodyKnotStep;
}
/// That range as error messages write it: "[0.002, 0.05] s".
std::string FullBodyKnotStepRange();

/// The full-body knot step of each schedule phase: full_body.phase_dt where it names the phase,
/// full_body.dt elsewhere.
std::vector<double> FullBodyKnotSteps(const JumpTask& task);

/// Throws std::invalid_argument "<source>: <key>: <message>" on the first problem found.
void ValidateJumpTask(const JumpTask& task);

/// The index of the highest platform whose top face contains (x, y), or -1 for the ground.
int SurfaceIndexAt(const JumpTask& task, double x, double y);

/// The height of the terrain at (x, y): the top of SurfaceIndexAt's platform, or 0.
double TerrainHeightAt(const JumpTask& task, double x, double y);

}  // namespace caper::opt
