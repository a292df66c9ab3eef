#include "planning/planners/tree_planner.h"

#include <sstream>
#include <string>

namespace rrrt::planning {

namespace {

std::string pose_text(const geometry::Pose& q) {
  std::ostringstream o;
  o.precision(10);
  o << "(" << q.translation.x() << ", " << q.translation.y() << ", " << q.translation.z() << ")";
  return o.str();
}

}  // namespace

bool TreePlanner::check_query() {
  const Se3Space& space = *context_->space;
  struct End {
    const geometry::Pose* pose;
    const char* name;
    PlannerStatus status;
  };
  for (const End& e : {End{&query_.start, "start", PlannerStatus::InvalidStart},
                       End{&query_.goal, "goal", PlannerStatus::InvalidGoal}}) {
    if (!space.satisfies_bounds(*e.pose)) {
      query_status_ = e.status;
      failure_message_ = std::string(e.name) + " position " + pose_text(*e.pose) + " is outside the position bounds";
      return false;
    }
    geometry::CollisionRequest request;
    request.first_hit_only = true;
    geometry::CollisionResult hit;
    checker_->collide(*e.pose, request, hit);
    if (hit.in_collision || hit.status == geometry::QueryStatus::Undecided) {
      query_status_ = e.status;
      std::ostringstream o;
      o << e.name << " is in collision";
      if (hit.status == geometry::QueryStatus::Undecided)
        o << " (backend could not decide)";
      else if (hit.by_containment)
        o << " (contained in obstacle " << hit.containing_obstacle << ")";
      else if (!hit.pairs.empty())
        o << " (robot triangle " << hit.pairs[0].robot_triangle << ", obstacle " << hit.pairs[0].obstacle
          << " triangle " << hit.pairs[0].obstacle_triangle << ")";
      failure_message_ = o.str();
      return false;
    }
  }
  return true;
}

}  // namespace rrrt::planning
