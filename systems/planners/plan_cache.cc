#include "systems/planners/plan_cache.h"

namespace caper {

std::optional<opt::SrbPlan> MemoryPlanCache::FindSrbPlan(const std::string& key) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = srb_.find(key);
    if (it != srb_.end() && it->second.ok()) {
      ++hits_;
      return it->second;
    }
  }
  if (!backing_) return std::nullopt;
  std::optional<opt::SrbPlan> plan = backing_->FindSrbPlan(key);
  const std::lock_guard<std::mutex> lock(mutex_);
  if (plan) {
    srb_[key] = *plan;
    ++hits_;
  }
  return plan;
}

std::optional<opt::JointPlan> MemoryPlanCache::FindJointPlan(const std::string& key) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = joint_.find(key);
    if (it != joint_.end() && it->second.ok()) {
      ++hits_;
      return it->second;
    }
  }
  if (!backing_) return std::nullopt;
  std::optional<opt::JointPlan> plan = backing_->FindJointPlan(key);
  const std::lock_guard<std::mutex> lock(mutex_);
  if (plan) {
    joint_[key] = *plan;
    ++hits_;
  }
  return plan;
}

void MemoryPlanCache::StoreSrbPlan(const std::string& key, const opt::SrbPlan& plan) {
  if (backing_) backing_->StoreSrbPlan(key, plan);
  const std::lock_guard<std::mutex> lock(mutex_);
  srb_[key] = plan;
  last_srb_ = plan;
  ++stores_;
}

void MemoryPlanCache::StoreJointPlan(const std::string& key, const opt::JointPlan& plan) {
  if (backing_) backing_->StoreJointPlan(key, plan);
  const std::lock_guard<std::mutex> lock(mutex_);
  joint_[key] = plan;
  last_joint_ = plan;
  ++stores_;
}

std::optional<opt::SrbPlan> MemoryPlanCache::last_srb_plan() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return last_srb_;
}

std::optional<opt::JointPlan> MemoryPlanCache::last_joint_plan() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return last_joint_;
}

int MemoryPlanCache::hits() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return hits_;
}

int MemoryPlanCache::stores() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return stores_;
}

}  // namespace caper
