#pragma once
// The standard RRT extension (the paper's Sec. IV-A): basic RRT's growth step.
#include "planning/extension_strategy.h"

namespace rrrt::planning {

/// q_n = nearest(q_r) (exact under DISP); cut q_r to the planner's range; if
/// the motion q_n -> q_r passes the discrete check, add q_r, else add q_c,
/// the last free configuration before contact (bisection to
/// contact_tolerance). Nothing else: no retraction.
class StandardExtension : public ExtensionStrategy {
 public:
  std::string name() const override { return "standard"; }
  void extend(const geometry::Pose& q_r, bool goal_sample, ExtensionContext& ctx) override;
};

}  // namespace rrrt::planning
