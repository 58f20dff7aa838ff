#include "apps/caper/model_command.h"

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/multibody/aba.h"
#include "models/multibody/center_of_mass.h"
#include "models/multibody/configuration.h"
#include "models/multibody/crba.h"
#include "models/multibody/kinematics.h"
#include "models/multibody/rnea.h"
#include "models/multibody/urdf_parser.h"

namespace caper::cli {
namespace {

namespace mb = caper::multibody;

struct ModelOptions {
  std::string urdf;
  bool json = false;
  bool fixed_base = false;
  std::string q, v, tau;
};

constexpr double kMaxMagnitude = 1e6;

// "1,2.5,-3" -> vector of `expected` entries; throws naming the option.
Eigen::VectorXd ParseVector(const std::string& text, int expected, const std::string& option) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    std::size_t used = 0;
    double value = 0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
    if (used == 0 || used != item.size() || !std::isfinite(value)) {
      throw std::invalid_argument(option + ": '" + item + "' is not a number");
    }
    // Products of larger values overflow (a CoM of inf): no configuration or force is that big.
    if (std::abs(value) > kMaxMagnitude) {
      throw std::invalid_argument(option + ": '" + item + "' is beyond ±1e6");
    }
    values.push_back(value);
  }
  if (static_cast<int>(values.size()) != expected) {
    throw std::invalid_argument(option + ": expected " + std::to_string(expected) +
                                " values, got " + std::to_string(values.size()));
  }
  return Eigen::Map<Eigen::VectorXd>(values.data(), expected);
}

nlohmann::json ToJson(const Eigen::VectorXd& x) {
  return nlohmann::json(std::vector<double>(x.data(), x.data() + x.size()));
}

void Run(const ModelOptions& options) {
  mb::UrdfOptions urdf_options;
  urdf_options.floating_base = !options.fixed_base;
  const mb::Model model = mb::ModelFromUrdfFile(options.urdf, urdf_options);
  mb::Data data(model);

  Eigen::VectorXd q = mb::Neutral(model);
  if (!options.q.empty()) q = ParseVector(options.q, model.nq, "--q");
  for (int i = 1; i < model.njoints; ++i) {
    if (model.joint_type[i] != mb::JointType::kFree) continue;
    auto quat = q.segment<4>(model.idx_q[i] + 3);
    const double norm = quat.norm();
    if (std::abs(norm - 1.0) > 1e-3) {
      std::ostringstream os;
      os << "--q: base quaternion norm " << norm << " is not 1";
      throw std::invalid_argument(os.str());
    }
    quat /= norm;
  }
  const Eigen::VectorXd v =
      options.v.empty() ? Eigen::VectorXd::Zero(model.nv) : ParseVector(options.v, model.nv, "--v");
  const Eigen::VectorXd tau = options.tau.empty() ? Eigen::VectorXd::Zero(model.nv)
                                                  : ParseVector(options.tau, model.nv, "--tau");

  const Eigen::MatrixXd mass_matrix = mb::Crba(model, data, q);
  const Eigen::VectorXd bias = mb::NonLinearEffects(model, data, q, v);
  const Eigen::VectorXd gravity = mb::ComputeGeneralizedGravity(model, data, q);
  const Eigen::VectorXd qdd = mb::Aba(model, data, q, v, tau);
  const Eigen::Vector3d com = mb::CenterOfMass(model, data, q);
  mb::UpdateFramePlacements(model, data);

  nlohmann::json out;
  out["nq"] = model.nq;
  out["nv"] = model.nv;
  out["joint_names"] = model.ActuatedJointNames();
  out["total_mass"] = model.TotalMass();
  out["com"] = ToJson(com);
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < model.nv; ++r) rows.push_back(ToJson(mass_matrix.row(r).transpose()));
  out["mass_matrix"] = rows;
  out["bias"] = ToJson(bias);
  out["gravity"] = ToJson(gravity);
  out["aba"] = ToJson(qdd);
  nlohmann::json frames = nlohmann::json::object();
  for (std::size_t k = 0; k < model.frames.size(); ++k) {
    frames[model.frames[k].name] = ToJson(data.oMf[k].translation());
  }
  out["frames"] = frames;
  if (options.json) {
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::cout << "nq " << model.nq << ", nv " << model.nv << ", total mass " << model.TotalMass()
            << " kg, CoM " << com.transpose() << "\n";
  std::cout << "joints:";
  for (const std::string& name : model.ActuatedJointNames()) std::cout << " " << name;
  std::cout << "\n(use --json for all quantities)\n";
}

}  // namespace

void AddModelCommand(CLI::App& app) {
  auto options = std::make_shared<ModelOptions>();
  CLI::App* command = app.add_subcommand("model", "Dynamics quantities of a URDF at one state");
  command->add_option("URDF", options->urdf, "The robot's URDF file")->required();
  command->add_flag("--json", options->json, "Print a JSON object");
  command->add_flag("--fixed-base", options->fixed_base, "Weld the root link to the world");
  command->add_option("--q", options->q, "Configuration, comma-separated (nq values)");
  command->add_option("--v", options->v, "Velocity, comma-separated (nv values)");
  command->add_option("--tau", options->tau, "Generalized force, comma-separated (nv values)");
  command->callback([options]() {
    try {
      Run(*options);
    } catch (const std::exception& e) {
      std::string message = e.what();
      for (char& ch : message) {
        if (ch == '\n') ch = ' ';
      }
      std::cerr << "caper model: " << message << "\n";
      throw CLI::RuntimeError(2);
    }
  });
}

}  // namespace caper::cli
