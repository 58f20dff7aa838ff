#pragma once

// Test support: decodes an 8-bit RGB/RGBA PNG (what gnuplot's pngcairo and Chromium write) with
// zlib, to check that an image has content, not only that a file exists.

#include <string>

namespace caper::report::testing {

struct PngStats {
  bool ok = false;
  std::string error;
  int width = 0;
  int height = 0;
  double ink_fraction = 0;  ///< pixels that differ from the top-left (background) pixel
  int distinct_colors = 0;  ///< distinct RGB values, counted up to 4096
};

PngStats AnalyzePng(const std::string& path);

}  // namespace caper::report::testing
