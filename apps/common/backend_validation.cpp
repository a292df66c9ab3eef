#include "common/backend_validation.h"

#include "planning/certification/path_check.h"
#include "planning/space/random.h"
#include "planning/space/se3_space.h"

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

/// Both backends' collision answers on every pose (timed): the counts per
/// set and the disagreements with both distances.
void compare_collisions(const CollisionBackend& exact, const CollisionBackend& approximate, BackendValidation& out,
                        const ValidationProgress& progress) {
  const auto& poses = out.poses;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (i % 64 == 0) report(progress, "validate: collision queries", i, poses.size());
    const auto& [set, pose] = poses[i];
    const Timed a = timed_collide(exact, pose);
    const Timed b = timed_collide(approximate, pose);
    out.exact_collision_time += a.seconds;
    out.approximate_collision_time += b.seconds;
    ValidationCounts& s = set == "uniform" ? out.uniform : out.near_contact;
    ++s.poses;
    s.exact_collisions += a.collide;
    if (a.collide == b.collide) {
      ++s.agree;
      continue;
    }
    (b.collide ? s.false_positive : s.false_negative)++;
    Disagreement d;
    d.set = set;
    d.index = i;
    d.pose = pose;
    d.exact = a.collide;
    d.approximate = b.collide;
    d.exact_distance = distance_or_nan(exact, pose);
    d.approximate_distance = distance_or_nan(approximate, pose);
    out.disagreements.push_back(d);
  }
  report(progress, "validate: collision queries", poses.size(), poses.size());
  for (const ValidationCounts* s : {&out.uniform, &out.near_contact}) {
    out.all.poses += s->poses;
    out.all.agree += s->agree;
    out.all.false_positive += s->false_positive;
    out.all.false_negative += s->false_negative;
    out.all.exact_collisions += s->exact_collisions;
  }
}

/// Timing on each pose set (both backends, the same poses, up to 1000 of
/// each): distance, and the certification query (exact clearance at one
/// motion resolution, out.tolerance) against the approximate collision
/// query, the cheapest thing FCL could answer instead.
void time_distance_and_clearance(const CollisionBackend& exact, const CollisionBackend& approximate,
                                 BackendValidation& out, const ValidationProgress& progress) {
  const auto& poses = out.poses;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (i % 32 == 0) report(progress, "validate: distance and clearance queries", i, poses.size());
    ValidationTimes& t = out.times[poses[i].first];
    if (t.n >= 1000) continue;
    double ta = 0, tb = 0;
    distance_or_nan(exact, poses[i].second, &ta);
    distance_or_nan(approximate, poses[i].second, &tb);
    t.exact_distance += ta;
    t.approximate_distance += tb;
    geometry::ClearanceRequest request;
    request.translation = out.tolerance;
    geometry::ClearanceResult clear;
    const auto t0 = Clock::now();
    exact.clearance(poses[i].second, request, clear);
    t.exact_clearance += std::chrono::duration<double>(Clock::now() - t0).count();
    t.approximate_collision += timed_collide(approximate, poses[i].second).seconds;
    ++t.n;
  }
  report(progress, "validate: distance and clearance queries", poses.size(), poses.size());
}

}  // namespace

BackendValidation validate_backends(const CollisionBackend& exact, const CollisionBackend& approximate,
                                    const geometry::Bounds3& bounds, const Pose& start, std::size_t samples,
                                    std::uint64_t seed, const ValidationProgress& progress) {
  BackendValidation out;
  Rng rng(seed);  // one generator: the uniform poses, then the near-contact ones
  out.poses.reserve(2 * samples);
  for (std::size_t i = 0; i < samples; ++i) out.poses.emplace_back("uniform", sample_uniform_pose(rng, bounds));
  add_near_contact_poses(exact, bounds, start, samples, rng, out.poses, progress);
  compare_collisions(exact, approximate, out, progress);
  // The clearance of the timed certification queries: 1% of the bounds' largest extent.
  out.tolerance = 0.01 * bounds.extent().maxCoeff();
  if (exact.capabilities().distance && approximate.capabilities().distance)
    time_distance_and_clearance(exact, approximate, out, progress);
  return out;
}

std::vector<SuiteRow> validate_suite(const std::vector<datasets::DegenerateCase>& cases,
                                     const ValidationProgress& progress) {
  std::vector<SuiteRow> rows;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    report(progress, "validate: degenerate suite", i, cases.size());
    const auto& c = cases[i];
    const auto exact = geometry::make_collision_backend("cgal", c.scene);
    const auto fcl = geometry::make_collision_backend("fcl", c.scene);
    rows.push_back({&c, exact->in_collision(c.pose), fcl->in_collision(c.pose), distance_or_nan(*exact, c.pose),
                    distance_or_nan(*fcl, c.pose)});
  }
  report(progress, "validate: degenerate suite", cases.size(), cases.size());
  return rows;
}

}  // namespace rrrt::validation
