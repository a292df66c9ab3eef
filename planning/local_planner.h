#pragma once
// Local planning on the straight motion between two poses: discrete checks,
// the contact search (q_c), and certification by conservative advancement.
#include "geometry/pose.h"
#include "planning/metered_backend.h"
#include "planning/se3_space.h"
#include "planning/termination.h"

#include <cstdint>
#include <functional>
#include <limits>
#include <string>

namespace rrrt::planning {

/// Settings of a LocalPlanner (planners declare them as parameters; see
/// TreePlanner for the defaults and their reasons).
struct LocalPlannerSettings {
  /// Discrete checks: the motion a -> b is cut into n = ceil(L / resolution)
  /// equal parameter steps, L = motion_length_bound(a, b), so no robot point
  /// moves farther than `resolution` between two checked configurations (in
  /// particular their DISP is <= resolution). Scene units, > 0.
  double resolution = 1;
  /// Contact search: the bisection stops when the bracket [last free, first
  /// colliding] is at most this long (path-length bound, so DISP <= it).
  /// Scene units, > 0.
  double contact_tolerance = 0.01;
  /// Certification gives up ("not certified") where the exact distance drops
  /// below this (a graze it cannot step past in useful time). Scene units, > 0.
  double certify_min_clearance = 1e-7;
  /// Certification gives up after this many distance queries on one motion.
  std::uint64_t certify_max_steps = 100000;
};

/// Outcome of a contact search.
struct ContactSearch {
  bool collided = false;  ///< a checked configuration collided (or left the bounds)
  double s_free = 1;      ///< parameter of the last free configuration (1: the whole motion passed)
  geometry::Pose last_free;   ///< q_c = interpolate(a, b, s_free); b itself when !collided
  double s_collision = 1;     ///< parameter of the first colliding configuration found (bracket end)
  std::size_t checks = 0;     ///< configurations checked
};

enum class CertificationOutcome {
  Certified,     ///< proven collision-free (every configuration of the motion)
  Collision,     ///< a configuration of the motion is in collision (distance 0)
  NotCertified,  ///< could not decide: grazing contact, step limit, no exact distance, interrupted
};
std::string to_string(CertificationOutcome outcome);

struct Certification {
  CertificationOutcome outcome = CertificationOutcome::NotCertified;
  double s = 0;            ///< 1 when certified; else the parameter where it stopped
  std::uint64_t steps = 0; ///< distance queries made
  double min_clearance = std::numeric_limits<double>::infinity();  ///< smallest distance seen (scene units)
  std::string reason;      ///< why not certified / where the collision is
  bool interrupted = false;  ///< NotCertified because the termination condition fired
  /// NotCertified because the certifying backend cannot certify anything (no
  /// distance query, or only an approximate one): no motion would pass.
  bool unsupported = false;
};

/// The local planner of one run. Validity of a configuration = position in
/// the bounds and not in collision (touching is collision; "undecided" is
/// collision). The start configuration `a` of a motion is assumed valid (it
/// is a tree vertex) and is not checked again.
class LocalPlanner {
 public:
  /// `checker` answers validity (the search's backend); `certifier` answers
  /// the distance queries of certification (the exact backend; may be the
  /// same object). Both must outlive the LocalPlanner. Throws InputError for
  /// non-positive settings.
  LocalPlanner(const Se3Space& space, MeteredBackend& checker, MeteredBackend& certifier, LocalPlannerSettings settings,
               PlannerStatistics& stats);

  const LocalPlannerSettings& settings() const { return settings_; }

  /// A check of the run's budget for long motions: check_motion and
  /// find_contact call it every 256 configurations and, when it returns
  /// true, stop early with a conservative answer (check_motion: not free;
  /// find_contact: contact at the last configuration checked valid, no
  /// bisection). Empty (the default): never interrupted.
  void set_interrupt(std::function<bool()> interrupt) { interrupt_ = std::move(interrupt); }
  const Se3Space& space() const { return *space_; }

  /// In bounds and collision-free (a collision query only when in bounds).
  bool is_valid(const geometry::Pose& q);
  /// Intervals of the discrete check of a -> b (>= 1).
  std::uint64_t intervals(const geometry::Pose& a, const geometry::Pose& b) const;

  /// Discrete check of a -> b: b first, then the interior configurations in
  /// bisection (van der Corput) order, so a collision is usually found after
  /// a few checks. True when every checked configuration is valid. Counts
  /// as one linking call.
  bool check_motion(const geometry::Pose& a, const geometry::Pose& b);

  /// The contact search: checks a -> b in increasing s; at the first invalid
  /// configuration, bisects between it and the previous valid one down to
  /// contact_tolerance. q_c = the last valid configuration found. Counts as
  /// one linking call.
  ContactSearch find_contact(const geometry::Pose& a, const geometry::Pose& b);

  /// Certified continuous check by conservative advancement. At parameter s
  /// the exact minimum distance d (certifier's distance query) bounds the
  /// motion: no robot point moves farther than (s' - s) L for s' > s
  /// (motion_length_bound), so the robot is free on [s, s + d'/L] with
  /// d' = d minus a rounding margin (relative 1e-9 plus 1e-12 of the
  /// coordinates' magnitude). It advances until the remaining motion fits in
  /// the ball (certified), the distance is 0 (collision), or it cannot
  /// proceed: d' < certify_min_clearance (then exact collision probes a
  /// little ahead, at min_clearance/L x 4^j, tell a hit, reported as
  /// Collision, from a graze), certify_max_steps reached, the
  /// distance is only approximate, the backend has no distance query, or
  /// `stop` fires (checked every 64 steps) — all "not certified".
  /// The claim is about the motion interpolate(a, b, .) evaluated exactly;
  /// the configurations queried are its double-rounded samples.
  Certification certify(const geometry::Pose& a, const geometry::Pose& b, const Termination* stop = nullptr,
                        const Progress* progress = nullptr);

 private:
  bool valid_at(const geometry::Pose& a, const geometry::Pose& b, double s);

  const Se3Space* space_;
  MeteredBackend* checker_;
  MeteredBackend* certifier_;
  LocalPlannerSettings settings_;
  PlannerStatistics* stats_;
  double coordinate_scale_;  // for the certification's absolute rounding margin
  std::function<bool()> interrupt_;
  bool interrupted(std::uint64_t count) const { return interrupt_ && count % 256 == 255 && interrupt_(); }
};

}  // namespace rrrt::planning
