#pragma once
// How a planning run ended (OMPL's PlannerStatus, plus ours).
#include <string>

namespace rrrt::planning {

enum class PlannerStatus {
  InvalidStart,         ///< start in collision or outside the bounds
  InvalidGoal,          ///< goal in collision or outside the bounds
  Timeout,              ///< termination condition reached, no solution
  ApproximateSolution,  ///< a path to the node nearest the goal (not reaching it)
  SolvedNotCertified,   ///< reaches the goal, passes the discrete check, certification failed
  CertifiedSolution,    ///< reaches the goal, every segment certified free ("exact solution", OMPL's word)
  /// Reaches the goal as OMPL's discrete motion check says: the omplapp:NAME
  /// baselines' answer, not certified by the search (PlannerResult::path_check
  /// tells what certification after the clock found).
  DiscreteSolution,
  MemoryLimit,  ///< stopped by the tree-size or memory limit
  /// The former name of CertifiedSolution.
  ExactSolution [[deprecated("PlannerStatus::ExactSolution is now CertifiedSolution")]] = CertifiedSolution,
};

/// "exact solution" for CertifiedSolution (the string OMPL and our files
/// have always used), "discrete solution", "timeout", ...
std::string to_string(PlannerStatus status);

/// A path reaching the goal that the planner stands by: certified
/// (rrrt's planners), or discrete-checked (the omplapp:NAME baselines).
inline bool solved(PlannerStatus status) {
  return status == PlannerStatus::CertifiedSolution || status == PlannerStatus::DiscreteSolution;
}

}  // namespace rrrt::planning
