#pragma once

#include <vector>

namespace caper::opt {

/// One structurally nonzero entry of a sparse matrix (0-based row and column).
struct Nonzero {
  int row = 0;
  int col = 0;
  bool operator==(const Nonzero&) const = default;
};

/// The declared nonzeros of a sparse matrix, in the order their values are written.
/// Duplicate entries are allowed and mean that their values add up.
using SparsityPattern = std::vector<Nonzero>;

}  // namespace caper::opt
