// rrrt pd: the local generalized penetration depth PD_g at a pose: the
// retraction run to convergence from a free guess (the paper's ref. [5]).
#include "rrrt/command.h"

#include "datasets/path_file.h"
#include "datasets/problem_file.h"
#include "datasets/problem_scene.h"
#include "geometry/collision_backend.h"
#include "geometry/disp.h"
#include "geometry/input_error.h"
#include "planning/certification/local_planner.h"
#include "planning/retraction/retraction.h"
#include "planning/space/se3_space.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <iostream>

namespace rrrt::app {
namespace {

using geometry::Pose;

std::string pose_text(const Pose& p) {
  char b[256];
  std::snprintf(b, sizeof b, "%.9g %.9g %.9g %.9g %.9g %.9g %.9g", p.translation.x(), p.translation.y(),
                p.translation.z(), p.rotation.x(), p.rotation.y(), p.rotation.z(), p.rotation.w());
  return b;
}

/// A free configuration near q: random twists of growing DISP bound, the
/// free one closest to q in DISP at the first radius where one is found.
bool find_free_guess(const Pose& q, planning::LocalPlanner& local, const geometry::DispMetric& metric,
                     double max_radius, planning::Rng& rng, Pose& guess) {
  const double r = metric.radius() > 0 ? metric.radius() : 1.0;
  for (double radius = 0.05 * r; radius <= 2 * max_radius; radius *= 2) {
    bool found = false;
    double best = 0;
    for (int k = 0; k < 64; ++k) {
      planning::Twist xi;
      for (int j = 0; j < 6; ++j) xi[j] = rng.normal() * (j < 3 ? 1.0 : 1.0 / r);
      xi *= radius / planning::twist_disp_bound(xi, r);
      const Pose c = planning::apply_twist(q, xi);
      if (!local.is_valid(c)) continue;
      const double d = metric.distance(c, q);
      if (!found || d < best) {
        best = d;
        guess = c;
        found = true;
      }
    }
    if (found) return true;
  }
  return false;
}

int run_pd(const Args& args) {
  const datasets::Problem problem = datasets::read_problem(args.single_positional("PROBLEM.cfg"));
  if (!args.has("--pose")) throw InputError("--pose x y z qx qy qz qw is required");
  const Pose q = pose_option(args, "--pose");
  const geometry::Scene scene = datasets::load_scene(problem);
  const auto backend = geometry::make_collision_backend(args.text("--backend", "cgal"), scene);
  if (!backend->capabilities().contacts)
    throw InputError("--backend " + backend->name() + ": has no contact query (expected cgal)");
  const auto metric = std::make_shared<const geometry::DispMetric>(scene.robot);
  const planning::Se3Space space(problem.bounds, metric);
  planning::PlannerStatistics stats;
  planning::MeteredBackend meter(*backend, stats);
  const double r = metric->radius() > 0 ? metric->radius() : space.max_extent();
  planning::LocalPlannerSettings local_settings;
  local_settings.resolution = args.number_in("--resolution", 0.01 * r, 1e-12, 1e300);
  local_settings.contact_tolerance = args.number_in("--tolerance", 1e-4 * r, 1e-15, 1e300);
  planning::LocalPlanner local(space, meter, meter, local_settings, stats);

  if (!backend->in_collision(q)) {
    std::cout << "pose is free: PD_g = 0\n";
    return 0;
  }
  planning::Rng rng(static_cast<std::uint64_t>(args.integer("--seed", 1, 0, 1LL << 62)));
  Pose guess;
  if (args.has("--guess")) {
    guess = pose_option(args, "--guess");
    if (!local.is_valid(guess))
      throw InputError("--guess: the pose is in collision or outside the bounds (expected a free pose)");
  } else if (!find_free_guess(q, local, *metric, space.max_extent(), rng, guess)) {
    throw InputError("no free configuration found around --pose (give one with --guess)");
  }

  planning::RetractionSettings s;
  s.max_iterations = static_cast<int>(args.integer("--iterations", 200, 1, 1000000));
  s.contact_eps = args.number_in("--eps", std::max(4 * local_settings.contact_tolerance, 0.02 * r), 1e-15, 1e300);
  s.trust_region = args.number_in("--trust-region", 0.1 * r, 1e-15, 1e300);
  s.margin = local_settings.contact_tolerance;
  s.strategy = planning::parse_candidate_strategy(args.text("--strategy", "qp"));
  const planning::Retraction retraction(s);
  const planning::RetractionOutcome out = retraction.optimize(q, guess, local, meter, *metric, rng, nullptr);
  const Pose witness = out.sequence.empty() ? guess : out.sequence.back().pose;
  std::cout << "PD_g (DISP):        " << metric->distance(witness, q) << (out.converged ? "" : "  (not converged)")
            << "\n"
            << "witness (free, in contact within tolerance): " << pose_text(witness) << "\n"
            << "free guess:         " << pose_text(guess) << "  (DISP " << metric->distance(guess, q) << ")\n"
            << "iterations:         " << out.iterations << (out.converged ? ", converged" : ", iteration limit") << "\n"
            << "contact queries:    " << stats.contact_count << ", collision queries " << stats.collision_count << "\n"
            << "exact: every configuration printed passed the exact collision check; the value is a local\n"
               "minimum (an upper bound on the global PD_g) up to the contact tolerance "
            << local_settings.contact_tolerance << "\n";
  return 0;
}

const CommandRegistrar registrar({
    "pd",
    "local generalized penetration depth (DISP) at a colliding pose, by retraction",
    "PROBLEM.cfg --pose x y z qx qy qz qw [options]",
    {{"--pose", 7, "x y z qx qy qz qw", "the (colliding) robot pose"},
     {"--guess", 7, "x y z qx qy qz qw", "a free starting pose (default: searched around --pose)"},
     {"--iterations", 1, "N", "retraction iterations at most (default 200)"},
     {"--strategy", 1, "random|qp", "candidate generation (default qp: deterministic)"},
     {"--eps", 1, "D", "contact tolerance (default max(4 x tolerance, 2% of the robot radius))"},
     {"--trust-region", 1, "D", "max DISP step per iteration (default 10% of the robot radius)"},
     {"--resolution", 1, "D", "discrete motion check step (default 1% of the robot radius)"},
     {"--tolerance", 1, "D", "contact bisection tolerance (default 1e-4 x robot radius)"},
     {"--seed", 1, "S", "seed for the guess search and random candidates (default 1)"},
     {"--backend", 1, "NAME", "collision backend with contacts (default cgal)"}},
    run_pd,
});

}  // namespace
}  // namespace rrrt::app
