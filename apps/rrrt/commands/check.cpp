// rrrt check PROBLEM.cfg [--start] [--goal] [--pose x y z qx qy qz qw]
//                        [--path FILE [--resolution D | --certify]] [--backend cgal|fcl]
// Collision checks of robot poses (and of a path's motions) in a problem;
// --certify proves a path's motions free as the planners do.
#include "common/plan_run.h"
#include "rrrt/command.h"
#include "rrrt/progress.h"

#include "datasets/path_file.h"
#include "datasets/problem_file.h"
#include "datasets/problem_scene.h"
#include "geometry/collision_backend.h"
#include "geometry/input_error.h"
#include "planning/certification/path_certification.h"
#include "planning/certification/path_check.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

namespace rrrt::app {
namespace {

using geometry::Pose;

std::string num(double x, int digits = 10) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
  return buffer;
}

std::string vec(const Eigen::Vector3d& v) { return "(" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + ")"; }

// Warns (stderr) when the robot's origin is outside the problem's volume.
void warn_bounds(const datasets::Problem& problem, const std::string& what, const Pose& pose) {
  if (problem.bounds.contains(pose.translation)) return;
  std::cerr << "rrrt check: warning: " << what << " position " << vec(pose.translation)
            << " is outside the problem's volume " << vec(problem.bounds.min) << " - " << vec(problem.bounds.max)
            << "\n";
}

int check_path(const datasets::Problem& problem, const geometry::CollisionBackend& backend, double radius,
               const std::string& file, double resolution, bool quiet) {
  const std::vector<Pose> poses = datasets::read_path(file);
  std::cout << "path " << file << ": " << poses.size() << " poses, " << poses.size() - 1 << " segments, checked every "
            << num(resolution, 6) << " of robot-point displacement (scene units)\n";
  ProgressLine progress("check: segments", quiet);
  const planning::DiscretePathCheck c =
      planning::check_path_discrete(backend, problem.bounds, poses, radius, resolution,
                                    [&progress](std::size_t i, std::size_t n) { progress.update(i, n); });
  progress.finish();
  // At most 5 warnings.
  for (std::size_t k = 0; k < c.out_of_bounds.size() && k < 5; ++k)
    warn_bounds(problem, "path pose " + std::to_string(c.out_of_bounds[k]), poses[c.out_of_bounds[k]]);
  for (const auto& hit : c.colliding_poses)
    std::cout << "path pose " << hit.index << ": " << planning::describe_collision(hit.result) << "\n";
  for (const auto& hit : c.colliding_segments)
    std::cout << "path segment " << hit.segment << "-" << hit.segment + 1 << ": "
              << planning::describe_collision(hit.result) << " at t = " << num(hit.t, 6) << "\n";
  if (c.out_of_bounds.size() > 5)
    std::cerr << "rrrt check: warning: " << c.out_of_bounds.size() << " path poses are outside the problem's volume\n";
  const std::string checked =
      std::to_string(c.poses) + " poses and " + std::to_string(c.interpolated) + " interpolated poses checked";
  if (c.free()) {
    std::cout << "path: free (" << checked << ")\n";
    return 0;
  }
  std::cout << "path: in collision (" << c.colliding_poses.size() << " of " << c.poses << " poses, "
            << c.colliding_segments.size() << " of " << c.segments << " segments; " << checked << ")\n";
  return 1;
}

// The planners' certification (planning::certify_path, exact backend) of
// every segment, stopping at the first that is not certified.
int certify_path_file(const datasets::Problem& problem, const geometry::Scene& scene, const std::string& file) {
  const std::vector<Pose> poses = datasets::read_path(file);
  const auto certifier = geometry::make_collision_backend("cgal", scene);
  std::cout << "path " << file << ": " << poses.size() << " poses, " << (poses.size() - 1)
            << " segments, certified by clearance windows (exact backend cgal)\n";
  planning::PlannerStatistics stats;
  const planning::PathCertification c = certify_problem_path(problem, scene, *certifier, poses, stats);
  if (c.certified) {
    std::cout << "path: certified (every segment proven collision-free; " << stats.clearance_count
              << " clearance queries)\n";
    return 0;
  }
  if (c.segments == 0) {
    std::cout << "path: not certified: a path needs at least 2 poses (it has " << poses.size() << ")\n";
    return 1;
  }
  const Pose& q = c.failure_pose;
  const auto& r = q.rotation;
  const std::string pose = num(q.translation.x(), 17) + " " + num(q.translation.y(), 17) + " " +
                           num(q.translation.z(), 17) + " " + num(r.x(), 17) + " " + num(r.y(), 17) + " " +
                           num(r.z(), 17) + " " + num(r.w(), 17);
  const std::string segment = std::to_string(c.first_failure) + "-" + std::to_string(c.first_failure + 1);
  if (c.failure.outcome == planning::CertificationOutcome::Collision) {
    std::cout << "path: collides at segment " << segment << ", s = " << num(c.failure.s, 17) << "\n"
              << "colliding pose: " << pose << "\n"
              << "  (rrrt check " << problem.file << " --pose " << pose << ")\n";
  } else {
    std::cout << "path: not certified: segment " << segment << ": " << c.failure.reason << "\n"
              << "stopped at s = " << num(c.failure.s, 17) << ", pose: " << pose << "\n";
  }
  return 1;
}

int run(const Args& args) {
  const std::string cfg = args.single_positional("PROBLEM.cfg");
  const bool start = args.has("--start"), goal = args.has("--goal"), pose = args.has("--pose"),
             path = args.has("--path");
  if (!start && !goal && !pose && !path)
    throw InputError("nothing to check (give --start, --goal, --pose x y z qx qy qz qw or --path FILE)");
  if (args.has("--resolution") && !path) throw InputError("--resolution applies to --path only");
  const bool certify = args.has("--certify");
  if (certify && !path) throw InputError("--certify applies to --path only");
  if (certify && args.has("--resolution"))
    throw InputError("--resolution sets the discrete check's step; --certify proves every motion and takes none");
  Pose given;
  if (pose) {
    const std::vector<double> v = args.numbers("--pose");
    std::array<double, 7> values{};
    std::copy(v.begin(), v.end(), values.begin());
    try {
      given = datasets::pose_from_values(values);
    } catch (const InputError& e) {
      throw InputError(std::string("--pose: ") + e.what());
    }
  }

  const datasets::Problem problem = datasets::read_problem(cfg);
  datasets::SceneLoadInfo info;
  const geometry::Scene scene = datasets::load_scene(problem, &info);
  const std::string backend_name = args.text("--backend", "cgal");
  const auto backend = geometry::make_collision_backend(backend_name, scene);

  std::cout << "problem " << problem.name << ": robot " << scene.robot.num_triangles() << " triangles, world "
            << scene.obstacles.front().num_triangles() << " triangles; backend " << backend->name()
            << (backend->capabilities().exact ? " (exact)" : " (approximate)") << "\n";

  const auto report = [&](const std::string& what, const Pose& p) {
    warn_bounds(problem, what, p);
    geometry::CollisionResult result;
    backend->collide(p, geometry::CollisionRequest{}, result);
    std::cout << what << ": " << planning::describe_collision(result) << "\n";
  };
  if (start) report("start", problem.start);
  if (goal) report("goal", problem.goal);
  if (pose) report("pose", given);
  if (!path) return 0;
  if (certify) return certify_path_file(problem, scene, args.text("--path", ""));
  const double resolution =
      args.number_in("--resolution", planning::default_check_resolution(problem.bounds), 1e-9, 1e300);
  return check_path(problem, *backend, planning::robot_radius(scene.robot), args.text("--path", ""), resolution,
                    args.has("--quiet"));
}

const CommandRegistrar registrar({
    "check",
    "collision-check robot poses (start, goal, a pose, a path file) in a problem",
    "PROBLEM.cfg [--start] [--goal] [--pose x y z qx qy qz qw] [--path FILE [--resolution D | --certify]] [--backend "
    "NAME]",
    {
        {"--start", 0, "", "check the problem's start pose"},
        {"--goal", 0, "", "check the problem's goal pose"},
        {"--pose", 7, "x y z qx qy qz qw", "check this pose (position, unit quaternion with w last)"},
        {"--path", 1, "FILE",
         "check every pose of an OMPL.app .path file and the motions between them; exit 1 if any collides"},
        {"--certify", 0, "",
         "--path: prove every motion collision-free as the planners do (windows of exact clearance queries); "
         "exit 0 certified, 1 with the first colliding segment, its parameter s and pose, or not certified "
         "with the reason"},
        {"--resolution", 1, "D",
         "--path: largest robot-point displacement between checked poses, scene units (default: 1% of the volume's "
         "diagonal)"},
        {"--backend", 1, "NAME", "collision backend: cgal (exact, default), fcl or bullet (approximate)"},
        quiet_option(),
    },
    run,
});

}  // namespace
}  // namespace rrrt::app
