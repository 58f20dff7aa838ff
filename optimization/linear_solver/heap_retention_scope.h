#pragma once

namespace caper::opt {

/// While one of these is alive, glibc's malloc serves large blocks from the heap (mallopt
/// M_MMAP_MAX 0) and keeps freed memory mapped (M_TRIM_THRESHOLD 2 GiB), so that each
/// sparse factorization of a solve reuses the pages of the one before instead of mapping fresh
/// ones and faulting them in.
///
/// Why: MUMPS allocates its factor workspace at every factorization and frees it after the next,
/// and blocks that large come from mmap, so every factorization pays the kernel for zeroed pages.
/// (glibc's dynamic mmap threshold stops at 32 MiB.) On the double barrel roll those pages cost
/// more than half of the factorization time (benchmarks/RESULTS.md, "full-body TO", "The
/// factorizations' memory").
///
/// Process-wide settings, counted: the first scope sets them, the last one to end restores
/// glibc's compiled-in defaults (mmap above the threshold, the 128 KiB trim threshold) and
/// returns the free memory to the system (malloc_trim). Scopes may live on several threads at
/// once. A no-op with a C library other than glibc. Side effects on the rest of the process:
/// after the first scope glibc's dynamic mmap threshold stays off (any mallopt call turns it
/// off), and M_MMAP_MAX / M_TRIM_THRESHOLD set by the program or GLIBC_TUNABLES before a solve
/// are back at glibc's defaults after it (SolverOptions::retain_factorization_memory = false
/// leaves them alone).
class HeapRetentionScope {
 public:
  HeapRetentionScope();
  ~HeapRetentionScope();
  HeapRetentionScope(const HeapRetentionScope&) = delete;
  HeapRetentionScope& operator=(const HeapRetentionScope&) = delete;

  /// Scopes alive in the process.
  static int active();
};

}  // namespace caper::opt
