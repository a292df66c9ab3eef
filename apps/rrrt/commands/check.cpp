// rrrt check PROBLEM.cfg [--start] [--goal] [--pose x y z qx qy qz qw]
//                        [--path FILE [--resolution D | --certify]] [--backend cgal|fcl]
// Collision checks of robot poses (and of a path's motions) in a problem;
// --certify proves a path's motions free as the planners do.
#include "rrrt/command.h"
#include "rrrt/progress.h"

#include "datasets/path_file.h"
#include "datasets/problem_file.h"
#include "datasets/problem_scene.h"
#include "geometry/collision_backend.h"
#include "geometry/disp.h"
#include "geometry/input_error.h"
#include "planning/path_certification.h"
#include "planning/se3_space.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

namespace rrrt::app {
namespace {

using geometry::CollisionResult;
using geometry::Pose;

std::string num(double x, int digits = 10) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
  return buffer;
}

std::string vec(const Eigen::Vector3d& v) { return "(" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + ")"; }

// "free", or "in collision (...)" with the witness.
std::string describe(const CollisionResult& r) {
  if (r.status == geometry::QueryStatus::Undecided) return "undecided (counted as in collision)";
  if (!r.in_collision) return "free";
  if (r.by_containment)
    return "in collision (contained: the robot and obstacle " + std::to_string(r.containing_obstacle) +
           " are one inside the other, no surface contact)";
  if (r.pairs.empty()) return "in collision";
  const auto& p = r.pairs.front();
  return "in collision (robot triangle " + std::to_string(p.robot_triangle) + ", obstacle " + std::to_string(p.obstacle) +
         " triangle " + std::to_string(p.obstacle_triangle) + ")";
}

bool collides(const CollisionResult& r) {
  return r.in_collision || r.status == geometry::QueryStatus::Undecided;
}

class Checker {
 public:
  Checker(const datasets::Problem& problem, const geometry::CollisionBackend& backend, double robot_radius)
      : problem_(problem), backend_(backend), robot_radius_(robot_radius) {}

  CollisionResult check(const Pose& pose) const {
    CollisionResult result;
    backend_.collide(pose, geometry::CollisionRequest{}, result);
    return result;
  }

  bool in_bounds(const Pose& pose) const { return problem_.bounds.contains(pose.translation); }

  // Warns (stderr) when the robot's origin is outside the problem's volume.
  void warn_bounds(const std::string& what, const Pose& pose) const {
    if (in_bounds(pose)) return;
    std::cerr << "rrrt check: warning: " << what << " position " << vec(pose.translation)
              << " is outside the problem's volume " << vec(problem_.bounds.min) << " - " << vec(problem_.bounds.max)
              << "\n";
  }

  // Number of equal steps for a motion so that no robot point moves more than
  // `resolution` between consecutive poses: translation linear, rotation by
  // slerp, so a step moves a point at radius r by at most
  // |dt|/n + 2 sin(theta/(2n)) r <= (|dt| + theta r)/n.
  long long steps(const Pose& a, const Pose& b, double resolution) const {
    const double bound = (b.translation - a.translation).norm() + Pose::rotation_angle_between(a, b) * robot_radius_;
    return std::max(1LL, static_cast<long long>(std::ceil(bound / resolution)));
  }

  static Pose interpolate(const Pose& a, const Pose& b, double t) {
    return Pose(a.translation + t * (b.translation - a.translation), a.rotation.slerp(t, b.rotation).normalized());
  }

