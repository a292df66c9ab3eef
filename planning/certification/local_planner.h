#pragma once
// Local planning on the straight motion between two poses: discrete checks,
// the contact search (q_c), and certification by clearance windows (MotionCertifier).
#include "geometry/pose.h"
#include "planning/base/metered_backend.h"
#include "planning/base/termination.h"
#include "planning/certification/motion_certifier.h"
#include "planning/space/se3_space.h"

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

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
  /// Certification gives up ("not certified") where its windows shrink so far
  /// that no robot point moves this much in one (a graze it cannot step past
  /// in useful time). Scene units, > 0.
  double certify_min_clearance = 1e-7;
  /// Certification gives up after this many clearance queries on one motion.
  std::uint64_t certify_max_steps = 100000;
  /// Threads certifying the segments of a found path (1: on the planner's own).
  unsigned certify_threads = 2;
};

/// Outcome of a contact search.
struct ContactSearch {
  bool collided = false;     ///< a checked configuration collided (or left the bounds)
  double s_free = 1;         ///< parameter of the last free configuration (1: the whole motion passed)
  geometry::Pose last_free;  ///< q_c = interpolate(a, b, s_free); b itself when !collided
  double s_collision = 1;    ///< parameter of the first colliding configuration found (bracket end)
  std::size_t checks = 0;    ///< configurations checked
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
  /// contact_tolerance (refine; else no bisection: q_c is the last valid
  /// configuration of the discrete check, at most one resolution back, as
  /// in OMPL's planners). q_c = the last valid configuration found. Counts
  /// as one linking call.
  ContactSearch find_contact(const geometry::Pose& a, const geometry::Pose& b, bool refine = true);

  /// Certified continuous check of a -> b (MotionCertifier::certify on the
  /// certifying backend; its queries go into the run's statistics). `stop`
  /// is asked with `progress` every 64 queries.
  Certification certify(const geometry::Pose& a, const geometry::Pose& b, const Termination* stop = nullptr,
                        const Progress* progress = nullptr);
  /// Certifies the motions in path order on settings().certify_threads
  /// threads; answers up to and including the first that is not certified
  /// (MotionCertifier::certify_in_order).
  std::vector<Certification> certify_in_order(const std::vector<std::pair<geometry::Pose, geometry::Pose>>& motions,
                                              const Termination* stop = nullptr, const Progress* progress = nullptr);
  const MotionCertifier& certifier() const { return certifier_; }
  /// Counts a certification made elsewhere with certifier() (another
  /// thread's) into the statistics, as certify() counts its own.
  void record(const Certification& c);

 private:
  bool valid_at(const geometry::Pose& a, const geometry::Pose& b, double s);

  const Se3Space* space_;
  MeteredBackend* checker_;
  LocalPlannerSettings settings_;
  PlannerStatistics* stats_;
  MotionCertifier certifier_;
  std::function<bool()> interrupt_;
  bool interrupted(std::uint64_t count) const { return interrupt_ && count % 256 == 255 && interrupt_(); }
};

}  // namespace rrrt::planning
