#include "planning/planners/portfolio_planner.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

namespace rrrt::planning {

namespace {

// Lowers `target` to `value` if that is smaller (a lock-free running minimum).
void lower_to(std::atomic<std::uint64_t>& target, std::uint64_t value) {
  std::uint64_t now = target.load();
  while (value < now && !target.compare_exchange_weak(now, value)) {
  }
}

}  // namespace

/// The state the lanes of one race share, and the stop condition of their
/// stages.
///
/// The caller's condition may hold state that is not thread safe (a progress
/// line): members evaluate it one at a time. While a member certifies a path
/// it found with work W, the others wait once past W instead of taking the
/// cores its certification needs: if the path certifies, W is the least work
/// and they stop; if not, they go on. Waiting changes no member's search,
/// only when it runs.
class PortfolioPlanner::Race {
 public:
  Race(const Termination& termination, std::size_t lanes) : termination_(termination), certifying_at_(lanes) {
    for (auto& w : certifying_at_) w = kUnsolved;
  }

  /// The least work at which a member has solved (kUnsolved while none has).
  std::atomic<std::uint64_t>& least_work() { return least_work_; }
  /// Lane `lane` now certifies a path found at `work` (kUnsolved: it does not).
  void tell(std::size_t lane, std::uint64_t work) {
    if (certifying_at_[lane].exchange(work) == work) return;
    const std::lock_guard<std::mutex> lock(verdict_mutex_);
    verdict_.notify_all();
  }
  /// The condition a stage of lane `lane` runs under: the caller's, another
  /// member solving with less work, and the stage's own work past `budget`
  /// (kUnsolved: no budget, no stage follows). `done` is the lane's finished
  /// stages' work; `outer_fired` says that the caller's condition stopped it.
  Termination stage_termination(std::size_t lane, std::uint64_t done, std::uint64_t budget,
                                std::atomic<bool>& outer_fired) {
    return Termination::watch([this, lane, done, budget, &outer_fired](
                                  const Progress& own) { return stage_stops(lane, done, budget, own, outer_fired); },
                              "(" + termination_.description() + " || another member solved with less work" +
                                  (budget != kUnsolved ? " || the stage used up its work)" : ")"));
  }

 private:
  // A lane's work is its finished stages' plus its current stage's, so a
  // lane of stages races as one planner would.
  bool stage_stops(std::size_t lane, std::uint64_t done, std::uint64_t budget, const Progress& own,
                   std::atomic<bool>& outer_fired) {
    Progress p = own;
    p.work += done;
    tell(lane, p.certifying ? p.work : kUnsolved);
    while (!p.certifying && p.work <= least_work_.load() && another_certifies_below(lane, p.work)) {
      if (caller_stops(p)) return outer_fired = true;  // the time limit holds while waiting
      wait_for_verdict();
    }
    if (p.work > least_work_.load()) return true;
    if (!own.certifying && own.work > budget) return true;
    if (!caller_stops(p)) return false;
    return outer_fired = true;
  }
  bool another_certifies_below(std::size_t lane, std::uint64_t work) const {
    for (std::size_t k = 0; k < certifying_at_.size(); ++k)
      if (k != lane && certifying_at_[k].load() < work) return true;
    return false;
  }
  bool caller_stops(const Progress& p) {
    const std::lock_guard<std::mutex> lock(outer_);
    return termination_(p);
  }
  void wait_for_verdict() {
    std::unique_lock<std::mutex> lock(verdict_mutex_);
    verdict_.wait_for(lock, std::chrono::milliseconds(2));
  }

  const Termination& termination_;
  std::mutex outer_;  // one member at a time evaluates termination_
  std::atomic<std::uint64_t> least_work_{kUnsolved};
  std::vector<std::atomic<std::uint64_t>> certifying_at_;  // per lane
  std::mutex verdict_mutex_;
  std::condition_variable verdict_;  // a lane started or stopped certifying
};

PlannerStatus PortfolioPlanner::solve(const Termination& termination) {
  if (members_.empty()) setup();
  const auto t0 = std::chrono::steady_clock::now();
  Race race(termination, lanes_.size());
  for (std::uint64_t w : solved_work_) lower_to(race.least_work(), w);
  if (race.least_work().load() == kUnsolved) run_race(race);
  elapsed_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  publish(termination);
  return result_.status;
}

void PortfolioPlanner::run_race(Race& race) {
  // A lane that throws (a member's setup refusing its parameters or its
  // backend) stops the others, and the first error reaches the caller once
  // every thread has joined.
  std::vector<std::exception_ptr> failures(lanes_.size());
  const auto guarded_lane = [this, &race, &failures](std::size_t lane) {
    try {
      run_lane(race, lane);
    } catch (...) {
      failures[lane] = std::current_exception();
      race.least_work().store(0);  // every lane's work is above it: they stop at their next check
    }
  };
  std::vector<std::thread> threads;
  for (std::size_t i = 1; i < lanes_.size(); ++i) threads.emplace_back(guarded_lane, i);
  guarded_lane(0);
  for (auto& t : threads) t.join();
  for (const auto& failure : failures)
    if (failure) std::rethrow_exception(failure);
}

void PortfolioPlanner::run_lane(Race& race, std::size_t lane) {
  std::uint64_t done = 0;
  const std::vector<std::size_t>& stages = lanes_[lane];
  const auto growth = static_cast<std::uint64_t>(parameters_.integer("stage_growth"));
  auto budget = static_cast<std::uint64_t>(parameters_.integer("stage_work"));
  for (std::size_t k = 0; k < stages.size(); ++k) {
    const std::size_t i = stages[k];
    const bool staged = k + 1 < stages.size();
    std::atomic<bool> outer_fired{false};  // the caller's condition, not the race, stopped the stage
    const Termination stop = race.stage_termination(lane, done, staged ? budget : kUnsolved, outer_fired);
    if (budget <= kUnsolved / growth) budget *= growth;  // else it stays, past any run's work
    const PlannerStatus status = members_[i]->solve(stop);
    const std::uint64_t work = done + search_work(members_[i]->result().stats);
    if (status == PlannerStatus::CertifiedSolution) {
      solved_work_[i] = work;
      lower_to(race.least_work(), work);
      break;
    }
    // The next stage starts only where this one used up its work.
    if (outer_fired || work > race.least_work().load() || status == PlannerStatus::InvalidStart ||
        status == PlannerStatus::InvalidGoal)
      break;
    done = work;
  }
  race.tell(lane, kUnsolved);
}

}  // namespace rrrt::planning
