#pragma once
// How OMPL.app's benchmark program sets a planner up from a problem file: the
// [planner] instances with their options, and the [problem] keys it hands to
// the SpaceInformation and the valid state sampler.
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace rrrt::ompl_bridge {

/// What OMPL.app reads of a problem file to set its planners up (the
/// fields of datasets::Problem of the same names).
struct OmplAppCfg {
  std::string file;  ///< the .cfg, for messages
  /// The [planner] section's (key, value) entries in file order, repeats included.
  std::vector<std::pair<std::string, std::string>> planner_entries;
  std::map<std::string, std::string> problem_keys;  ///< the [problem] section as read
};

/// One planner instance of a cfg, as OMPL.app's BenchmarkOptions reads it.
struct OmplAppPlannerSetup {
  std::string ompl_name;  ///< OMPL's class name ("RRT", "KPIECE1", ...)
  std::string name;       ///< the instance's "NAME.name" option, else empty
  /// OMPL planner parameters ("range" for "rrt.range"), applied with
  /// Planner::params().setParams as OMPL.app does; "name" excluded.
  std::map<std::string, std::string> planner_params;
  /// OMPL.app's planner context: the [problem] keys it does not declare
  /// itself (e.g. sampler, longest_valid_segment_fraction), overridden by the
  /// instance's "problem.KEY" lines. "sampler" picks the valid state sampler;
  /// the others go to SpaceInformation::params() (unknown ones ignored, as
  /// OMPL.app ignores them).
  std::map<std::string, std::string> context;
  std::string file;    ///< the problem file, for messages
  std::string origin;  ///< where it came from, for messages ("FILE [planner] entry N" or "OMPL's defaults ...")
};

/// The cfg planner key OMPL.app uses for an OMPL planner ("rrt" for "RRT",
/// "kpiece" for "KPIECE1"); empty when OMPL.app's benchmark has none.
std::string omplapp_key(const std::string& ompl_name);

/// The setup of `omplapp:NAME` for `problem`: NAME is an OMPL planner name
/// (planner_names()) or the .name of an instance in the cfg's [planner]
/// section. For an OMPL name, the cfg's first instance of that planner (its
/// options and context), or OMPL's defaults with the problem's context when
/// the cfg lists none. Throws InputError for a NAME that is neither, naming
/// the known ones.
OmplAppPlannerSetup omplapp_planner_setup(const OmplAppCfg& problem, const std::string& name);

/// Every instance of the cfg's [planner] section, in order (OMPL.app's
/// rules: "KEY=" adds an instance, "KEY.OPTION=V" sets an option of the
/// latest KEY instance, creating one when there is none, "problem.OPTION=V"
/// sets the context of the latest instance, or of the next one before any).
/// Planner keys OMPL.app's benchmark does not know are ignored, as it does.
std::vector<OmplAppPlannerSetup> omplapp_planner_instances(const OmplAppCfg& problem);

}  // namespace rrrt::ompl_bridge
