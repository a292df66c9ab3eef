#pragma once
// The retraction-based RRT extension (the paper's Algorithm 1): RRRT's growth step.
#include "planning/planners/extension_strategy.h"
#include "planning/retraction/retraction.h"

#include <memory>

namespace rrrt::planning {

/// q_n = nearest(q_r); if the motion q_n -> q_r is free, add q_r; otherwise
/// S = Optimize(q_r, q_n) (Retraction) and the standard RRT extension toward
/// every q_i in S. Free samples are retracted too (the paper's choice; the
/// parameter retract = colliding restricts it to colliding samples, an
/// ablation). Vertex enhancement (paper Sec. VI-A): when the standard
/// extension toward q_i stops short although the tree already has a vertex
/// within enhancement_radius of q_i (two nearby near-contact samples that do
/// not link), up to enhancement_samples extra configurations are drawn
/// around q_i (random twists of DISP bound <= enhancement_radius, invalid
/// ones dropped) and extended toward.
///
/// Parameters (added to the planner's):
///   retraction_iterations  default 5 (the paper's)
///   late_retraction_work   work units, default inf: once the run's search
///                          work exceeds it, retraction steps take up to
///   late_retraction_iterations  (default 20) iterations instead
///   contact_eps            scene units, auto = max(2 x contact_tolerance, 2% of the robot radius)
///   trust_region           DISP, auto = 50% of the robot radius (larger steps
///                          need fewer iterations than 10-25% did on a slot)
///   candidates             per iteration, default 16
///   candidate_strategy     random (the paper's) | qp (deterministic projection)
///   retract                all (the paper's) | colliding
///   enhancement_samples    default 4 (0 disables vertex enhancement)
///   enhancement_radius     DISP, auto = 2 x trust_region
class RetractionExtension : public ExtensionStrategy {
 public:
  std::string name() const override { return "retraction"; }
  void declare_parameters(ParameterSet& parameters) override;
  void setup(ParameterSet& parameters, const PlanningContext& context) override;
  void extend(const geometry::Pose& q_r, bool goal_sample, ExtensionHost& host) override;

 private:
  void enhance(const geometry::Pose& q_i, ExtensionHost& host);

  std::unique_ptr<Retraction> retraction_;
  std::unique_ptr<Retraction> late_retraction_;  ///< the same with late_retraction_iterations
  double late_work_ = 0;
  bool retract_free_samples_ = true;
  int enhancement_samples_ = 4;
  double enhancement_radius_ = 0;
};

}  // namespace rrrt::planning
