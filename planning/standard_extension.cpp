#include "planning/standard_extension.h"

namespace rrrt::planning {

void StandardExtension::extend(const geometry::Pose& q_r, bool goal_sample, ExtensionContext& ctx) {
  (void)goal_sample;  // the goal is extended toward like any sample
  ctx.extend(q_r, VertexTag::FreeSample);
}

}  // namespace rrrt::planning
