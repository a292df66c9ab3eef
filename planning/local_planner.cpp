#include "planning/local_planner.h"

#include "geometry/input_error.h"
#include "planning/interpolation.h"
#include "planning/parameter_set.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <sstream>
#include <stdexcept>

namespace rrrt::planning {

namespace {

using Clock = std::chrono::steady_clock;

// Rounding allowance of certification (see LocalPlanner::certify).
constexpr double kCertRel = 1e-9;
constexpr double kCertAbs = 1e-12;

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

std::string at(double s) {
  std::ostringstream o;
  o.precision(6);
  o << "s = " << s;
  return o.str();
}

}  // namespace

std::string to_string(CertificationOutcome outcome) {
  switch (outcome) {
    case CertificationOutcome::Certified: return "certified";
    case CertificationOutcome::Collision: return "collision";
    case CertificationOutcome::NotCertified: return "not certified";
  }
  return "unknown";
}

LocalPlanner::LocalPlanner(const Se3Space& space, MeteredBackend& checker, MeteredBackend& certifier,
                           LocalPlannerSettings settings, PlannerStatistics& stats)
    : space_(&space), checker_(&checker), certifier_(&certifier), settings_(settings), stats_(&stats) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v))
      throw InputError(std::string("local planner: ") + name + " must be a positive finite number, got " + format_number(v));
  };
  positive(settings_.resolution, "resolution");
  positive(settings_.contact_tolerance, "contact_tolerance");
  positive(settings_.certify_min_clearance, "certify_min_clearance");
  if (settings_.certify_max_steps == 0) throw InputError("local planner: certify_max_steps must be at least 1");
  const auto& b = space.bounds();
  coordinate_scale_ = std::max(b.min.cwiseAbs().maxCoeff(), b.max.cwiseAbs().maxCoeff()) + space.metric().radius();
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

ContactSearch LocalPlanner::find_contact(const geometry::Pose& a, const geometry::Pose& b) {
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
  while ((hi - lo) * length > settings_.contact_tolerance) {
    const double mid = 0.5 * (lo + hi);
    if (!(mid > lo && mid < hi)) break;  // parameter resolution exhausted
    ++out.checks;
    if (valid_at(a, b, mid)) lo = mid;
    else hi = mid;
  }
  out.collided = true;
  out.s_free = lo;
  out.s_collision = hi;
  out.last_free = interpolate(a, b, lo);
  return out;
}

Certification LocalPlanner::certify(const geometry::Pose& a, const geometry::Pose& b, const Termination* stop,
                                    const Progress* progress) {
  Certification out;
  if (!space_->satisfies_bounds(a) || !space_->satisfies_bounds(b)) {
    out.outcome = CertificationOutcome::Collision;
    out.s = space_->satisfies_bounds(a) ? 1 : 0;
    out.reason = "an end of the motion is outside the position bounds";
    return out;
  }
  if (!certifier_->capabilities().distance) {
    out.reason = "backend '" + certifier_->backend().name() + "' has no distance query";
    out.unsupported = true;
    return out;
  }
  const double length = motion_length_bound(space_->metric(), a, b) * (1 + 1e-12);
  const double abs_margin = kCertAbs * coordinate_scale_;
  double s = 0;
  for (;;) {
    if (out.steps >= settings_.certify_max_steps) {
      out.s = s;
      out.reason = "step limit " + std::to_string(settings_.certify_max_steps) + " reached at " + at(s);
      return out;
    }
    if (stop != nullptr && progress != nullptr && out.steps % 64 == 63 && (*stop)(*progress)) {
      out.s = s;
      out.reason = "interrupted by the termination condition at " + at(s);
      out.interrupted = true;
      return out;
    }
    const geometry::Pose q = interpolate(a, b, s);
    const double remaining = length * (1 - s);
    geometry::DistanceRequest request;
    // Anything at least this far certifies the rest at once: no need to resolve it.
    request.upper_bound = (remaining + abs_margin) * (1 + 2 * kCertRel) + settings_.certify_min_clearance;
    geometry::DistanceResult result;
    try {
      certifier_->distance(q, request, result);
    } catch (const std::logic_error& e) {
      out.s = s;
      out.reason = e.what();
      out.unsupported = true;
      return out;
    }
    ++out.steps;
    if (result.status == geometry::QueryStatus::Undecided) {
      out.s = s;
      out.reason = "distance query undecided at " + at(s);
      return out;
    }
    if (result.guarantee == geometry::Guarantee::Approximate) {
      out.s = s;
      out.reason = "backend '" + certifier_->backend().name() + "' distance is approximate";
      out.unsupported = true;
      return out;
    }
    const double d = result.distance;
    out.min_clearance = std::min(out.min_clearance, d);
    if (!(d > 0)) {
      out.outcome = CertificationOutcome::Collision;
      out.s = s;
      out.reason = "in collision at " + at(s);
      return out;
    }
    const double step = d * (1 - kCertRel) - abs_margin;
    if (step > remaining) {
      out.outcome = CertificationOutcome::Certified;
      out.s = 1;
      return out;
    }
    if (step < settings_.certify_min_clearance) {
      // Stalled against an obstacle. Probe just ahead (geometrically growing
      // steps, exact collision checks) to tell a hit from a graze.
      for (double ahead = settings_.certify_min_clearance / length; ahead <= 1e6 * settings_.certify_min_clearance / length;
           ahead *= 4) {
        const double sp = std::min(1.0, s + ahead);
        if (!valid_at(a, b, sp)) {
          out.outcome = CertificationOutcome::Collision;
          out.s = sp;
          out.reason = "in collision at " + at(sp);
          return out;
        }
        if (sp >= 1) break;
      }
      out.s = s;
      std::ostringstream o;
      o << "clearance " << d << " below certify_min_clearance " << settings_.certify_min_clearance << " at " << at(s);
      out.reason = o.str();
      return out;
    }
    const double next = s + step / length;
    s = next < 1 ? next : 1;
  }
}

}  // namespace rrrt::planning
