#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace caper {

/// Samples of a vector signal over time, in the order they were taken.
class VectorLog {
 public:
  explicit VectorLog(int size = 0) : size_(size) {}
  // Copies keep the reserved room (a std::vector copy would not): contexts hold copies of the
  // log their sink declared.
  VectorLog(const VectorLog& other);
  VectorLog& operator=(const VectorLog& other);
  VectorLog(VectorLog&&) = default;
  VectorLog& operator=(VectorLog&&) = default;

  int size() const { return size_; }
  int num_samples() const { return static_cast<int>(times_.size()); }
  /// Preallocates room for `samples`, so that logging does not allocate while it fits.
  void Reserve(int samples);
  void Append(double time, const Eigen::VectorXd& value);
  void Clear();

  const std::vector<double>& times() const { return times_; }
  double time(int sample) const { return times_[sample]; }
  /// Sample i's value.
  Eigen::Map<const Eigen::VectorXd> value(int sample) const {
    return Eigen::Map<const Eigen::VectorXd>(data_.data() + static_cast<size_t>(sample) * size_,
                                             size_);
  }
  /// All samples, one column each.
  Eigen::Map<const Eigen::MatrixXd> values() const {
    return Eigen::Map<const Eigen::MatrixXd>(data_.data(), size_, num_samples());
  }

  /// Writes `t,<names...>` then one row per sample, full precision. Column names default to
  /// u0, u1, ... Throws std::runtime_error naming the file if it cannot be written, and
  /// std::invalid_argument if the number of names is wrong.
  void WriteCsv(const std::string& path, const std::vector<std::string>& names = {}) const;

 private:
  int size_;
  int reserved_ = 0;
  std::vector<double> times_;
  std::vector<double> data_;
};

}  // namespace caper
