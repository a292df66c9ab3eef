#include "planning/certification/local_planner.h"

#include "geometry/input_error.h"
#include "planning/base/parameter_set.h"
#include "planning/space/interpolation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <sstream>
#include <stdexcept>

namespace rrrt::planning {

namespace {

using Clock = std::chrono::steady_clock;

// Adds the wall time of a scope to a statistic and counts it.
class ScopedLinking {
 public:
  explicit ScopedLinking(PlannerStatistics& s) : s_(s), t0_(Clock::now()) {}
  ~ScopedLinking() {
    s_.linking_time += std::chrono::duration<double>(Clock::now() - t0_).count();
    ++s_.linking_count;
  }
  ScopedLinking(const ScopedLinking&) = delete;
  ScopedLinking& operator=(const ScopedLinking&) = delete;

 private:
  PlannerStatistics& s_;
  Clock::time_point t0_;
};

}  // namespace

LocalPlanner::LocalPlanner(const Se3Space& space, MeteredBackend& checker, MeteredBackend& certifier,
                           LocalPlannerSettings settings, PlannerStatistics& stats)
    : space_(&space),
      checker_(&checker),
      settings_(settings),
      stats_(&stats),
      certifier_(space, certifier.backend(),
                 CertifierSettings{settings.certify_min_clearance, settings.certify_max_steps}) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v))
      throw InputError(std::string("local planner: ") + name + " must be a positive finite number, got " +
                       format_number(v));
  };
  positive(settings_.resolution, "resolution");
  positive(settings_.contact_tolerance, "contact_tolerance");
  if (settings_.certify_threads == 0) throw InputError("local planner: certify_threads must be at least 1");
}

bool LocalPlanner::is_valid(const geometry::Pose& q) {
  return space_->satisfies_bounds(q) && !checker_->in_collision(q);
}

bool LocalPlanner::valid_at(const geometry::Pose& a, const geometry::Pose& b, double s) {
  return is_valid(interpolate(a, b, s));
}

std::uint64_t LocalPlanner::intervals(const geometry::Pose& a, const geometry::Pose& b) const {
  const double length = motion_length_bound(space_->metric(), a, b);
  const double n = std::ceil(length / settings_.resolution);
  // A motion longer than 2^40 resolutions is a setting error; cap to stay finite.
  return static_cast<std::uint64_t>(std::clamp(n, 1.0, 1099511627776.0));
}

bool LocalPlanner::check_motion(const geometry::Pose& a, const geometry::Pose& b) {
  ScopedLinking scope(*stats_);
  if (!is_valid(b)) return false;
  const std::uint64_t n = intervals(a, b);
  // Breadth-first bisection of [0, n]: midpoints of ever finer halves.
  std::deque<std::pair<std::uint64_t, std::uint64_t>> open{{0, n}};
  std::uint64_t checked = 0;
  while (!open.empty()) {
    const auto [lo, hi] = open.front();
    open.pop_front();
    if (hi - lo < 2) continue;
    if (interrupted(++checked)) return false;
    const std::uint64_t mid = lo + (hi - lo) / 2;
    if (!valid_at(a, b, static_cast<double>(mid) / static_cast<double>(n))) return false;
    open.emplace_back(lo, mid);
    open.emplace_back(mid, hi);
  }
  return true;
}

ContactSearch LocalPlanner::find_contact(const geometry::Pose& a, const geometry::Pose& b, bool refine) {
  ScopedLinking scope(*stats_);
  ContactSearch out;
  const std::uint64_t n = intervals(a, b);
  const double length = motion_length_bound(space_->metric(), a, b);
  double lo = 0, hi = 1;
  bool hit = false;
  for (std::uint64_t k = 1; k <= n; ++k) {
    const double s = static_cast<double>(k) / static_cast<double>(n);
    if (interrupted(k)) {
      // Out of budget: report contact at the last configuration known valid.
      out.collided = true;
      out.s_free = static_cast<double>(k - 1) / static_cast<double>(n);
      out.s_collision = s;
      out.last_free = interpolate(a, b, out.s_free);
      return out;
    }
    ++out.checks;
    const bool ok = k == n ? is_valid(b) : valid_at(a, b, s);
    if (!ok) {
      hi = s;
      lo = static_cast<double>(k - 1) / static_cast<double>(n);
      hit = true;
      break;
    }
  }
  if (!hit) {
    out.collided = false;
    out.s_free = 1;
    out.s_collision = 1;
    out.last_free = b;
    return out;
  }
  // Bisection: lo valid (or the start), hi invalid.
  while (refine && (hi - lo) * length > settings_.contact_tolerance) {
    const double mid = 0.5 * (lo + hi);
    if (!(mid > lo && mid < hi)) break;  // parameter resolution exhausted
    ++out.checks;
    if (valid_at(a, b, mid))
      lo = mid;
    else
      hi = mid;
  }
  out.collided = true;
  out.s_free = lo;
  out.s_collision = hi;
  out.last_free = interpolate(a, b, lo);
  return out;
}

void LocalPlanner::record(const Certification& c) {
  stats_->clearance_count += c.steps;
  stats_->clearance_time += c.clearance_time;
  stats_->collision_count += c.collision_queries;
  stats_->collision_time += c.collision_time;
  stats_->collision_tests += c.collision_tests;
  stats_->proximity_tests += c.clearance_tests;
  stats_->certification_work += query_work(c.collision_tests, c.clearance_tests, c.collision_queries + c.steps);
}

Certification LocalPlanner::certify(const geometry::Pose& a, const geometry::Pose& b, const Termination* stop,
                                    const Progress* progress) {
  std::function<bool()> check;
  if (stop != nullptr && progress != nullptr) check = [stop, progress] { return (*stop)(*progress); };
  Certification c = certifier_.certify(a, b, check);
  record(c);
  return c;
}

std::vector<Certification> LocalPlanner::certify_in_order(
    const std::vector<std::pair<geometry::Pose, geometry::Pose>>& motions, const Termination* stop,
    const Progress* progress) {
  std::function<bool()> check;
  if (stop != nullptr && progress != nullptr) check = [stop, progress] { return (*stop)(*progress); };
  std::vector<Certification> out = certifier_.certify_in_order(motions, settings_.certify_threads, check);
  for (const Certification& c : out) record(c);
  return out;
}

}  // namespace rrrt::planning
