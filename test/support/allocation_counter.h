#pragma once

// Counts heap allocations, for the tests that check a hot path allocates nothing. malloc, calloc
// and realloc are interposed (forwarding to glibc's __libc_* functions), which catches operator new
// and Eigen's allocator alike. They are definitions with external linkage: include this header in
// exactly one source file of a test executable. Under AddressSanitizer, which owns malloc (an
// interposed one crashes its start-up), the count comes from its allocation hook instead.

#include <atomic>
#include <cstddef>

#if defined(__SANITIZE_ADDRESS__)
#define CAPER_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CAPER_TEST_ASAN 1
#endif
#endif

extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* __libc_calloc(std::size_t count, std::size_t size);
extern "C" void* __libc_realloc(void* pointer, std::size_t size);

namespace caper::test {
inline std::atomic<bool> g_counting_allocations{false};
inline std::atomic<long> g_allocations{0};

/// Counts the allocations made while it is alive (not nestable).
class AllocationCounter {
 public:
  AllocationCounter() {
    g_allocations = 0;
    g_counting_allocations = true;
  }
  ~AllocationCounter() { g_counting_allocations = false; }
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  long count() const { return g_allocations.load(); }
};
}  // namespace caper::test

#ifdef CAPER_TEST_ASAN
// The sanitizer runtime's hook (declared here: GCC does not install its sanitizer headers).
extern "C" int __sanitizer_install_malloc_and_free_hooks(
    void (*malloc_hook)(const volatile void*, std::size_t), void (*free_hook)(const volatile void*));

namespace caper::test {
inline void CountAllocation(const volatile void*, std::size_t) {
  if (g_counting_allocations.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
}
inline void IgnoreFree(const volatile void*) {}
inline const int g_hooks_installed =
    __sanitizer_install_malloc_and_free_hooks(CountAllocation, IgnoreFree);
}  // namespace caper::test
#else
extern "C" void* malloc(std::size_t size) {
  if (caper::test::g_counting_allocations.load(std::memory_order_relaxed)) {
    caper::test::g_allocations.fetch_add(1);
  }
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t count, std::size_t size) {
  if (caper::test::g_counting_allocations.load(std::memory_order_relaxed)) {
    caper::test::g_allocations.fetch_add(1);
  }
  return __libc_calloc(count, size);
}
extern "C" void* realloc(void* pointer, std::size_t size) {
  if (caper::test::g_counting_allocations.load(std::memory_order_relaxed)) {
    caper::test::g_allocations.fetch_add(1);
  }
  return __libc_realloc(pointer, size);
}
#endif
