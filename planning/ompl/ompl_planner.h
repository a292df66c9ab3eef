#pragma once
// OMPL's geometric planners as rrrt Planners (`--planner ompl:RRTConnect`).
#include "planning/planner.h"
#include "planning/planning_context.h"

#include <cstdint>
#include <memory>
#include <string>

namespace rrrt::ompl_bridge {

/// An OMPL geometric planner (by name, see planner_names()) run on rrrt's
/// PlanningContext: SE(3) with the problem's position bounds, validity from
/// the context's backend (BackendValidityChecker), OMPL's discrete motion
/// validator at `motion_resolution` x the space's largest extent (OMPL's
/// default 0.01, as OMPL.app), and an optional valid state sampler. The
/// path OMPL returns is then certified segment by segment by conservative
/// advancement with the context's certifying (exact) backend: ExactSolution
/// only when every segment is certified, SolvedNotCertified otherwise. The
/// seed goes to ompl::RNG::setSeed, which OMPL honours only before its first
/// random generator exists: one OMPL planner per process (as `rrrt plan` and
/// `rrrt bench` run them). The tree is OMPL's PlannerData (first incoming
/// edge as parent). Statistics: time, collision queries (the backend's
/// counters), tree size, path length in DISP.
class OmplPlanner : public planning::Planner {
 public:
  OmplPlanner(std::string ompl_name, std::shared_ptr<const planning::PlanningContext> context,
              planning::PlanningQuery query, std::uint64_t seed);
  ~OmplPlanner() override;

  std::string name() const override { return "ompl:" + ompl_name_; }
  void setup() override;
  planning::PlannerStatus solve(const planning::Termination& termination) override;
  void clear() override;
  const planning::PlannerResult& result() const override { return result_; }

 private:
  struct Impl;
  std::string ompl_name_;
  std::shared_ptr<const planning::PlanningContext> context_;
  planning::PlanningQuery query_;
  std::uint64_t seed_;
  std::unique_ptr<Impl> impl_;
  planning::PlannerResult result_;
};

/// True for "ompl:NAME" planner names.
bool is_ompl_planner_name(const std::string& name);

}  // namespace rrrt::ompl_bridge
