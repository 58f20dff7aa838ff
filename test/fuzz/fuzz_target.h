#pragma once

// A fuzz target is one function, LLVMFuzzerTestOneInput, built either with libFuzzer (clang,
// -fsanitize=fuzzer: coverage-guided, scripts/fuzz) or with fuzz_driver.cc (any compiler: the
// committed corpus, then seeded random mutations of it; the default and slow test runs). A
// target returns normally on input it rejects the documented way and lets anything else escape:
// an undocumented exception, like a crash or a sanitizer finding, is a bug.

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
