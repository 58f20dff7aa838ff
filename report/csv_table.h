#pragma once

#include <string>
#include <unordered_map>
#include <vector>

namespace caper::report {

/// A comma-separated table read whole into memory: the first row names the columns, every other row
/// holds one number per column ("nan" and "inf" are numbers; an empty cell is not). Columns are
/// looked up by name, so extra columns and a different order are accepted.
///
/// Throws ReportInputError (one line naming the file, and the line and column where it applies) if
/// the file cannot be read, has no header, repeats a column name, has a row with a different number
/// of cells than the header, or has a cell that is not a number.
class CsvTable {
 public:
  static CsvTable Read(const std::string& path);

  const std::string& path() const { return path_; }
  const std::vector<std::string>& header() const { return header_; }
  int rows() const { return columns_.empty() ? 0 : static_cast<int>(columns_[0].size()); }
  bool Has(const std::string& name) const { return index_.count(name) != 0; }

  /// The column named `name`. Throws ReportInputError "<path>: no column '<name>' ..." otherwise.
  const std::vector<double>& Column(const std::string& name) const;

  /// Throws ReportInputError naming the first of `names` that is not a column.
  void Require(const std::vector<std::string>& names) const;

 private:
  std::string path_;
  std::vector<std::string> header_;
  std::vector<std::vector<double>> columns_;
  std::unordered_map<std::string, int> index_;
};

}  // namespace caper::report
