#include "planning/certification/background_certifier.h"

#include <chrono>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace rrrt::planning {

BackgroundCertifier::BackgroundCertifier(const MotionCertifier& certifier)
    : certifier_(certifier), worker_([this] { run(); }) {}

BackgroundCertifier::~BackgroundCertifier() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  work_ready_.notify_all();
  worker_.join();
}

void BackgroundCertifier::submit(std::uint64_t key, const geometry::Pose& a, const geometry::Pose& b) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back({key, a, b});
    pending_.insert(key);
  }
  work_ready_.notify_one();
}

std::optional<Certification> BackgroundCertifier::take(std::uint64_t key) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = done_.find(key);
  if (it != done_.end()) {
    Certification c = std::move(it->second);
    done_.erase(it);
    return c;
  }
  if (pending_.count(key) != 0) claimed_.insert(key);
  return std::nullopt;
}

bool BackgroundCertifier::has_answer(std::uint64_t key) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return done_.count(key) != 0;
}

std::size_t BackgroundCertifier::backlog() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return queue_.size();
}

void BackgroundCertifier::resume() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    paused_ = false;
  }
  work_ready_.notify_one();
}

void BackgroundCertifier::pause() {
  std::lock_guard<std::mutex> lock(mutex_);
  paused_ = true;  // the motion being certified stops at its next check
}

void BackgroundCertifier::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  queue_.clear();
  pending_.clear();
  claimed_.clear();
  done_.clear();
  ++generation_;  // the motion being certified, if any, is dropped when it stops
}

double BackgroundCertifier::busy_seconds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return busy_seconds_;
}

void BackgroundCertifier::run() {
#ifdef __linux__
  // Lowest priority for this thread only (Linux's nice is per thread); a
  // refusal leaves it at the caller's priority.
  (void)setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 19);
#endif
  const std::function<bool()> stop = [this] {
    std::lock_guard<std::mutex> lock(mutex_);
    return paused_ || quit_;
  };
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    work_ready_.wait(lock, [this] { return quit_ || (!paused_ && !queue_.empty()); });
    if (quit_) return;
    Job job = std::move(queue_.front());
    queue_.pop_front();
    if (claimed_.erase(job.key) != 0) {
      pending_.erase(job.key);
      continue;
    }
    const std::uint64_t generation = generation_;
    lock.unlock();
    const auto t0 = std::chrono::steady_clock::now();
    Certification c = certifier_.certify(job.a, job.b, stop);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    lock.lock();
    busy_seconds_ += seconds;
    if (generation != generation_) continue;  // cleared meanwhile
    if (c.interrupted) {
      queue_.push_front(std::move(job));  // still pending
    } else {
      pending_.erase(job.key);
      if (claimed_.erase(job.key) == 0) done_.emplace(job.key, std::move(c));
    }
  }
}

}  // namespace rrrt::planning
