#pragma once

#include <cstdio>
#include <string>

namespace caper::math {

/// `value` in fixed-point notation with `digits` decimals ("%.*f"), as the tables, reports and
/// error messages print numbers.
inline std::string FormatFixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", digits, value);
  return text;
}

}  // namespace caper::math
