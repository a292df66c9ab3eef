#include "planning/ompl/omplapp_setup.h"

#include "geometry/input_error.h"

#include <gtest/gtest.h>

namespace {

using rrrt::ompl_bridge::omplapp_planner_instances;
using rrrt::ompl_bridge::omplapp_planner_setup;

rrrt::ompl_bridge::OmplAppCfg problem_with(std::vector<std::pair<std::string, std::string>> planner,
                                           std::map<std::string, std::string> problem_keys = {}) {
  rrrt::ompl_bridge::OmplAppCfg p;
  p.file = "p.cfg";
  p.planner_entries = std::move(planner);
  problem_keys["name"] = "p";  // OMPL.app's own keys are not context
  problem_keys["start.x"] = "0";
  p.problem_keys = problem_keys;
  return p;
}

}  // namespace

// OMPL.app's benchmark/example_complex.cfg, its comments' reading: an option
// before any instance creates one; "NAME=" always adds one; options and
// "problem." lines go to the latest instance; the [problem] context lies
// under every instance's own.
TEST(OmplAppSetup, ReadsThePlannerListAsOmplAppDoes) {
  const auto p = problem_with({{"rrtconnect.range", "50"},
                               {"rrtconnect", ""},
                               {"rrtconnect.range", "100"},
                               {"rrtconnect", ""},
                               {"rrtconnect.range", "200"},
                               {"kpiece", ""},
                               {"problem.longest_valid_segment_fraction", "0.2"},
                               {"kpiece", ""},
                               {"problem.projection.cellsize_factor", "4.0"},
                               {"trrt", ""},  // not built by rrrt's bridge: ignored, as OMPL.app ignores unknown ones
                               {"RRT.Name", "mine"}},
                              {{"longest_valid_segment_fraction", "0.01"}, {"Sampler", "obstacle_based"}});
  const auto all = omplapp_planner_instances(p);
  ASSERT_EQ(all.size(), 6u);
  EXPECT_EQ(all[0].ompl_name, "RRTConnect");
  EXPECT_EQ(all[0].planner_params, (std::map<std::string, std::string>{{"range", "50"}}));
  EXPECT_EQ(all[1].planner_params.at("range"), "100");
  EXPECT_EQ(all[2].planner_params.at("range"), "200");
  EXPECT_EQ(all[3].ompl_name, "KPIECE1");
  EXPECT_EQ(all[3].context.at("longest_valid_segment_fraction"), "0.2");
  EXPECT_EQ(all[3].context.at("sampler"), "obstacle_based");
  EXPECT_EQ(all[4].context.at("longest_valid_segment_fraction"), "0.01");
  EXPECT_EQ(all[4].context.at("projection.cellsize_factor"), "4.0");
  EXPECT_EQ(all[5].ompl_name, "RRT");  // keys are case-insensitive, as in OMPL.app
  EXPECT_EQ(all[5].name, "mine");
  EXPECT_TRUE(all[5].planner_params.empty());
  EXPECT_EQ(all[0].context.count("name"), 0u);
  EXPECT_EQ(all[0].context.count("start.x"), 0u);

  EXPECT_EQ(omplapp_planner_setup(p, "RRTConnect").planner_params.at("range"), "50");  // the first instance
  EXPECT_EQ(omplapp_planner_setup(p, "mine").ompl_name, "RRT");                        // by its .name
  const auto defaults = omplapp_planner_setup(p, "EST");
  EXPECT_TRUE(defaults.planner_params.empty());
  EXPECT_EQ(defaults.context.at("sampler"), "obstacle_based");
  EXPECT_NE(defaults.origin.find("OMPL's defaults"), std::string::npos);
  try {
    omplapp_planner_setup(p, "Nope");
    FAIL() << "expected an InputError";
  } catch (const rrrt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown planner 'omplapp:Nope'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mine"), std::string::npos) << e.what();
  }
}
