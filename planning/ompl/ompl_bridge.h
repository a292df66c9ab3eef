#pragma once
// rrrt's collision backends inside OMPL (this header includes OMPL; link
// rrrt::ompl). OMPL users can plan on SE(3) with rrrt's exact checker, or
// run rrrt's planners through OMPL's tools.
#include "geometry/collision_backend.h"
#include "geometry/mesh.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <string>
#include <vector>

namespace rrrt::ompl_bridge {

/// The OMPL version this bridge was built with ("1.5.2").
std::string ompl_version();

/// SE(3) state <-> pose (OMPL's rotation is x, y, z, w like ours).
geometry::Pose to_pose(const ompl::base::State* state);
void to_state(const geometry::Pose& pose, ompl::base::State* state);

/// State validity through an rrrt CollisionBackend: valid iff the robot at
/// the state's pose does not touch any obstacle (touching counts as
/// collision; an undecided query counts as invalid). Thread safe because
/// the backend's queries are. clearance() is the backend's minimum distance
/// when it has one (exact for "cgal"), else 0; specs say which.
class BackendValidityChecker : public ompl::base::StateValidityChecker {
 public:
  BackendValidityChecker(const ompl::base::SpaceInformationPtr& si, const geometry::CollisionBackend& backend);
  bool isValid(const ompl::base::State* state) const override;
  double clearance(const ompl::base::State* state) const override;

 private:
  const geometry::CollisionBackend& backend_;
};

/// OMPL's SE(3) state space with `bounds` on the position (world frame).
std::shared_ptr<ompl::base::SE3StateSpace> make_se3_space(const geometry::Bounds3& bounds);

/// SpaceInformation on SE(3) with position bounds, rrrt's checker and
/// OMPL's discrete motion validator at `resolution` (a fraction of the
/// space's maximum extent; OMPL's default is 0.01, as OMPL.app uses).
ompl::base::SpaceInformationPtr make_space_information(const geometry::Bounds3& bounds,
                                                       const geometry::CollisionBackend& backend,
                                                       double resolution = 0.01);

/// OMPL geometric planners available by name ("RRT", "RRTConnect", "KPIECE1",
/// "BKPIECE1", "LBKPIECE1", "BiTRRT", "EST", "SBL", "STRIDE", "PRM").
std::vector<std::string> planner_names();
/// Throws InputError for an unknown name.
ompl::base::PlannerPtr make_planner(const std::string& name, const ompl::base::SpaceInformationPtr& si);

/// OMPL's valid state samplers by name: "uniform" (OMPL's default),
/// "obstacle_based", "gaussian", "bridge_test", "max_clearance" (the last
/// as in OMPL.app's sampler= option); throws InputError otherwise.
void set_valid_state_sampler(const ompl::base::SpaceInformationPtr& si, const std::string& name);
std::vector<std::string> sampler_names();

}  // namespace rrrt::ompl_bridge
