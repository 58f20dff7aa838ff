#include "apps/run_folder/run_folder_plan_cache.h"

#include <cstdio>
#include <filesystem>
#include <utility>

#include "apps/run_folder/jump_run.h"
#include "optimization/plan_io/joint_plan_io.h"
#include "optimization/plan_io/json_io.h"
#include "optimization/plan_io/srb_plan_io.h"

namespace caper::cli {
namespace fs = std::filesystem;
namespace {

constexpr const char* kKey = "cache_key";

// The file's JSON if it exists and was written under `key`; a file that cannot be read is said
// on stderr (and solved again), a missing one is not.
std::optional<nlohmann::json> ReadKeyed(const fs::path& path, const std::string& key) {
  std::error_code error;
  if (!fs::exists(path, error)) return std::nullopt;
  try {
    nlohmann::json j = opt::ReadJsonFile(path.string());
    if (!j.is_object() || j.value(kKey, std::string()) != key) return std::nullopt;
    return j;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "caper: not using the saved plan (%s)\n", e.what());
    return std::nullopt;
  }
}

}  // namespace

RunFolderPlanCache::RunFolderPlanCache(std::string dir, bool reuse)
    : dir_(std::move(dir)), reuse_(reuse) {}

std::optional<opt::SrbPlan> RunFolderPlanCache::FindSrbPlan(const std::string& key) {
  if (!reuse_) return std::nullopt;
  const fs::path path = fs::path(dir_) / "srb_plan.json";
  const std::optional<nlohmann::json> j = ReadKeyed(path, key);
  if (!j) return std::nullopt;
  try {
    opt::SrbPlan plan = opt::SrbPlanFromJson(*j, path.string());
    if (!plan.ok()) return std::nullopt;
    const std::lock_guard<std::mutex> lock(mutex_);
    last_srb_ = plan;
    return plan;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "caper: not using the saved plan (%s)\n", e.what());
    return std::nullopt;
  }
}

std::optional<opt::JointPlan> RunFolderPlanCache::FindJointPlan(const std::string& key) {
  if (!reuse_) return std::nullopt;
  const fs::path path = fs::path(dir_) / "joint_plan.json";
  const std::optional<nlohmann::json> j = ReadKeyed(path, key);
  if (!j) return std::nullopt;
  try {
    opt::JointPlan plan = opt::JointPlanFromJson(*j, path.string());
    if (!plan.ok()) return std::nullopt;
    const std::lock_guard<std::mutex> lock(mutex_);
    last_joint_ = plan;
    return plan;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "caper: not using the saved plan (%s)\n", e.what());
    return std::nullopt;
  }
}

void RunFolderPlanCache::StoreSrbPlan(const std::string& key, const opt::SrbPlan& plan) {
  nlohmann::json j = opt::SrbPlanToJson(plan);
  j[kKey] = key;
  opt::WriteJsonFile(j, (fs::path(dir_) / "srb_plan.json").string());
  const std::lock_guard<std::mutex> lock(mutex_);
  last_srb_ = plan;
}

void RunFolderPlanCache::StoreJointPlan(const std::string& key, const opt::JointPlan& plan) {
  nlohmann::json j = opt::JointPlanToJson(plan);
  j[kKey] = key;
  opt::WriteJsonFile(j, (fs::path(dir_) / "joint_plan.json").string());
  if (plan.num_knots() > 0) WriteJointPlanCsv(dir_, plan);
  const std::lock_guard<std::mutex> lock(mutex_);
  last_joint_ = plan;
}

std::optional<opt::SrbPlan> RunFolderPlanCache::last_srb_plan() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return last_srb_;
}

std::optional<opt::JointPlan> RunFolderPlanCache::last_joint_plan() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return last_joint_;
}

}  // namespace caper::cli
