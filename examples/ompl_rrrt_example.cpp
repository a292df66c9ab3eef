// RRRT inside OMPL: an ompl::geometric::SimpleSetup on SE(3) for an rrrt
// problem file (OMPL.app's .cfg format, e.g. the scenes `rrrt datasets
// generate` writes), benchmarked by ompl::tools::Benchmark with rrrt's
// RrrtAsOmplPlanner beside OMPL's RRTConnect. Writes OMPL's benchmark log, which
// `ompl_benchmark_statistics LOG -d DB` turns into a Planner Arena database.
//
//   ompl_rrrt_example PROBLEM.cfg [--time S] [--runs N] [--log FILE]
//                     [--checker cgal|fcl] [--seed N] [--planners A,B,...]
//
// --planners (default RRRT,RRTConnect): RRRT and BiRRRT (rrrt's, through
// RrrtAsOmplPlanner) and OMPL's RRT, RRTConnect, KPIECE1, BKPIECE1, LBKPIECE1,
// BiTRRT, EST, SBL, STRIDE, PRM.
//
// OMPL's planners see the scene through the SI's validity checker (rrrt's
// backend `--checker`, default fcl as OMPL.app uses); RRRT searches with
// the exact backend and certifies its paths exactly. Exit 0 when the log was
// written, 1 when OMPL failed, 2 for bad input.
#include "datasets/problem_file.h"
#include "datasets/problem_scene.h"
#include "geometry/collision_backend.h"
#include "geometry/input_error.h"
#include "planning/ompl/ompl_bridge.h"
#include "planning/ompl/rrrt_as_ompl_planner.h"

#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

struct Options {
  std::string problem;
  double time = 5;
  unsigned runs = 3;
  std::string log = "ompl_rrrt_benchmark.log";
  std::string checker = "fcl";
  unsigned long seed = 1;
  std::vector<std::string> planners = {"RRRT", "RRTConnect"};
};

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (begin <= list.size()) {
    const std::size_t end = std::min(list.find(',', begin), list.size());
    if (end > begin) out.push_back(list.substr(begin, end - begin));
    begin = end + 1;
  }
  if (out.empty()) throw rrrt::InputError("--planners: no planner named in '" + list + "'");
  return out;
}

double positive_number(const std::string& flag, const std::string& text, bool integer = false) {
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(x > 0) || x > 1e9 || (integer && x != static_cast<double>(static_cast<long>(x))))
    throw rrrt::InputError(flag + ": '" + text + "' is not a positive " + (integer ? "integer" : "number"));
  return x;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw rrrt::InputError(a + " needs a value");
      return argv[++i];
    };
    if (a == "--time")
      o.time = positive_number(a, value());
    else if (a == "--runs")
      o.runs = static_cast<unsigned>(positive_number(a, value(), true));
    else if (a == "--log")
      o.log = value();
    else if (a == "--checker")
      o.checker = value();
    else if (a == "--planners")
      o.planners = split(value());
    else if (a == "--seed")
      o.seed = static_cast<unsigned long>(positive_number(a, value(), true));
    else if (!a.empty() && a[0] == '-')
      throw rrrt::InputError("unknown option '" + a + "'");
    else if (o.problem.empty())
      o.problem = a;
    else
      throw rrrt::InputError("one problem file expected, got '" + o.problem + "' and '" + a + "'");
  }
  if (o.problem.empty())
    throw rrrt::InputError(
        "usage: ompl_rrrt_example PROBLEM.cfg [--time S] [--runs N] [--log FILE] "
        "[--checker cgal|fcl] [--seed N] [--planners A,B,...]");
  return o;
}

int run(const Options& o) {
  // OMPL honours the seed only before its first random generator exists.
  ompl::RNG::setSeed(o.seed);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

  const rrrt::datasets::Problem problem = rrrt::datasets::read_problem(o.problem);
  const rrrt::geometry::Scene scene = rrrt::datasets::load_scene(problem);

  // The SE(3) space with the problem's position bounds.
  const auto space = rrrt::ompl_bridge::make_se3_space(problem.bounds);
  og::SimpleSetup setup(space);

  // OMPL's planners check states with rrrt's backend (FCL or exact CGAL).
  const std::unique_ptr<rrrt::geometry::CollisionBackend> checker =
      rrrt::geometry::make_collision_backend(o.checker, scene);
  const ob::SpaceInformationPtr si = setup.getSpaceInformation();
  si->setStateValidityChecker(std::make_shared<rrrt::ompl_bridge::BackendValidityChecker>(si, *checker));
  si->setStateValidityCheckingResolution(0.01);  // OMPL.app's default

  ob::ScopedState<> start(space), goal(space);
  rrrt::ompl_bridge::to_state(problem.start, start.get());
  rrrt::ompl_bridge::to_state(problem.goal, goal.get());
  setup.setStartAndGoalStates(start, goal);
  setup.setup();

  ompl::tools::Benchmark benchmark(setup, problem.name);
  for (const auto& name : o.planners) {
    if (name == "RRRT" || name == "BiRRRT") {
      // RRRT needs the meshes (exact contact queries), besides the SI.
      auto planner =
          std::make_shared<rrrt::ompl_bridge::RrrtAsOmplPlanner>(si, scene, "cgal", name == "RRRT" ? "rrrt" : "birrrt");
      planner->params().setParam("goal_bias", "0.05");  // any rrrt parameter, by OMPL's name
      benchmark.addPlanner(planner);
    } else {
      benchmark.addPlanner(rrrt::ompl_bridge::make_planner(name, si));  // OMPL's, by name
    }
  }
  ompl::tools::Benchmark::Request request(o.time, 4096.0, o.runs);
  request.displayProgress = false;
  request.saveConsoleOutput = false;
  benchmark.benchmark(request);
  if (!benchmark.saveResultsToFile(o.log.c_str())) {
    std::cerr << "ompl_rrrt_example: cannot write " << o.log << "\n";
    return 2;
  }

  // One line per planner: solved runs and their mean time.
  for (const auto& planner : benchmark.getRecordedExperimentData().planners) {
    unsigned solved = 0;
    double time = 0;
    for (const auto& r : planner.runs) {
      const auto s = r.find("solved BOOLEAN");
      if (s != r.end() && s->second == "1") {
        ++solved;
        time += std::stod(r.at("time REAL"));
      }
    }
    std::cout << planner.name << ": solved " << solved << " of " << planner.runs.size() << " runs";
    if (solved > 0) std::cout << ", mean time " << time / solved << " s";
    std::cout << "\n";
  }
  std::cout << "wrote " << o.log << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse(argc, argv));
  } catch (const rrrt::InputError& e) {
    std::cerr << "ompl_rrrt_example: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ompl_rrrt_example: " << e.what() << "\n";
    return 1;
  }
}
