#include "apps/caper/tasks_command.h"

#include <algorithm>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "optimization/jump_task/jump_task_loader.h"

namespace caper::cli {
namespace {

struct TasksOptions {
  bool json = false;
};

void Run(const TasksOptions& options) {
  struct Row {
    std::string name, description, path;
  };
  std::vector<Row> rows;
  for (const std::string& name : opt::BuiltinTaskNames()) {
    const std::string path = opt::BuiltinTaskPath(name);
    rows.push_back({name, opt::LoadJumpTask(path).description, path});
  }
  if (options.json) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const Row& r : rows) {
      out.push_back({{"name", r.name}, {"description", r.description}, {"path", r.path}});
    }
    std::cout << out.dump(2) << "\n";
    return;
  }
  size_t width = 0;
  for (const Row& r : rows) width = std::max(width, r.name.size());
  for (const Row& r : rows) {
    std::cout << r.name << std::string(width + 2 - r.name.size(), ' ') << r.description << "\n";
  }
}

}  // namespace

void AddTasksCommand(CLI::App& app) {
  auto options = std::make_shared<TasksOptions>();
  CLI::App* command = app.add_subcommand("tasks", "List the built-in jump tasks");
  command->add_flag("--json", options->json, "Print a JSON array of {name, description, path}");
  command->callback([options]() {
    try {
      Run(*options);
    } catch (const std::exception& e) {
      std::string message = e.what();
      std::replace(message.begin(), message.end(), '\n', ' ');
      std::cerr << "caper tasks: " << message << "\n";
      throw CLI::RuntimeError(2);
    }
  });
}

}  // namespace caper::cli
