#include "planning/certification/motion_certifier.h"

#include "geometry/input_error.h"
#include "planning/base/parameter_set.h"
#include "planning/space/interpolation.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

namespace rrrt::planning {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Rounding allowances (see MotionCertifier).
constexpr double kRequirementRel = 2e-9;
constexpr double kCoordinateAbs = 1e-12;

std::string at(double s) {
  std::ostringstream o;
  o.precision(6);
  o << "s = " << s;
  return o.str();
}

// Ends a certification: `out` with its outcome, where it stopped and why.
Certification finish(Certification& out, CertificationOutcome outcome, double s, std::string reason) {
  out.outcome = outcome;
  out.s = s;
  out.reason = std::move(reason);
  return out;
}

// The clearance request that certifies the window of half-width h about m
// (the motion moved by u h (t_b - t_a), turned by u h theta, u in [-1, 1]),
// every requirement inflated for rounding.
geometry::ClearanceRequest window_request(const geometry::Pose& a, const geometry::Pose& b, const MotionRates& rates,
                                          double m, double h, double abs_margin, geometry::ClearanceFront& front) {
  geometry::ClearanceRequest request;
  request.front = &front;
  request.translation = abs_margin;
  request.sweep = h * (b.translation - a.translation) * (1 + kRequirementRel);
  request.angular = h * rates.angular * (1 + kRequirementRel);
  request.axis = rates.axis;
  request.window_centre = m;
  request.window_half = h;
  return request;
}

// Where the span a clear answer certifies ends: its window, or further by
// its reach k (the window of half-width k h about m).
double clear_span_end(double end, double m, double h, const geometry::ClearanceResult& result) {
  const double reach_end = std::max(m + h * result.reach * (1 - 1e-9), result.until);
  return std::min(1.0, std::max(end, reach_end));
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

MotionCertifier::MotionCertifier(const Se3Space& space, const geometry::CollisionBackend& backend,
                                 CertifierSettings settings)
    : space_(&space), backend_(&backend), settings_(settings) {
  if (!(settings_.min_clearance > 0) || !std::isfinite(settings_.min_clearance))
    throw InputError("certification: min_clearance must be a positive finite number, got " +
                     format_number(settings_.min_clearance));
  if (settings_.max_steps == 0) throw InputError("certification: max_steps must be at least 1");
  const auto& b = space.bounds();
  const double scale = std::max(b.min.cwiseAbs().maxCoeff(), b.max.cwiseAbs().maxCoeff()) + space.metric().radius();
  abs_margin_ = kCoordinateAbs * scale;
}

Certification MotionCertifier::certify(const geometry::Pose& a, const geometry::Pose& b,
                                       const std::function<bool()>& stop) const {
  Certification out;
  if (const std::optional<Certification> refused = refuse_before_windows(a, b, out)) return *refused;
  const double length = motion_length_bound(space_->metric(), a, b) * (1 + 1e-12);
  if (!(length > 0)) return finish(out, CertificationOutcome::Certified, 1, "");
  return certify_windows(a, b, length, stop, out);
}

bool MotionCertifier::collides(const geometry::Pose& q, Certification& out, bool* undecided) const {
  const auto t0 = Clock::now();
  geometry::CollisionResult r;
  backend_->collide(q, geometry::CollisionRequest{}, r);
  out.collision_time += seconds_since(t0);
  ++out.collision_queries;
  out.collision_tests += r.tests;
  if (undecided != nullptr) *undecided = r.status == geometry::QueryStatus::Undecided;
  return r.in_collision || r.status == geometry::QueryStatus::Undecided;
}

std::optional<Certification> MotionCertifier::refuse_before_windows(const geometry::Pose& a, const geometry::Pose& b,
                                                                    Certification& out) const {
  if (!space_->satisfies_bounds(a) || !space_->satisfies_bounds(b))
    return finish(out, CertificationOutcome::Collision, space_->satisfies_bounds(a) ? 1 : 0,
                  "an end of the motion is outside the position bounds");
  const geometry::Capabilities caps = backend_->capabilities();
  if (!caps.clearance || !caps.exact) {
    out.unsupported = true;
    return finish(out, CertificationOutcome::NotCertified, 0,
                  "backend '" + backend_->name() + "' has no exact clearance query (certification needs 'cgal')");
  }
  // Containment can only change where the surfaces meet, which the windows
  // exclude: one exact query (with containment) at the start decides it.
  bool undecided = false;
  if (collides(a, out, &undecided))
    return finish(out, undecided ? CertificationOutcome::NotCertified : CertificationOutcome::Collision, 0,
                  std::string(undecided ? "containment undecided" : "in collision") + " at " + at(0));
  return std::nullopt;
}

Certification MotionCertifier::certify_windows(const geometry::Pose& a, const geometry::Pose& b, double length,
                                               const std::function<bool()>& stop, Certification& out) const {
  const MotionRates rates = motion_rates(a, b);
  double s = 0;                    // [0, s] is certified
  double width = 1;                // parameter width of the next window
  geometry::ClearanceFront front;  // consecutive windows start where the last clear one stopped
  for (;;) {
    if (out.steps >= settings_.max_steps)
      return finish(out, CertificationOutcome::NotCertified, s,
                    "step limit " + std::to_string(settings_.max_steps) + " reached at " + at(s));
    if (stop && out.steps % 64 == 63 && stop()) {
      out.interrupted = true;
      return finish(out, CertificationOutcome::NotCertified, s, "interrupted by the termination condition at " + at(s));
    }
    const double end = width >= 1 - s ? 1.0 : s + width;
    const double m = 0.5 * (s + end);
    const double h = std::max(m - s, end - m);
    const geometry::ClearanceRequest request = window_request(a, b, rates, m, h, abs_margin_, front);
    geometry::ClearanceResult result;
    const auto t0 = Clock::now();
    try {
      backend_->clearance(interpolate(a, b, m), request, result);
    } catch (const std::logic_error& e) {
      out.unsupported = true;
      return finish(out, CertificationOutcome::NotCertified, s, e.what());
    }
    out.clearance_time += seconds_since(t0);
    ++out.steps;
    out.clearance_tests += result.tests;
    if (result.status == geometry::QueryStatus::Undecided)
      return finish(out, CertificationOutcome::NotCertified, s, "clearance query undecided at " + at(m));
    if (result.clear) {
      const double start = s;
      s = clear_span_end(end, m, h, result);
      if (s >= 1) return finish(out, CertificationOutcome::Certified, 1, "");
      // The next window as wide as the span this one certified: the reach
      // already grows it where the clearance does (doubling instead made
      // every other window fall short).
      width = s - start;
      continue;
    }
    if (result.in_collision) return finish(out, CertificationOutcome::Collision, m, "in collision at " + at(m));
    ++out.short_windows;
    out.min_clearance = std::min(out.min_clearance, result.pair_distance);
    // A window about as wide as the short pair's distance allows (in motion
    // length) would satisfy that pair: shrink toward it, at least 2x.
    width = std::clamp(2 * result.pair_distance / length, width / 64, width / 2);
    if (0.5 * width * length >= settings_.min_clearance) continue;
    return settle_stall(a, b, s, length, result.pair_distance, out);
  }
}

Certification MotionCertifier::settle_stall(const geometry::Pose& a, const geometry::Pose& b, double s, double length,
                                            double pair_distance, Certification& out) const {
  // Stalled against an obstacle. Probe just ahead (geometrically growing
  // steps, exact collision checks) to tell a hit from a graze.
  for (double ahead = settings_.min_clearance / length; ahead <= 1e6 * settings_.min_clearance / length; ahead *= 4) {
    const double sp = std::min(1.0, s + ahead);
    const geometry::Pose q = interpolate(a, b, sp);
    if (!space_->satisfies_bounds(q) || collides(q, out, nullptr))
      return finish(out, CertificationOutcome::Collision, sp, "in collision at " + at(sp));
    if (sp >= 1) break;
  }
  std::ostringstream o;
  o << "clearance " << pair_distance << " below certify_min_clearance " << settings_.min_clearance << " at " << at(s);
  return finish(out, CertificationOutcome::NotCertified, s, o.str());
}

std::vector<Certification> MotionCertifier::certify_in_order(
    const std::vector<std::pair<geometry::Pose, geometry::Pose>>& motions, unsigned threads,
    const std::function<bool()>& stop) const {
  const std::size_t n = motions.size();
  std::vector<Certification> results(n);
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> first_failure{n};
  std::atomic<bool> stopped{false};
  auto work = [&](const std::function<bool()>& check) {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= n || i > first_failure.load()) return;
      results[i] = certify(motions[i].first, motions[i].second, check);
      if (results[i].outcome == CertificationOutcome::Certified) continue;
      std::size_t seen = first_failure.load();
      while (i < seen && !first_failure.compare_exchange_weak(seen, i)) {
      }
    }
  };
  // The calling thread asks `stop` and tells the others through `stopped`.
  const std::function<bool()> own_check = [&] {
    if (!stopped.load() && stop && stop()) stopped.store(true);
    return stopped.load();
  };
  const std::function<bool()> peer_check = [&] { return stopped.load(); };
  const unsigned extra = n > 1 ? std::min<unsigned>(threads, static_cast<unsigned>(n)) - 1 : 0;
  std::vector<std::future<void>> peers;
  for (unsigned t = 0; t < extra; ++t) peers.push_back(std::async(std::launch::async, work, std::cref(peer_check)));
  work(own_check);
  for (auto& p : peers)
    while (p.wait_for(std::chrono::milliseconds(2)) != std::future_status::ready) own_check();
  for (auto& p : peers) p.get();  // rethrows a peer's exception
  results.resize(std::min(n, first_failure.load() + 1));
  return results;
}

}  // namespace rrrt::planning
