#pragma once
// How a planning run ended (OMPL's PlannerStatus, plus ours).
#include <string>

namespace rrrt::planning {

enum class PlannerStatus {
  InvalidStart,        ///< start in collision or outside the bounds
  InvalidGoal,         ///< goal in collision or outside the bounds
  Timeout,             ///< termination condition reached, no solution
  ApproximateSolution, ///< a path to the node nearest the goal (not reaching it)
  SolvedNotCertified,  ///< reaches the goal, passes the discrete check, certification failed
  ExactSolution,       ///< reaches the goal, every segment certified free (baseline omplapp:NAME: OMPL's exact solution, see PlannerResult::path_check)
  MemoryLimit,         ///< stopped by the tree-size or memory limit
};

std::string to_string(PlannerStatus status);

/// True for ExactSolution only: the only status reported as "solved".
inline bool solved(PlannerStatus status) { return status == PlannerStatus::ExactSolution; }

}  // namespace rrrt::planning
