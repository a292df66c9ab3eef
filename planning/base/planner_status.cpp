#include "planning/base/planner_status.h"

namespace rrrt::planning {

std::string to_string(PlannerStatus status) {
  switch (status) {
    case PlannerStatus::InvalidStart: return "invalid start";
    case PlannerStatus::InvalidGoal: return "invalid goal";
    case PlannerStatus::Timeout: return "timeout";
    case PlannerStatus::ApproximateSolution: return "approximate solution";
    case PlannerStatus::SolvedNotCertified: return "solved, not certified";
    case PlannerStatus::CertifiedSolution: return "exact solution";
    case PlannerStatus::DiscreteSolution: return "discrete solution";
    case PlannerStatus::MemoryLimit: return "memory limit";
  }
  return "unknown";
}

}  // namespace rrrt::planning
