#pragma once

// Argument checks shared by the trajectory classes (internal).

#include <stdexcept>
#include <string>
#include <string_view>

#include <Eigen/Core>

namespace caper::math::internal {

/// Throws "<owner>: <name> has C columns but there are N breakpoints", "<owner>: <name> has no
/// rows" or "<owner>: <name> has a non-finite entry".
inline void CheckKnotMatrix(std::string_view owner, std::string_view name, const Eigen::MatrixXd& m,
                            int num_breaks) {
  const std::string prefix = std::string(owner) + ": " + std::string(name);
  if (m.cols() != num_breaks) {
    throw std::invalid_argument(prefix + " has " + std::to_string(m.cols()) +
                                " columns but there are " + std::to_string(num_breaks) +
                                " breakpoints");
  }
  if (m.rows() == 0) throw std::invalid_argument(prefix + " has no rows");
  if (!m.allFinite()) throw std::invalid_argument(prefix + " has a non-finite entry");
}

/// Throws "<owner>: output has size S but the trajectory has R rows".
inline void CheckOutputSize(std::string_view owner, Eigen::Index size, Eigen::Index rows) {
  if (size != rows) {
    throw std::invalid_argument(std::string(owner) + ": output has size " + std::to_string(size) +
                                " but the trajectory has " + std::to_string(rows) + " rows");
  }
}

}  // namespace caper::math::internal
