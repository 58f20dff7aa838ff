#include "framework/primitives/vector_log.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "framework/common/atomic_file.h"

namespace caper {

VectorLog::VectorLog(const VectorLog& other) : size_(other.size_) { *this = other; }

VectorLog& VectorLog::operator=(const VectorLog& other) {
  if (this == &other) return *this;
  size_ = other.size_;
  Reserve(other.reserved_);
  times_ = other.times_;
  data_ = other.data_;
  return *this;
}

void VectorLog::Reserve(int samples) {
  reserved_ = std::max(reserved_, samples);
  times_.reserve(samples);
  data_.reserve(static_cast<size_t>(samples) * size_);
}

void VectorLog::Append(double time, const Eigen::VectorXd& value) {
  if (value.size() != size_) {
    throw std::invalid_argument("VectorLog: a sample of size " + std::to_string(value.size()) +
                                " in a log of size " + std::to_string(size_));
  }
  times_.push_back(time);
  data_.insert(data_.end(), value.data(), value.data() + size_);
}

void VectorLog::Clear() {
  times_.clear();
  data_.clear();
}

void VectorLog::WriteCsv(const std::string& path, const std::vector<std::string>& names) const {
  if (!names.empty() && static_cast<int>(names.size()) != size_) {
    throw std::invalid_argument("VectorLog::WriteCsv: " + std::to_string(names.size()) +
                                " column names for a log of size " + std::to_string(size_));
  }
  std::string text = "t";
  char cell[32];
  for (int i = 0; i < size_; ++i) {
    text += "," + (names.empty() ? "u" + std::to_string(i) : names[i]);
  }
  text += '\n';
  for (int k = 0; k < num_samples(); ++k) {
    std::snprintf(cell, sizeof(cell), "%.17g", times_[k]);
    text += cell;
    for (int i = 0; i < size_; ++i) {
      std::snprintf(cell, sizeof(cell), ",%.17g", data_[k * size_ + i]);
      text += cell;
    }
    text += '\n';
  }
  WriteFileAtomically(path, text);  // throws std::runtime_error naming the path
}

}  // namespace caper
