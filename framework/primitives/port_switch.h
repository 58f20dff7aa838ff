#pragma once

#include <string>
#include <vector>

#include "framework/core/leaf_system.h"

namespace caper {

/// Passes one of N vector inputs to its output, chosen by a mode input: y = u_k with
/// k = round(mode[0]). Only the chosen input is evaluated.
///
/// Ports: inputs named by `input_names` (vector, size) and `mode` (vector, size 1); output `y`.
/// Throws: std::logic_error at evaluation when the mode is not one of 0..N-1, naming the system
/// and the value.
class PortSwitch final : public LeafSystem {
 public:
  PortSwitch(int size, std::vector<std::string> input_names);

  const InputPort& get_mode_input_port() const { return get_input_port(mode_port_); }

 private:
  void CalcOutput(const Context& context, Eigen::VectorXd* y) const;
  int mode_port_;
};

}  // namespace caper
