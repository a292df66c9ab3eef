#include "common/backend_validation.h"

#include "planning/certification/path_check.h"
#include "planning/space/random.h"
#include "planning/space/se3_space.h"

#include "geometry/input_error.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

namespace rrrt::validation {
namespace {

using geometry::CollisionBackend;
using geometry::Pose;
using planning::counts_as_collision;
using planning::Rng;
using planning::sample_uniform_pose;
using planning::slerp_interpolate;
using Clock = std::chrono::steady_clock;

struct Timed {
  bool collide = false;
  double seconds = 0;
};

Timed timed_collide(const CollisionBackend& backend, const Pose& pose) {
  geometry::CollisionResult result;
  const auto t0 = Clock::now();
  backend.collide(pose, geometry::CollisionRequest{}, result);
  const auto t1 = Clock::now();
  return {counts_as_collision(result), std::chrono::duration<double>(t1 - t0).count()};
}

double distance_or_nan(const CollisionBackend& backend, const Pose& pose, double* seconds = nullptr) {
  if (!backend.capabilities().distance) return std::nan("");
  geometry::DistanceResult result;
  const auto t0 = Clock::now();
  backend.distance(pose, geometry::DistanceRequest{}, result);
  if (seconds) *seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return result.distance;
}

/// A pose in the contact space: bisection on the motion from a free pose to
/// a colliding one (exact answers) until the two ends no longer differ in
/// double, returning the free end or the colliding end.
Pose bisect_to_contact(const CollisionBackend& exact, const Pose& free_pose, const Pose& colliding, bool want_free) {
  double lo = 0, hi = 1;  // lo free, hi colliding
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if (exact.in_collision(slerp_interpolate(free_pose, colliding, mid)))
      hi = mid;
    else
      lo = mid;
  }
  return slerp_interpolate(free_pose, colliding, want_free ? lo : hi);
}

void report(const ValidationProgress& progress, const std::string& stage, std::size_t done, std::size_t total) {
  if (progress) progress(stage, done, total);
}

/// Near-contact poses: bisect between a random free and a random colliding
/// pose (the start when no free pose turns up), alternating which side of
/// the contact the pose is taken from.
void add_near_contact_poses(const CollisionBackend& exact, const geometry::Bounds3& bounds, const Pose& start,
                            std::size_t samples, Rng& rng, std::vector<std::pair<std::string, Pose>>& poses,
                            const ValidationProgress& progress) {
  const bool start_free = !exact.in_collision(start);
  for (std::size_t i = 0; i < samples; ++i) {
    report(progress, "validate: near-contact poses", i, samples);
    std::optional<Pose> free_pose, colliding;
    for (int tries = 0; tries < 1000 && (!free_pose || !colliding); ++tries) {
      const Pose p = sample_uniform_pose(rng, bounds);
      if (exact.in_collision(p)) {
        if (!colliding) colliding = p;
      } else if (!free_pose) {
        free_pose = p;
      }
    }
    if (!free_pose && start_free) free_pose = start;
    if (!free_pose || !colliding) break;  // no contact space to sample: uniform poses only
    poses.emplace_back("near-contact", bisect_to_contact(exact, *free_pose, *colliding, i % 2 == 0));
  }
  report(progress, "validate: near-contact poses", samples, samples);
}

void add_counts(ValidationCounts& total, const ValidationCounts& part) {
  total.poses += part.poses;
  total.agree += part.agree;
  total.false_positive += part.false_positive;
  total.false_negative += part.false_negative;
  total.exact_collisions += part.exact_collisions;
}

/// One approximate backend's collision answers on every pose (timed),
/// against the exact answers: the counts per set and the disagreements with
/// both distances.
void compare_collisions(const CollisionBackend& exact, const CollisionBackend& approximate, const BackendValidation& v,
                        ApproximateReport& out, const ValidationProgress& progress) {
  const auto& poses = v.poses;
  const std::string stage = "validate: " + approximate.name() + " collision queries";
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (i % 64 == 0) report(progress, stage, i, poses.size());
    const auto& [set, pose] = poses[i];
    const bool truth = v.exact_answers[i];
    const Timed b = timed_collide(approximate, pose);
    out.collision_time += b.seconds;
    ValidationCounts& s = set == "uniform" ? out.uniform : out.near_contact;
    ++s.poses;
    s.exact_collisions += truth;
    if (truth == b.collide) {
      ++s.agree;
      continue;
    }
    (b.collide ? s.false_positive : s.false_negative)++;
    Disagreement d;
    d.backend = approximate.name();
    d.set = set;
    d.index = i;
    d.pose = pose;
    d.exact = truth;
    d.approximate = b.collide;
    d.exact_distance = distance_or_nan(exact, pose);
    d.approximate_distance = distance_or_nan(approximate, pose);
    out.disagreements.push_back(d);
  }
  report(progress, stage, poses.size(), poses.size());
  add_counts(out.all, out.uniform);
  add_counts(out.all, out.near_contact);
}

