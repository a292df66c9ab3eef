#include "planning/standard_extension.h"

#include "planning/parameter_set.h"

namespace rrrt::planning {

void StandardExtension::declare_extend_stop(ParameterSet& parameters, const std::string& value) {
  parameters.declare_choice("extend_stop",
                            "where an extension that collides stops: contact (bisected to contact_tolerance, the "
                            "paper's q_c) or last_valid (the discrete check's last valid configuration, as OMPL)",
                            value, {"contact", "last_valid"});
}

void StandardExtension::declare_parameters(ParameterSet& parameters) { declare_extend_stop(parameters, "contact"); }

void StandardExtension::setup(ParameterSet& parameters, const PlanningContext& context) {
  (void)context;
  to_contact_ = parameters.choice("extend_stop") == "contact";
}

void StandardExtension::extend(const geometry::Pose& q_r, bool goal_sample, ExtensionContext& ctx) {
  (void)goal_sample;  // the goal is extended toward like any sample
  ctx.extend(q_r, VertexTag::FreeSample, to_contact_);
}

}  // namespace rrrt::planning
