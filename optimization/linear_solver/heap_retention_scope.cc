#include "optimization/linear_solver/heap_retention_scope.h"

#include <mutex>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace caper::opt {
namespace {

std::mutex scope_mutex;
int scopes = 0;  // guarded by scope_mutex

#if defined(__GLIBC__)
constexpr int kDefaultMmapMax = 65536;             // glibc's DEFAULT_MMAP_MAX
constexpr int kDefaultTrimThreshold = 128 * 1024;  // glibc's DEFAULT_TRIM_THRESHOLD
constexpr int kNoTrim = 0x7fffffff;                // mallopt takes an int
#endif

}  // namespace

HeapRetentionScope::HeapRetentionScope() {
  std::lock_guard<std::mutex> lock(scope_mutex);
  if (scopes++ == 0) {
#if defined(__GLIBC__)
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, kNoTrim);
#endif
  }
}

HeapRetentionScope::~HeapRetentionScope() {
  std::lock_guard<std::mutex> lock(scope_mutex);
  if (--scopes == 0) {
#if defined(__GLIBC__)
    mallopt(M_MMAP_MAX, kDefaultMmapMax);
    mallopt(M_TRIM_THRESHOLD, kDefaultTrimThreshold);
    malloc_trim(0);
#endif
  }
}

int HeapRetentionScope::active() {
  std::lock_guard<std::mutex> lock(scope_mutex);
  return scopes;
}

}  // namespace caper::opt
