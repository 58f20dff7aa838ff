#pragma once

#include <mutex>
#include <optional>
#include <string>

#include "systems/planners/plan_cache.h"

namespace caper::cli {

/// The plan cache of a run folder: srb_plan.json and joint_plan.json (with joint_plan.csv, what
/// the report draws), each holding its plan and the key it was made under (`cache_key`). Find
/// answers only when the file's key is the one asked for and its plan succeeded; every write is
/// atomic (WriteFileAtomically), so a run killed mid-write or two runs into one folder never
/// leave a plan that a later run would reuse: a file holds one whole plan with its own key, and
/// the joint plan's key covers the SRB plan it was made from. Store writes failed plans too, so
/// that the folder shows what failed. It also remembers the plans last found or stored.
class RunFolderPlanCache final : public PlanCache {
 public:
  /// `reuse` false: Find never answers (a run that must solve again); Store still writes.
  RunFolderPlanCache(std::string dir, bool reuse);

  std::optional<opt::SrbPlan> FindSrbPlan(const std::string& key) override;
  std::optional<opt::JointPlan> FindJointPlan(const std::string& key) override;
  void StoreSrbPlan(const std::string& key, const opt::SrbPlan& plan) override;
  void StoreJointPlan(const std::string& key, const opt::JointPlan& plan) override;

  /// The plans last found or stored in this run (std::nullopt before).
  std::optional<opt::SrbPlan> last_srb_plan() const;
  std::optional<opt::JointPlan> last_joint_plan() const;

  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  bool reuse_;
  mutable std::mutex mutex_;
  std::optional<opt::SrbPlan> last_srb_;
  std::optional<opt::JointPlan> last_joint_;
};

}  // namespace caper::cli
