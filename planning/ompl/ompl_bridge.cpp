#include "planning/ompl/ompl_bridge.h"

#include <ompl/config.h>

#include "geometry/input_error.h"

#include <ompl/base/samplers/BridgeTestValidStateSampler.h>
#include <ompl/base/samplers/GaussianValidStateSampler.h>
#include <ompl/base/samplers/MaximizeClearanceValidStateSampler.h>
#include <ompl/base/samplers/ObstacleBasedValidStateSampler.h>
#include <ompl/base/samplers/UniformValidStateSampler.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include <functional>
#include <map>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace rrrt::ompl_bridge {

std::string ompl_version() {
  return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
         std::to_string(OMPL_PATCH_VERSION);
}

geometry::Pose to_pose(const ob::State* state) {
  const auto* s = state->as<ob::SE3StateSpace::StateType>();
  const auto& r = s->rotation();
  return geometry::Pose(Eigen::Vector3d(s->getX(), s->getY(), s->getZ()),
                        Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized());
}

void to_state(const geometry::Pose& pose, ob::State* state) {
  auto* s = state->as<ob::SE3StateSpace::StateType>();
  s->setXYZ(pose.translation.x(), pose.translation.y(), pose.translation.z());
  s->rotation().x = pose.rotation.x();
  s->rotation().y = pose.rotation.y();
  s->rotation().z = pose.rotation.z();
  s->rotation().w = pose.rotation.w();
}

BackendValidityChecker::BackendValidityChecker(const ob::SpaceInformationPtr& si,
                                               const geometry::CollisionBackend& backend)
    : ob::StateValidityChecker(si), backend_(backend) {
  specs_.clearanceComputationType = backend.capabilities().distance
                                        ? (backend.capabilities().exact ? ob::StateValidityCheckerSpecs::EXACT
                                                                        : ob::StateValidityCheckerSpecs::APPROXIMATE)
                                        : ob::StateValidityCheckerSpecs::NONE;
}

bool BackendValidityChecker::isValid(const ob::State* state) const { return !backend_.in_collision(to_pose(state)); }

double BackendValidityChecker::clearance(const ob::State* state) const {
  if (!backend_.capabilities().distance) return 0.0;
  geometry::DistanceResult result;
  backend_.distance(to_pose(state), geometry::DistanceRequest{}, result);
  return result.distance;
}

std::shared_ptr<ob::SE3StateSpace> make_se3_space(const geometry::Bounds3& bounds) {
  auto space = std::make_shared<ob::SE3StateSpace>();
  ob::RealVectorBounds b(3);
  for (unsigned k = 0; k < 3; ++k) {
    b.setLow(k, bounds.min[static_cast<int>(k)]);
    b.setHigh(k, bounds.max[static_cast<int>(k)]);
  }
  space->setBounds(b);
  return space;
}

ob::SpaceInformationPtr make_space_information(const geometry::Bounds3& bounds,
                                               const geometry::CollisionBackend& backend, double resolution) {
  auto si = std::make_shared<ob::SpaceInformation>(make_se3_space(bounds));
  si->setStateValidityChecker(std::make_shared<BackendValidityChecker>(si, backend));
  si->setStateValidityCheckingResolution(resolution);
  si->setup();
  return si;
}

namespace {
using PlannerFactory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;
const std::map<std::string, PlannerFactory>& factories() {
  static const std::map<std::string, PlannerFactory> table = {
      {"RRT", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::RRT>(si); }},
      {"RRTConnect", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::RRTConnect>(si); }},
      {"KPIECE1", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::KPIECE1>(si); }},
      {"BKPIECE1", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::BKPIECE1>(si); }},
      {"LBKPIECE1", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::LBKPIECE1>(si); }},
      {"BiTRRT", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::BiTRRT>(si); }},
      {"EST", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::EST>(si); }},
      {"SBL", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::SBL>(si); }},
      {"STRIDE", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::STRIDE>(si); }},
      {"PRM", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::PRM>(si); }},
  };
  return table;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}
}  // namespace

std::vector<std::string> planner_names() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : factories()) names.push_back(name);
  return names;
}

ob::PlannerPtr make_planner(const std::string& name, const ob::SpaceInformationPtr& si) {
  const auto it = factories().find(name);
  if (it == factories().end())
    throw InputError("unknown OMPL planner 'ompl:" + name + "' (expected one of: " + joined(planner_names()) + ")");
  return it->second(si);
}

std::vector<std::string> sampler_names() {
  return {"uniform", "obstacle_based", "gaussian", "bridge_test", "max_clearance"};
}

void set_valid_state_sampler(const ob::SpaceInformationPtr& si, const std::string& name) {
  if (name == "uniform") {
    si->setValidStateSamplerAllocator(
        [](const ob::SpaceInformation* s) { return std::make_shared<ob::UniformValidStateSampler>(s); });
  } else if (name == "obstacle_based") {
    si->setValidStateSamplerAllocator(
        [](const ob::SpaceInformation* s) { return std::make_shared<ob::ObstacleBasedValidStateSampler>(s); });
  } else if (name == "gaussian") {
    si->setValidStateSamplerAllocator(
        [](const ob::SpaceInformation* s) { return std::make_shared<ob::GaussianValidStateSampler>(s); });
  } else if (name == "bridge_test") {
    si->setValidStateSamplerAllocator(
        [](const ob::SpaceInformation* s) { return std::make_shared<ob::BridgeTestValidStateSampler>(s); });
  } else if (name == "max_clearance") {
    si->setValidStateSamplerAllocator(
        [](const ob::SpaceInformation* s) { return std::make_shared<ob::MaximizeClearanceValidStateSampler>(s); });
  } else {
    throw InputError("unknown valid state sampler '" + name + "' (expected one of: " + joined(sampler_names()) + ")");
  }
}

}  // namespace rrrt::ompl_bridge