 private:
  const datasets::Problem& problem_;
  const geometry::CollisionBackend& backend_;
  double robot_radius_;
};

int check_path(const Checker& checker, const std::string& file, double resolution, bool quiet) {
  const std::vector<Pose> poses = datasets::read_path(file);
  const std::size_t segments = poses.size() - 1;
  std::cout << "path " << file << ": " << poses.size() << " poses, " << segments
            << " segments, checked every " << num(resolution, 6)
            << " of robot-point displacement (scene units)\n";
  std::size_t bad_poses = 0, bad_segments = 0, out_of_bounds = 0;
  long long interpolated = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    // The volume is a box, so interpolated positions are inside when both
    // ends are: only the poses themselves are tested. At most 5 warnings.
    if (!checker.in_bounds(poses[i]) && ++out_of_bounds <= 5) checker.warn_bounds("path pose " + std::to_string(i), poses[i]);
    const CollisionResult r = checker.check(poses[i]);
    if (collides(r)) {
      ++bad_poses;
      std::cout << "path pose " << i << ": " << describe(r) << "\n";
    }
  }
  ProgressLine progress("check: segments", quiet);
  for (std::size_t i = 0; i < segments; ++i) {
    progress.update(i, segments);
    const long long n = checker.steps(poses[i], poses[i + 1], resolution);
    for (long long k = 1; k < n; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(n);
      const CollisionResult r = checker.check(Checker::interpolate(poses[i], poses[i + 1], t));
      ++interpolated;
      if (collides(r)) {
        ++bad_segments;
        progress.finish();
        std::cout << "path segment " << i << "-" << i + 1 << ": " << describe(r) << " at t = " << num(t, 6) << "\n";
        break;
      }
    }
  }
  progress.finish();
  if (out_of_bounds > 5) std::cerr << "rrrt check: warning: " << out_of_bounds << " path poses are outside the problem's volume\n";
  const std::string checked = std::to_string(poses.size()) + " poses and " + std::to_string(interpolated) +
                              " interpolated poses checked";
  if (bad_poses == 0 && bad_segments == 0) {
    std::cout << "path: free (" << checked << ")\n";
    return 0;
  }
  std::cout << "path: in collision (" << bad_poses << " of " << poses.size() << " poses, " << bad_segments << " of "
            << segments << " segments; " << checked << ")\n";
  return 1;
}

// The planners' certification (planning::certify_path, exact backend) of
// every segment, stopping at the first that is not certified.
int certify_path_file(const datasets::Problem& problem, const geometry::Scene& scene, const std::string& file) {
  const std::vector<Pose> poses = datasets::read_path(file);
  std::shared_ptr<const planning::Se3Space> space;
  try {
    space = std::make_shared<const planning::Se3Space>(problem.bounds,
                                                       std::make_shared<const geometry::DispMetric>(scene.robot));
  } catch (const InputError& e) {
    throw InputError(e.what(), problem.file);
  }
  const auto certifier = geometry::make_collision_backend("cgal", scene);
  std::cout << "path " << file << ": " << poses.size() << " poses, " << (poses.size() - 1)
            << " segments, certified by clearance windows (exact backend cgal)\n";
  planning::PlannerStatistics stats;
  const planning::PathCertification c = planning::certify_path(*space, *certifier, poses, nullptr, stats, true);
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

  double radius = 0;
  for (const auto& v : scene.robot.vertices) radius = std::max(radius, v.norm());
  const Checker checker(problem, *backend, radius);
  std::cout << "problem " << problem.name << ": robot " << scene.robot.num_triangles() << " triangles, world "
            << scene.obstacles.front().num_triangles() << " triangles; backend " << backend->name()
            << (backend->capabilities().exact ? " (exact)" : " (approximate)") << "\n";

  const auto report = [&](const std::string& what, const Pose& p) {
    checker.warn_bounds(what, p);
    std::cout << what << ": " << describe(checker.check(p)) << "\n";
  };
  if (start) report("start", problem.start);
  if (goal) report("goal", problem.goal);
  if (pose) report("pose", given);
  if (!path) return 0;
  if (certify) return certify_path_file(problem, scene, args.text("--path", ""));
  const double diagonal = problem.bounds.extent().norm();
  const double fallback = diagonal > 0 ? 0.01 * diagonal : 1.0;
  const double resolution = args.number_in("--resolution", fallback, 1e-9, 1e300);
  return check_path(checker, args.text("--path", ""), resolution, args.has("--quiet"));
}

const CommandRegistrar registrar({
    "check",
    "collision-check robot poses (start, goal, a pose, a path file) in a problem",
    "PROBLEM.cfg [--start] [--goal] [--pose x y z qx qy qz qw] [--path FILE [--resolution D | --certify]] [--backend NAME]",
    {
        {"--start", 0, "", "check the problem's start pose"},
        {"--goal", 0, "", "check the problem's goal pose"},
        {"--pose", 7, "x y z qx qy qz qw", "check this pose (position, unit quaternion with w last)"},
        {"--path", 1, "FILE", "check every pose of an OMPL.app .path file and the motions between them; exit 1 if any collides"},
        {"--certify", 0, "",
         "--path: prove every motion collision-free as the planners do (windows of exact clearance queries); "
         "exit 0 certified, 1 with the first colliding segment, its parameter s and pose, or not certified "
         "with the reason"},
        {"--resolution", 1, "D",
         "--path: largest robot-point displacement between checked poses, scene units (default: 1% of the volume's diagonal)"},
        {"--backend", 1, "NAME", "collision backend: cgal (exact, default) or fcl (approximate)"},
        quiet_option(),
    },
    run,
});

}  // namespace
}  // namespace rrrt::app
