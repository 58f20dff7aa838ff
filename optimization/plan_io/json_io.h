#pragma once

// JSON helpers for the plan files (nlohmann): Eigen matrices as arrays of their columns (so a
// 3 × K trajectory reads as K points; doubles round-trip exactly), typed key lookup with errors
// that name the file and key, and whole-file read and write.

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "framework/common/atomic_file.h"

namespace caper::opt {

inline nlohmann::json MatrixToJson(const Eigen::MatrixXd& m) {
  nlohmann::json columns = nlohmann::json::array();
  for (Eigen::Index c = 0; c < m.cols(); ++c) {
    columns.push_back(std::vector<double>(m.col(c).data(), m.col(c).data() + m.rows()));
  }
  return columns;
}

/// Throws std::invalid_argument naming `where` if j is not an array of equally long numeric
/// arrays, or if `rows` >= 0 and the column length differs from it.
inline Eigen::MatrixXd MatrixFromJson(const nlohmann::json& j, const std::string& where,
                                      int rows = -1) {
  if (!j.is_array()) throw std::invalid_argument(where + ": expected an array of columns");
  Eigen::MatrixXd m;
  for (size_t c = 0; c < j.size(); ++c) {
    const nlohmann::json& column = j[c];
    if (!column.is_array())
      throw std::invalid_argument(where + ": column " + std::to_string(c) + " is not an array");
    if (c == 0) {
      if (rows >= 0 && static_cast<int>(column.size()) != rows) {
        throw std::invalid_argument(where + ": columns need " + std::to_string(rows) +
                                    " entries, not " + std::to_string(column.size()));
      }
      m.resize(static_cast<Eigen::Index>(column.size()), static_cast<Eigen::Index>(j.size()));
    } else if (static_cast<Eigen::Index>(column.size()) != m.rows()) {
      throw std::invalid_argument(where + ": column " + std::to_string(c) + " has " +
                                  std::to_string(column.size()) + " entries, not " +
                                  std::to_string(m.rows()));
    }
    for (size_t r = 0; r < column.size(); ++r) {
      if (!column[r].is_number()) {
        throw std::invalid_argument(where + ": entry (" + std::to_string(r) + ", " +
                                    std::to_string(c) + ") is not a number");
      }
      m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = column[r].get<double>();
    }
  }
  if (j.empty() && rows >= 0) m.resize(rows, 0);
  return m;
}

/// j[key] converted to T; throws std::invalid_argument "<source>: key '<key>' ..." if it is
/// missing or of another type.
template <typename T>
T JsonGet(const nlohmann::json& j, const std::string& key, const std::string& source) {
  if (!j.is_object() || !j.contains(key)) {
    throw std::invalid_argument(source + ": key '" + key + "' is missing");
  }
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument(source + ": key '" + key + "' has the wrong type");
  }
}

/// Writes j (nlohmann::json or ordered_json) to `path`, indented, atomically (a reader sees the
/// old file or the whole new one: WriteFileAtomically). Throws std::runtime_error naming the path.
template <class Json>
void WriteJsonFile(const Json& j, const std::string& path) {
  WriteFileAtomically(path, j.dump(1) + "\n");
}

inline nlohmann::json ReadJsonFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(path + ": not JSON (" + e.what() + ")");
  }
}

}  // namespace caper::opt
