#pragma once
// OMPL's geometric planners as rrrt Planners (`--planner ompl:RRTConnect`).
#include "planning/base/planner.h"
#include "planning/base/planning_context.h"
#include "planning/ompl/omplapp_setup.h"

#include <cstdint>
#include <memory>
#include <string>

namespace ompl::base {
class Planner;
}

namespace rrrt::ompl_bridge {

/// An OMPL geometric planner (by name, see planner_names()) run on rrrt's
/// PlanningContext: SE(3) with the problem's position bounds, validity from
/// the context's backend (BackendValidityChecker), OMPL's discrete motion
/// validator at `motion_resolution` x the space's largest extent (OMPL's
/// default 0.01, as OMPL.app), and an optional valid state sampler. The
/// path OMPL returns is then certified segment by segment by conservative
/// advancement with the context's certifying (exact) backend: CertifiedSolution
/// only when every segment is certified, SolvedNotCertified otherwise. The
/// seed goes to ompl::RNG::setSeed, which OMPL honours only before its first
/// random generator exists: one OMPL planner per process (as `rrrt plan` and
/// `rrrt bench` run them). The tree is OMPL's PlannerData (first incoming
/// edge as parent). Statistics: time, collision queries (the backend's
/// counters), tree size, path length in DISP.
///
/// Baseline mode (`--planner omplapp:NAME`, OmplPlanner::baseline): what an
/// OMPL.app user gets. The context's backend is the search's state validity
/// checker (give it FCL, OMPL.app's checker); OMPL's discrete motion
/// validator at OMPL's default resolution (0.01 of the SE(3) space's maximum
/// extent) unless the setup's context says otherwise
/// (longest_valid_segment_fraction), the setup's planner options, instance
/// name and sampler applied as OMPL.app's benchmark applies them. The status
/// is OMPL's own answer (DiscreteSolution when OMPL says exact, whatever the
/// certification finds); only after the clock has stopped (not in
/// total_time) is the path certified with the context's certifying backend,
/// and PlannerResult::path_check says "certified", "collides at segment k,
/// s = ..." or "not certified: ...", path_certified whether it certified.
class OmplPlanner : public planning::Planner {
 public:
  OmplPlanner(std::string ompl_name, std::shared_ptr<const planning::PlanningContext> context,
              planning::PlanningQuery query, std::uint64_t seed);
  /// The baseline planner for `setup` (see omplapp_planner_setup), on
  /// `threads` threads: more than one runs that many instances of the
  /// planner under ompl::tools::ParallelPlan, the first solution stopping
  /// the others (no hybridization), as an OMPL user would use two cores.
  static std::unique_ptr<OmplPlanner> baseline(const OmplAppPlannerSetup& setup,
                                               std::shared_ptr<const planning::PlanningContext> context,
                                               planning::PlanningQuery query, std::uint64_t seed, unsigned threads = 1);
  ~OmplPlanner() override;

  std::string name() const override {
    return (baseline_ ? "omplapp:" : "ompl:") + ompl_name_ + (threads_ > 1 ? "@" + std::to_string(threads_) : "");
  }
  void setup() override;
  planning::PlannerStatus solve(const planning::Termination& termination) override;
  void clear() override;
  const planning::PlannerResult& result() const override { return result_; }

 private:
  struct Impl;
  std::shared_ptr<ompl::base::Planner> make_instance() const;
  void certify_result(const planning::Termination* stop);
  bool baseline_ = false;
  unsigned threads_ = 1;
  OmplAppPlannerSetup setup_;  // baseline only
  std::string ompl_name_;
  std::shared_ptr<const planning::PlanningContext> context_;
  planning::PlanningQuery query_;
  std::uint64_t seed_;
  std::unique_ptr<Impl> impl_;
  planning::PlannerResult result_;
};

/// A baseline planner's name after "omplapp:": "RRT" or "RRT@2" (2 threads).
struct BaselineName {
  std::string planner;  ///< OMPL's name or a cfg [planner] instance's .name
  unsigned threads = 1;
};
/// Splits "NAME@T"; throws InputError for a thread count that is not 1 to 64.
BaselineName parse_baseline_name(const std::string& name);

/// True for "ompl:NAME" planner names.
bool is_ompl_planner_name(const std::string& name);
/// True for "omplapp:NAME" (baseline) planner names.
bool is_omplapp_planner_name(const std::string& name);

}  // namespace rrrt::ompl_bridge
