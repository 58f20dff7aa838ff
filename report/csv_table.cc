#include "report/csv_table.h"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "report/report_input_error.h"

namespace caper::report {
namespace {

// Splits one line at commas, dropping a trailing carriage return and surrounding spaces.
std::vector<std::string> SplitCells(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string cell =
        line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t first = cell.find_first_not_of(" \t");
    const std::size_t last = cell.find_last_not_of(" \t");
    cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

}  // namespace

CsvTable CsvTable::Read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ReportInputError(path + ": cannot be read");
  CsvTable table;
  table.path_ = path;
  std::string line;
  if (!std::getline(in, line) || SplitCells(line).empty() || SplitCells(line)[0].empty()) {
    throw ReportInputError(path + ": no header row");
  }
  table.header_ = SplitCells(line);
  for (std::size_t c = 0; c < table.header_.size(); ++c) {
    const std::string& name = table.header_[c];
    if (name.empty()) {
      throw ReportInputError(path + ": column " + std::to_string(c + 1) + " has no name");
    }
    if (!table.index_.emplace(name, static_cast<int>(c)).second) {
      throw ReportInputError(path + ": column '" + name + "' appears twice in the header");
    }
  }
  table.columns_.assign(table.header_.size(), {});
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> cells = SplitCells(line);
    if (cells.size() != table.header_.size()) {
      throw ReportInputError(path + ":" + std::to_string(line_number) + ": " +
                             std::to_string(cells.size()) + " cells, the header has " +
                             std::to_string(table.header_.size()));
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const char* begin = cells[c].c_str();
      char* end = nullptr;
      errno = 0;
      const double value = std::strtod(begin, &end);
      if (cells[c].empty() || end == begin || *end != '\0') {
        throw ReportInputError(path + ":" + std::to_string(line_number) + ": column '" +
                               table.header_[c] + "': '" + cells[c] + "' is not a number");
      }
      table.columns_[c].push_back(value);
    }
  }
  return table;
}

const std::vector<double>& CsvTable::Column(const std::string& name) const {
  const auto it = index_.find(name);
  if (it == index_.end()) {
    std::ostringstream header;
    for (std::size_t c = 0; c < header_.size() && c < 8; ++c)
      header << (c ? "," : "") << header_[c];
    if (header_.size() > 8) header << ",...";
    throw ReportInputError(path_ + ": no column '" + name + "' in the header (" + header.str() +
                           ")");
  }
  return columns_[it->second];
}

void CsvTable::Require(const std::vector<std::string>& names) const {
  for (const std::string& name : names) Column(name);
}

}  // namespace caper::report
