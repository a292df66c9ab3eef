#pragma once
// Certifying a tree's edges on an idle core while the search grows it, so
// that most edges of a found path are certified by the time it is found.
#include "geometry/pose.h"
#include "planning/certification/motion_certifier.h"

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_map>
#include <unordered_set>

namespace rrrt::planning {

/// One worker thread that certifies submitted motions in submission order,
/// at the lowest CPU priority (nice 19 on Linux): on a machine whose cores
/// are busy it gets almost nothing and slows nobody, on an idle core it
/// certifies while the search runs.
///
/// A certification is a pure function of its motion (MotionCertifier has no
/// state across motions), so a planner that takes these answers where it
/// would have certified the motion itself grows the same tree and returns
/// the same path, with the same outcomes and query counts; only the time
/// differs. Interrupted work (pause()) is queued again, never answered.
class BackgroundCertifier {
 public:
  explicit BackgroundCertifier(const MotionCertifier& certifier);
  ~BackgroundCertifier();  // stops the worker and waits for it
  BackgroundCertifier(const BackgroundCertifier&) = delete;
  BackgroundCertifier& operator=(const BackgroundCertifier&) = delete;

  /// Queues the motion a -> b under `key` (unique per motion until clear()).
  void submit(std::uint64_t key, const geometry::Pose& a, const geometry::Pose& b);
  /// The finished answer for `key`, handed over once; or nothing, when it
  /// is not finished (the caller certifies the motion itself, and the
  /// worker then drops it).
  std::optional<Certification> take(std::uint64_t key);
  /// Whether the answer for `key` is finished (take() would return it).
  bool has_answer(std::uint64_t key) const;
  /// Motions queued and not started yet.
  std::size_t backlog() const;
  /// Work only between resume() and pause(). pause() does not wait: it
  /// interrupts the motion being certified, which stops within 64 clearance
  /// queries and is
  /// queued again; then no CPU is used until the next resume(). Starts
  /// paused.
  void resume();
  void pause();
  /// Drops every queued motion and unclaimed answer, and the motion being
  /// certified when it finishes.
  void clear();
  /// Seconds the worker spent certifying, answers used or not.
  double busy_seconds() const;

 private:
  struct Job {
    std::uint64_t key;
    geometry::Pose a, b;
  };
  void run();

  const MotionCertifier& certifier_;
  mutable std::mutex mutex_;
  std::condition_variable work_ready_;
  std::deque<Job> queue_;
  std::unordered_set<std::uint64_t> pending_;  // queued or being certified
  std::unordered_set<std::uint64_t> claimed_;  // taken over by the caller: drop
  std::unordered_map<std::uint64_t, Certification> done_;
  bool paused_ = true, quit_ = false;  // the worker's stop check reads both
  std::uint64_t generation_ = 0;       // counts clear() calls
  double busy_seconds_ = 0;
  std::thread worker_;
};

}  // namespace rrrt::planning
