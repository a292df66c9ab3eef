#pragma once
// The standard RRT extension (the paper's Sec. IV-A): basic RRT's growth step.
#include "planning/planners/extension_strategy.h"

namespace rrrt::planning {

/// q_n = nearest(q_r) (exact under DISP); cut q_r to the planner's range; if
/// the motion q_n -> q_r passes the discrete check, add q_r, else add q_c,
/// the last free configuration before contact (bisection to
/// contact_tolerance). Nothing else: no retraction.
///
/// Parameter `extend_stop` (ExtendStop): `contact` (the default, the paper's
/// q_c); `last_valid`: no bisection, q_c is the last valid configuration of
/// the discrete check, up to one resolution short of the obstacle, as OMPL's
/// KPIECE1 stops (a vertex that close to an obstacle has room to grow and
/// certifies in fewer windows: the default planner's birrt); `reached`: a
/// motion that fails adds nothing, and the check looks at the target first
/// and then bisects, as OMPL's RRT and RRTConnect do (with a bounded range:
/// ranged-rrt, the default planner's other member).
class StandardExtension : public ExtensionStrategy {
 public:
  /// `default_stop`: the default of `extend_stop`.
  explicit StandardExtension(ExtendStop default_stop = ExtendStop::Contact) : default_stop_(default_stop) {}
  std::string name() const override { return "standard"; }
  void declare_parameters(ParameterSet& parameters) override;
  /// Declares `extend_stop` with the default `value` (the portfolio's
  /// differs).
  static void declare_extend_stop(ParameterSet& parameters, const std::string& value);
  /// The values of `extend_stop`, in ExtendStop's order.
  static std::vector<std::string> extend_stop_names();
  void setup(ParameterSet& parameters, const PlanningContext& context) override;
  void extend(const geometry::Pose& q_r, bool goal_sample, ExtensionHost& host) override;

 private:
  ExtendStop default_stop_, stop_ = ExtendStop::Contact;
};

}  // namespace rrrt::planning
