// A main() for the fuzz targets where libFuzzer is not used (GCC, the default and slow test runs):
//   fuzz_TARGET [--runs N] [--seed S] [--max-len BYTES] CORPUS...
// runs every file of the CORPUS folders (or files), then N inputs made from them by seeded random
// mutations: bit flips, random, inserted, deleted and repeated bytes, tokens of the formats
// (brackets, quotes, tags, numbers like nan or 1e308) and splices of two corpus files. Unlike
// libFuzzer it is not guided by coverage, so it explores less per input; it needs no clang and
// runs in the ordinary build, under the sanitizers too (scripts/test --sanitize). An input that
// throws what the target does not accept, or takes over 10 s, is written to fuzz-failure-<n> in
// the working folder and the driver exits 1; each input is written to fuzz_TARGET.current-input
// before it runs, so that a crash or a sanitizer's abort leaves the input that caused it.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "test/fuzz/fuzz_target.h"

namespace {

using Bytes = std::string;

const char* const kTokens[] = {"{",   "}",    "[",     "]",  ":",  ",",       "\n",   "- ",
                               "\"",  "'",    "<",     ">",  "</", "/>",      "=",    "nan",
                               "inf", "-inf", "1e308", "-1", "0",  "1e-320",  "&",    "*a",
                               "&a ", "!!",   "<<: ",  "#",  "\t", "\\u0000", "null", "true"};

Bytes Mutate(Bytes input, const std::vector<Bytes>& corpus, std::mt19937_64& rng,
             std::size_t max_len) {
  auto pick = [&](std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(rng() % n); };
  const int count = 1 + static_cast<int>(rng() % 8);
  for (int m = 0; m < count; ++m) {
    const std::size_t at = pick(input.size() + 1);
    switch (rng() % 7) {
      case 0:
        if (!input.empty()) input[pick(input.size())] ^= static_cast<char>(1u << (rng() % 8));
        break;
      case 1:
        if (!input.empty()) input[pick(input.size())] = static_cast<char>(rng());
        break;
      case 2:
        input.insert(at, 1, static_cast<char>(rng()));
        break;
      case 3:
        if (!input.empty()) input.erase(pick(input.size()), 1 + pick(16));
        break;
      case 4: {  // repeat a range (deep nesting, long lists)
        if (input.empty()) break;
        const std::size_t from = pick(input.size()), len = 1 + pick(32);
        const Bytes piece = input.substr(from, len);
        for (int k = 1 + static_cast<int>(rng() % 64); k > 0; --k) input.insert(at, piece);
        break;
      }
      case 5:
        input.insert(std::min(at, input.size()), kTokens[pick(std::size(kTokens))]);
        break;
      default: {  // splice with another corpus input
        const Bytes& other = corpus[pick(corpus.size())];
        const std::size_t from = pick(other.size());
        input = input.substr(0, at) + other.substr(from, pick(other.size() - from + 1));
      }
    }
    if (input.size() > max_len) input.resize(max_len);
  }
  return input;
}

// Where each input is written before it runs: after a crash or a sanitizer's abort, the input
// that caused it (the driver cannot catch those).
std::string g_current_path;

bool Run(const Bytes& input, long index) {
  std::ofstream(g_current_path, std::ios::binary | std::ios::trunc) << input;
  const auto start = std::chrono::steady_clock::now();
  const char* failure = nullptr;
  std::string what;
  try {
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
  } catch (const std::exception& e) {
    failure = "an exception the target does not accept";
    what = e.what();
  } catch (...) {
    failure = "a non-standard exception";
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (failure == nullptr && seconds > 10.0) failure = "over 10 s on one input";
  if (failure == nullptr) return true;
  const std::string file = "fuzz-failure-" + std::to_string(index);
  std::ofstream(file, std::ios::binary) << input;
  std::fprintf(stderr, "fuzz: input %ld (%zu bytes, written to %s): %s%s%s\n", index, input.size(),
               file.c_str(), failure, what.empty() ? "" : ": ", what.c_str());
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  long runs = 1000;
  std::uint64_t seed = 1;
  std::size_t max_len = 64 * 1024;
  std::vector<Bytes> corpus;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--runs" && i + 1 < argc) {
      runs = std::atol(argv[++i]);
    } else if (arg == "--seed" && i + 1 < argc) {
      seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (arg == "--max-len" && i + 1 < argc) {
      max_len = std::strtoull(argv[++i], nullptr, 10);
    } else {
      std::vector<std::filesystem::path> files;
      if (std::filesystem::is_directory(arg)) {
        for (const auto& entry : std::filesystem::directory_iterator(arg)) {
          if (entry.is_regular_file()) files.push_back(entry.path());
        }
      } else {
        files.emplace_back(arg);
      }
      std::sort(files.begin(), files.end());  // the same order, so the same mutants, everywhere
      for (const auto& file : files) {
        std::ifstream in(file, std::ios::binary);
        if (!in) {
          std::fprintf(stderr, "fuzz: %s: cannot be read\n", file.c_str());
          return 2;
        }
        corpus.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
      }
    }
  }
  if (corpus.empty()) {
    std::fprintf(stderr, "usage: %s [--runs N] [--seed S] [--max-len BYTES] CORPUS...\n", argv[0]);
    return 2;
  }
  g_current_path = std::filesystem::path(argv[0]).filename().string() + ".current-input";
  const auto start = std::chrono::steady_clock::now();
  long index = 0;
  for (const Bytes& input : corpus) {
    if (!Run(input, index++)) return 1;
  }
  std::mt19937_64 rng(seed);
  for (long r = 0; r < runs; ++r) {
    if (!Run(Mutate(corpus[rng() % corpus.size()], corpus, rng, max_len), index++)) return 1;
  }
  std::printf("fuzz: %zu corpus inputs and %ld mutants (seed %llu) in %.1f s, no failure\n",
              corpus.size(), runs, static_cast<unsigned long long>(seed),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return 0;
}
