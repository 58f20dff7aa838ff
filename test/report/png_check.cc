#include "test/report/png_check.h"

#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <set>
#include <vector>

namespace caper::report::testing {
namespace {

uint32_t Be32(const unsigned char* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}

int Paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : (pb <= pc ? b : c);
}

}  // namespace

PngStats AnalyzePng(const std::string& path) {
  PngStats stats;
  std::ifstream in(path, std::ios::binary);
  const std::vector<unsigned char> file((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  static const unsigned char kSignature[] = {137, 80, 78, 71, 13, 10, 26, 10};
  if (file.size() < 33 || !std::equal(kSignature, kSignature + 8, file.begin())) {
    stats.error = "not a PNG";
    return stats;
  }
  std::vector<unsigned char> idat;
  int channels = 0;
  for (std::size_t at = 8; at + 8 <= file.size();) {
    const uint32_t length = Be32(&file[at]);
    const std::string type(file.begin() + at + 4, file.begin() + at + 8);
    if (at + 12 + length > file.size()) break;
    const unsigned char* data = &file[at + 8];
    if (type == "IHDR") {
      stats.width = static_cast<int>(Be32(data));
      stats.height = static_cast<int>(Be32(data + 4));
      if (data[8] != 8 || (data[9] != 2 && data[9] != 6) || data[12] != 0) {
        stats.error = "unsupported PNG format (want 8-bit RGB or RGBA, not interlaced)";
        return stats;
      }
      channels = data[9] == 6 ? 4 : 3;
    } else if (type == "IDAT") {
      idat.insert(idat.end(), data, data + length);
    }
    at += 12 + length;
  }
  if (channels == 0 || stats.width <= 0 || stats.height <= 0) {
    stats.error = "no IHDR";
    return stats;
  }
  const std::size_t stride = static_cast<std::size_t>(stats.width) * channels;
  std::vector<unsigned char> raw((stride + 1) * stats.height);
  uLongf raw_size = raw.size();
  if (uncompress(raw.data(), &raw_size, idat.data(), idat.size()) != Z_OK ||
      raw_size != raw.size()) {
    stats.error = "IDAT does not inflate to the image size";
    return stats;
  }
  std::vector<unsigned char> pixels(stride * stats.height);
  for (int y = 0; y < stats.height; ++y) {
    const unsigned char filter = raw[y * (stride + 1)];
    const unsigned char* line = &raw[y * (stride + 1) + 1];
    unsigned char* out = &pixels[y * stride];
    const unsigned char* up = y > 0 ? &pixels[(y - 1) * stride] : nullptr;
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= static_cast<std::size_t>(channels) ? out[i - channels] : 0;
      const int b = up ? up[i] : 0;
      const int c = up && i >= static_cast<std::size_t>(channels) ? up[i - channels] : 0;
      int predictor = 0;
      switch (filter) {
        case 0:
          predictor = 0;
          break;
        case 1:
          predictor = a;
          break;
        case 2:
          predictor = b;
          break;
        case 3:
          predictor = (a + b) / 2;
          break;
        case 4:
          predictor = Paeth(a, b, c);
          break;
        default:
          stats.error = "bad filter";
          return stats;
      }
      out[i] = static_cast<unsigned char>(line[i] + predictor);
    }
  }
  std::set<uint32_t> colors;
  std::size_t ink = 0;
  const unsigned char* bg = pixels.data();
  for (std::size_t p = 0; p < pixels.size(); p += channels) {
    const uint32_t rgb =
        (uint32_t{pixels[p]} << 16) | (uint32_t{pixels[p + 1]} << 8) | pixels[p + 2];
    if (colors.size() < 4096) colors.insert(rgb);
    if (pixels[p] != bg[0] || pixels[p + 1] != bg[1] || pixels[p + 2] != bg[2]) ++ink;
  }
  stats.ink_fraction = static_cast<double>(ink) / (static_cast<double>(stats.width) * stats.height);
  stats.distinct_colors = static_cast<int>(colors.size());
  stats.ok = true;
  return stats;
}

}  // namespace caper::report::testing
