#include "optimization/nlp/thread_team.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace caper::opt {

ThreadTeam::ThreadTeam(int threads) {
  if (threads < 1) {
    throw std::invalid_argument("ThreadTeam: threads must be >= 1, got " + std::to_string(threads));
  }
  workers_.reserve(static_cast<size_t>(threads - 1));
  try {
    for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { WorkerLoop(t); });
  } catch (...) {  // std::system_error: join the workers started, then report
    Stop();
    throw;
  }
}

ThreadTeam::~ThreadTeam() { Stop(); }

void ThreadTeam::Stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void ThreadTeam::Claim(int thread) {
  for (int i = next_.fetch_add(1); i < count_; i = next_.fetch_add(1)) {
    try {
      invoke_(task_, i, thread);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
  }
}

void ThreadTeam::Run(int n) {
  count_ = n;
  next_.store(0);
  if (workers_.empty() || n <= 1) {  // no one to wake
    Claim(0);
    std::exception_ptr error;
    std::swap(error, error_);
    if (error) std::rethrow_exception(error);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    busy_ = static_cast<int>(workers_.size());
    ++generation_;
  }
  start_.notify_all();
  Claim(0);
  std::exception_ptr error;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return busy_ == 0; });
    std::swap(error, error_);
  }
  if (error) std::rethrow_exception(error);
}

void ThreadTeam::WorkerLoop(int thread) {
  unsigned seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    Claim(thread);
    std::lock_guard<std::mutex> lock(mutex_);
    if (--busy_ == 0) done_.notify_one();
  }
}

}  // namespace caper::opt
