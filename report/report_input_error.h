#pragma once

#include <stdexcept>

namespace caper::report {

/// Bad input in a run directory (a missing or garbled file, a wrong CSV header, a cell that is not
/// a number). The message is one line that names the file and, where it applies, the line and
/// column. `caper report` maps it to exit code 2.
class ReportInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace caper::report
