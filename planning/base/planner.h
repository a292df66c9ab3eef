#pragma once
// The abstract planner (OMPL's shape: name, setup, solve, clear, result).
#include "planning/base/parameter_set.h"
#include "planning/base/planner_result.h"
#include "planning/base/planner_status.h"
#include "planning/base/termination.h"

#include <string>

namespace rrrt::planning {

/// A motion planner for one PlanningContext and PlanningQuery.
///
/// Life cycle: construct (declares every parameter with its default), set
/// parameters(), setup() (validates them and resolves "auto" values; throws
/// InputError for bad settings), solve(termination) any number of times
/// (each call resumes the search), result() at any time, clear() to drop all
/// work and keep the settings. How a run ended is the returned status, never
/// an exception; exceptions mean bad input or a bug.
class Planner {
 public:
  virtual ~Planner() = default;

  /// Short name, as the factory and the CLI spell it ("rrt").
  virtual std::string name() const = 0;

  ParameterSet& parameters() { return parameters_; }
  const ParameterSet& parameters() const { return parameters_; }

  /// Validates parameters and query; solve() calls it when needed. Calling
  /// it again after changing parameters re-validates (and clears the tree).
  virtual void setup() = 0;
  /// Plans until a certified solution is found or `termination` fires.
  virtual PlannerStatus solve(const Termination& termination) = 0;
  /// Drops the tree, the solution and the statistics; keeps the settings.
  virtual void clear() = 0;
  /// The current result (tree, path, statistics, settings, seed).
  virtual const PlannerResult& result() const = 0;

 protected:
  ParameterSet parameters_;
};

}  // namespace rrrt::planning
