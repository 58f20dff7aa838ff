#pragma once

#include <string>

#include "optimization/jump_task/jump_task.h"

namespace caper::opt {

/// The task as YAML in the loader's schema (jump_task_loader.h), every key written out, numbers
/// in their shortest exact form: ParseJumpTask of the text gives the same task (except `source`),
/// and writing that again gives the same text. The plan cache keys on it, so a task changed in
/// code is a different task even when it came from the same file.
std::string JumpTaskToYaml(const JumpTask& task);

}  // namespace caper::opt
