#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include "optimization/full_body/joint_plan.h"
#include "optimization/srb_timing/srb_plan.h"

namespace caper {

/// Where the planner blocks keep solved plans: a service they ask before solving and tell what
/// they solved. A key (plan_key.h) names everything a plan depends on: the task, the options,
/// the robot model, the input plan, the plan format and the version of the code; a plan is
/// reused only under exactly its key. Failed solves are stored too (so that a caller can report
/// them, e.g. `caper run` writing a failed plan into its run folder), but Find never returns one.
/// Implementations: MemoryPlanCache below, and the run folder's (apps/run_folder).
class PlanCache {
 public:
  virtual ~PlanCache() = default;
  /// The successful plan stored under `key`, if any.
  virtual std::optional<opt::SrbPlan> FindSrbPlan(const std::string& key) = 0;
  virtual std::optional<opt::JointPlan> FindJointPlan(const std::string& key) = 0;
  /// Records a solve under `key` (a failed one too).
  virtual void StoreSrbPlan(const std::string& key, const opt::SrbPlan& plan) = 0;
  virtual void StoreJointPlan(const std::string& key, const opt::JointPlan& plan) = 0;
};

/// A PlanCache in memory, for plans made once and used by many diagrams (robustness trials,
/// sweeps, tests). Thread-safe. It also keeps the plans last stored, failed or not, for a caller
/// that wants the last iterate of a failed solve. With a `backing` cache it asks that one too
/// when it has no plan, and stores into both.
class MemoryPlanCache final : public PlanCache {
 public:
  explicit MemoryPlanCache(std::shared_ptr<PlanCache> backing = nullptr)
      : backing_(std::move(backing)) {}

  std::optional<opt::SrbPlan> FindSrbPlan(const std::string& key) override;
  std::optional<opt::JointPlan> FindJointPlan(const std::string& key) override;
  void StoreSrbPlan(const std::string& key, const opt::SrbPlan& plan) override;
  void StoreJointPlan(const std::string& key, const opt::JointPlan& plan) override;

  /// The plans last stored (std::nullopt before the first).
  std::optional<opt::SrbPlan> last_srb_plan() const;
  std::optional<opt::JointPlan> last_joint_plan() const;
  /// How many Find calls found a plan, and how many plans were stored.
  int hits() const;
  int stores() const;

 private:
  std::shared_ptr<PlanCache> backing_;
  mutable std::mutex mutex_;
  std::map<std::string, opt::SrbPlan> srb_;
  std::map<std::string, opt::JointPlan> joint_;
  std::optional<opt::SrbPlan> last_srb_;
  std::optional<opt::JointPlan> last_joint_;
  int hits_ = 0;
  int stores_ = 0;
};

}  // namespace caper
