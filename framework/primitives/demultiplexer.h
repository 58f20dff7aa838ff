#pragma once

#include <vector>

#include "framework/core/leaf_system.h"

namespace caper {

/// Splits its input into consecutive pieces: u = [y0; y1; ...].
///
/// Ports: input `u` (vector, the sum of the sizes), outputs `y0`, `y1`, ... (vector, sizes as
/// given). Each output depends on the input only.
class Demultiplexer final : public LeafSystem {
 public:
  explicit Demultiplexer(std::vector<int> output_sizes);

 private:
  std::vector<int> sizes_;
  std::vector<int> offsets_;
};

}  // namespace caper
