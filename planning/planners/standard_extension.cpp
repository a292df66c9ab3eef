#include "planning/planners/standard_extension.h"

#include "planning/base/parameter_set.h"

#include <iterator>

namespace rrrt::planning {

namespace {
const char* const kStopNames[] = {"contact", "last_valid", "reached"};  // in ExtendStop's order
}  // namespace

void StandardExtension::declare_extend_stop(ParameterSet& parameters, const std::string& value) {
  parameters.declare_choice("extend_stop",
                            "where an extension that collides stops: contact (bisected to contact_tolerance, the "
                            "paper's q_c), last_valid (the discrete check's last valid configuration, as OMPL's "
                            "KPIECE1) or reached (nowhere: all or nothing, as OMPL's RRT)",
                            value, extend_stop_names());
}

std::vector<std::string> StandardExtension::extend_stop_names() {
  return {std::begin(kStopNames), std::end(kStopNames)};
}

void StandardExtension::declare_parameters(ParameterSet& parameters) {
  declare_extend_stop(parameters, kStopNames[static_cast<int>(default_stop_)]);
}

void StandardExtension::setup(ParameterSet& parameters, const PlanningContext& context) {
  (void)context;
  const std::string& stop = parameters.choice("extend_stop");
  for (std::size_t i = 0; i < std::size(kStopNames); ++i)
    if (stop == kStopNames[i]) stop_ = static_cast<ExtendStop>(i);
}

void StandardExtension::extend(const geometry::Pose& q_r, bool goal_sample, ExtensionHost& host) {
  (void)goal_sample;  // the goal is extended toward like any sample
  host.extend(q_r, VertexTag::FreeSample, stop_);
}

}  // namespace rrrt::planning
