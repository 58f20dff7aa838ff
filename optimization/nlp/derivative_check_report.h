#pragma once

#include <string>
#include <vector>

namespace caper::opt {

/// The worst disagreement between one block's derivative and central finite differences.
/// The relative error is |analytic - fd| / max(1, |fd|); an entry missing from the declared
/// pattern counts as analytic 0.
struct DerivativeCheckEntry {
  std::string block;  // constraint set / cost term name, or "program"
  std::string kind;   // "jacobian", "gradient", "hessian"
  double max_abs_error = 0.0;
  double max_rel_error = 0.0;
  int row = -1;  // where the worst relative error is (block-local indices)
  int col = -1;
  double analytic = 0.0;
  double finite_difference = 0.0;
};

struct DerivativeCheckReport {
  std::vector<DerivativeCheckEntry> entries;

  /// Largest relative error over all entries (0 if none).
  double max_rel_error() const;
  /// The entry with the largest relative error, or nullptr if there are none.
  const DerivativeCheckEntry* Worst() const;
  /// Every entry's relative error is at most tolerance.
  bool Passed(double tolerance) const;
  /// One line per entry: "block kind: abs ..., rel ... at (row, col)".
  std::string ToString() const;
};

}  // namespace caper::opt
