#include "framework/primitives/vector_log.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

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
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr) throw std::runtime_error("VectorLog::WriteCsv: cannot write '" + path + "'");
  std::fputs("t", file);
  for (int i = 0; i < size_; ++i) {
    std::fprintf(file, ",%s", names.empty() ? ("u" + std::to_string(i)).c_str() : names[i].c_str());
  }
  std::fputc('\n', file);
  for (int k = 0; k < num_samples(); ++k) {
    std::fprintf(file, "%.17g", times_[k]);
    for (int i = 0; i < size_; ++i) std::fprintf(file, ",%.17g", data_[k * size_ + i]);
    std::fputc('\n', file);
  }
  if (std::fclose(file) != 0) {
    throw std::runtime_error("VectorLog::WriteCsv: error writing '" + path + "'");
  }
}

}  // namespace caper
