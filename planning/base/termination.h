#pragma once
// When a planner stops: combinable termination conditions (OMPL's
// PlannerTerminationCondition, made a value type).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace rrrt::planning {

/// What a planner reports each time it asks whether to stop.
struct Progress {
  std::uint64_t iterations = 0;  ///< iterations of the planner's main loop so far (all solve() calls)
  std::size_t tree_size = 0;     ///< vertices in the search tree(s)
  bool solution_found = false;   ///< a certified solution exists
  std::size_t memory_bytes = 0;  ///< estimate of the planner's data (tree, nearest-neighbour index)
  /// Effort so far in a unit that does not depend on the machine's speed:
  /// backend queries weighted by their typical cost (search_work()). Same
  /// seed, same work at the same point of the search.
  std::uint64_t work = 0;
  /// The planner is certifying a path it found (`work` is the search's at
  /// the find); it says so once when it starts, then at every check.
  bool certifying = false;
};

/// Which kind of condition made a Termination fire.
enum class StopReason { None, Time, Iterations, TreeSize, Solution, Memory, Custom };
std::string to_string(StopReason reason);

/// A condition "stop now?", evaluated by the planner every iteration of its
/// main loop and inside long inner loops (the retraction's iterations, path
/// certification), so no single step overruns a time budget.
///
/// Conditions combine with || (stop when either holds) and && (when both
/// hold). Time conditions start counting when they are created: create them
/// right before solve(). Copies share nothing mutable; evaluation is const and
/// thread safe (the custom functor must be too).
class Termination {
 public:
  /// Never fires.
  Termination();

  /// Fires `seconds` of wall-clock (steady) time after its creation.
  static Termination time_limit(double seconds);
  /// Fires when Progress::iterations >= n.
  static Termination iterations(std::uint64_t n);
  /// Fires when Progress::tree_size >= n.
  static Termination tree_size(std::size_t n);
  /// Fires when Progress::solution_found.
  static Termination solution_found();
  /// Fires when Progress::memory_bytes >= bytes.
  static Termination memory_limit(std::size_t bytes);
  /// Fires when fn() returns true (e.g. an interrupt flag).
  static Termination custom(std::function<bool()> fn, std::string description);
  /// Fires when fn(progress) returns true; also a hook that watches progress
  /// (e.g. prints a progress line) and returns false.
  static Termination watch(std::function<bool(const Progress&)> fn, std::string description);

  /// True when the planner should stop.
  bool operator()(const Progress& progress) const;
  /// The kind of the condition that fires (for ||, the first from the left
  /// that holds; for &&, the right one), or None.
  StopReason reason(const Progress& progress) const;
  /// Seconds until the earliest deadline that can make this fire (infinity
  /// when no time condition is part of it). For inner loops that budget time.
  double seconds_left() const;
  /// E.g. "(time 20 s || solution found)".
  std::string description() const;

  friend Termination operator||(const Termination& a, const Termination& b);
  friend Termination operator&&(const Termination& a, const Termination& b);

  struct Node;  ///< implementation detail (termination.cpp)

 private:
  explicit Termination(std::shared_ptr<const Node> node) : node_(std::move(node)) {}
  std::shared_ptr<const Node> node_;
};

}  // namespace rrrt::planning
