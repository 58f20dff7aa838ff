#pragma once

#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace caper::opt {

/// A fixed team of threads for one parallel loop at a time: ForEach(n, task) calls
/// task(i, thread) once for every i in [0, n), each i claimed in order by the next free thread,
/// and returns when every call has returned. The calling thread is thread 0 and works too;
/// threads 1 .. size()−1 are workers that block between loops.
///
/// Written here rather than taken from OpenMP: libgomp's idle threads spin after every parallel
/// region (OMP_WAIT_POLICY, which it reads only from the environment), a core taken from
/// whatever runs beside a solve, for no gain in the solve's wall time (benchmarks/RESULTS.md,
/// "full-body TO").
///
/// ForEach does not allocate. The first exception a task throws is rethrown by ForEach, after
/// the other tasks have run (also on a team of one). ForEach is not reentrant, and one thread at
/// a time may call it.
class ThreadTeam {
 public:
  /// Throws std::invalid_argument if threads < 1.
  explicit ThreadTeam(int threads);
  ~ThreadTeam();
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  template <class Task>
  void ForEach(int n, const Task& task) {
    invoke_ = [](const void* t, int i, int thread) { (*static_cast<const Task*>(t))(i, thread); };
    task_ = &task;
    Run(n);
  }

 private:
  void Run(int n);
  void Stop();             // ends and joins the workers
  void Claim(int thread);  // calls the task for unclaimed indices until none is left
  void WorkerLoop(int thread);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  unsigned generation_ = 0;  // one per loop; guarded by mutex_
  int busy_ = 0;             // workers still in the current loop; guarded by mutex_
  bool stop_ = false;        // guarded by mutex_
  // The current loop, written before generation_ changes under mutex_.
  void (*invoke_)(const void*, int, int) = nullptr;
  const void* task_ = nullptr;
  int count_ = 0;
  std::atomic<int> next_{0};
  std::exception_ptr error_;  // guarded by mutex_
};

}  // namespace caper::opt