/// The exact answers on every pose (timed), and the exact distance of every
/// free pose when asked for.
void exact_answers(const CollisionBackend& exact, BackendValidation& v, bool clearances,
                   const ValidationProgress& progress) {
  for (std::size_t i = 0; i < v.poses.size(); ++i) {
    if (i % 64 == 0) report(progress, "validate: exact collision queries", i, v.poses.size());
    const Timed a = timed_collide(exact, v.poses[i].second);
    v.exact_collision_time += a.seconds;
    v.exact_answers.push_back(a.collide);
    if (clearances) v.exact_clearances.push_back(a.collide ? 0.0 : distance_or_nan(exact, v.poses[i].second));
  }
  report(progress, "validate: exact collision queries", v.poses.size(), v.poses.size());
}

/// Timing on each pose set (both backends, the same poses, up to 1000 of
/// each): distance and its error, and the certification query (exact
/// clearance at one motion resolution, v.tolerance) against the approximate
/// collision query, the cheapest thing the approximate backend could answer
/// instead.
void time_distance_and_clearance(const CollisionBackend& exact, const CollisionBackend& approximate,
                                 const BackendValidation& v, ApproximateReport& out,
                                 const ValidationProgress& progress) {
  const auto& poses = v.poses;
  const std::string stage = "validate: " + approximate.name() + " distance and clearance queries";
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (i % 32 == 0) report(progress, stage, i, poses.size());
    ValidationTimes& t = out.times[poses[i].first];
    if (t.n >= 1000) continue;
    double ta = 0, tb = 0;
    const double da = distance_or_nan(exact, poses[i].second, &ta);
    const double db = distance_or_nan(approximate, poses[i].second, &tb);
    t.exact_distance += ta;
    t.approximate_distance += tb;
    const double error = std::abs(db - da);
    if (std::isfinite(error)) {
      t.max_distance_error = std::max(t.max_distance_error, error);
      t.sum_distance_error += error;
    }
    geometry::ClearanceRequest request;
    request.translation = v.tolerance;
    geometry::ClearanceResult clear;
    const auto t0 = Clock::now();
    exact.clearance(poses[i].second, request, clear);
    t.exact_clearance += std::chrono::duration<double>(Clock::now() - t0).count();
    t.approximate_collision += timed_collide(approximate, poses[i].second).seconds;
    ++t.n;
  }
  report(progress, stage, poses.size(), poses.size());
}

}  // namespace

BackendValidation validate_backends(const CollisionBackend& exact,
                                    const std::vector<const CollisionBackend*>& approximate,
                                    const geometry::Bounds3& bounds, const Pose& start, std::size_t samples,
                                    std::uint64_t seed, const ValidationProgress& progress,
                                    const ValidationOptions& options) {
  BackendValidation v;
  Rng rng(seed);  // one generator: the uniform poses, then the near-contact ones
  v.poses.reserve(2 * samples);
  for (std::size_t i = 0; i < samples; ++i) v.poses.emplace_back("uniform", sample_uniform_pose(rng, bounds));
  add_near_contact_poses(exact, bounds, start, samples, rng, v.poses, progress);
  exact_answers(exact, v, options.exact_clearances, progress);
  // The clearance of the timed certification queries: 1% of the bounds' largest extent.
  v.tolerance = 0.01 * bounds.extent().maxCoeff();
  for (const CollisionBackend* backend : approximate) {
    ApproximateReport r;
    r.name = backend->name();
    compare_collisions(exact, *backend, v, r, progress);
    r.has_distance = exact.capabilities().distance && backend->capabilities().distance;
    if (r.has_distance) time_distance_and_clearance(exact, *backend, v, r, progress);
    v.backends.push_back(std::move(r));
  }
  return v;
}

std::vector<SuiteRow> validate_suite(const std::vector<datasets::DegenerateCase>& cases,
                                     const std::vector<std::string>& approximate, const ValidationProgress& progress) {
  const auto answer = [](const CollisionBackend& b, const Pose& pose) {
    return SuiteAnswer{b.in_collision(pose), distance_or_nan(b, pose)};
  };
  std::vector<SuiteRow> rows;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    report(progress, "validate: degenerate suite", i, cases.size());
    const auto& c = cases[i];
    SuiteRow row;
    row.c = &c;
    row.exact = answer(*geometry::make_collision_backend("cgal", c.scene), c.pose);
    for (const auto& name : approximate)
      row.approximate.push_back(answer(*geometry::make_collision_backend(name, c.scene), c.pose));
    rows.push_back(row);
  }
  report(progress, "validate: degenerate suite", cases.size(), cases.size());
  return rows;
}

std::vector<std::string> approximate_backend_list(const std::string& list, const std::string& option) {
  const auto known = geometry::collision_backend_names();
  std::vector<std::string> names;
  std::size_t from = 0;
  while (from <= list.size()) {
    const std::size_t comma = std::min(list.find(',', from), list.size());
    const std::string name = list.substr(from, comma - from);
    from = comma + 1;
    std::string expected;
    for (const auto& n : known)
      if (n != "cgal") expected += (expected.empty() ? "" : ", ") + n;
    if (name == "cgal")
      throw InputError(option + ": 'cgal' is the exact reference every backend is compared with; expected " +
                       "approximate backends (" + expected + ")");
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw InputError(option + ": unknown collision backend '" + name + "', expected a comma-separated list of " +
                       expected);
    if (std::find(names.begin(), names.end(), name) != names.end())
      throw InputError(option + ": backend '" + name + "' is named twice");
    names.push_back(name);
  }
  return names;
}

}  // namespace rrrt::validation
