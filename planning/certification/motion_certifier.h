#pragma once
// Certification of straight motions: a proof that every configuration of a
// motion is collision-free, from clearance queries at a few configurations.
#include "geometry/collision_backend.h"
#include "geometry/pose.h"
#include "planning/space/se3_space.h"

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rrrt::planning {

enum class CertificationOutcome {
  Certified,     ///< proven collision-free (every configuration of the motion)
  Collision,     ///< a configuration of the motion is in collision (exact predicate)
  NotCertified,  ///< could not decide: grazing contact, step limit, no clearance query, interrupted
};
std::string to_string(CertificationOutcome outcome);

struct Certification {
  CertificationOutcome outcome = CertificationOutcome::NotCertified;
  double s = 0;                     ///< 1 when certified; else the parameter where it stopped
  std::uint64_t steps = 0;          ///< clearance queries made
  std::uint64_t short_windows = 0;  ///< of them, windows that fell short (and shrank)
  /// Smallest distance of a triangle pair that fell short of its required
  /// clearance (scene units; infinity when none did).
  double min_clearance = std::numeric_limits<double>::infinity();
  std::string reason;        ///< why not certified / where the collision is
  bool interrupted = false;  ///< NotCertified because the stop condition fired
  /// NotCertified because the backend cannot certify anything (no clearance
  /// query, or only an approximate one): no motion would pass.
  bool unsupported = false;
  // What it cost (the planner adds these to its statistics).
  std::uint64_t collision_queries = 0;
  std::uint64_t collision_tests = 0;  ///< tree-walk tests of the collision queries (CollisionResult::tests)
  std::uint64_t clearance_tests = 0;  ///< and of the clearance queries
  double collision_time = 0;          ///< seconds
  double clearance_time = 0;          ///< seconds, over `steps` queries
};

struct CertifierSettings {
  /// Gives up ("not certified") where the windows shrink so far that no
  /// robot point moves this much in one (a graze it cannot step past in
  /// useful time). Scene units, > 0.
  double min_clearance = 1e-7;
  /// Gives up after this many clearance queries on one motion.
  std::uint64_t max_steps = 100000;
};

/// Proves motions interpolate(a, b, .) free (thread safe: const, and the
/// backend's queries are).
///
/// The method: the exact collision query (containment included) at a; then
/// windows [s0, s1] from left to right, each certified by one clearance
/// query at its midpoint m: on the window the motion is m's pose moved by
/// u h (t_b - t_a) and turned by u h theta about the motion's fixed body axis
/// (h the half-width, u in [-1, 1], motion_rates()), which is exactly the
/// ClearanceRequest's window; a clear answer proves that no surface point
/// meets an obstacle on it (and containment cannot change while the
/// surfaces stay apart). A clear answer reports how
/// much farther it would still hold (its reach), which extends the window,
/// and the next window is as wide as the span certified; a short one shrinks
/// the next window toward the distance of the pair that fell short (at least
/// 2x). This is interval
/// bisection of the motion with per-point motion bounds (in the spirit of
/// Schwarzer, Saha and Latombe's adaptive segment checking and of C2A's
/// per-node bounds), with a tolerance query instead of an exact distance.
/// Rounding: every requirement is inflated by a relative 2e-9 plus an
/// absolute 1e-12 of the coordinates' magnitude, and the exact backend takes
/// a relative 1e-9 off each double distance. The claim is about the motion
/// evaluated exactly; the configurations queried are its double samples.
class MotionCertifier {
 public:
  /// `backend` must outlive the certifier.
  MotionCertifier(const Se3Space& space, const geometry::CollisionBackend& backend, CertifierSettings settings);

  /// Certifies a -> b. `stop` (may be empty) is asked every 64 queries; when
  /// it returns true the answer is NotCertified, interrupted.
  Certification certify(const geometry::Pose& a, const geometry::Pose& b, const std::function<bool()>& stop = {}) const;

  /// Certifies motions[0..n) on `threads` threads (>= 1), in path order:
  /// the answer for every motion up to and including the first that is not
  /// certified, the same as certify() would give one by one; motions after
  /// it are not reported (the vector ends there). `stop` is asked on the
  /// calling thread only.
  std::vector<Certification> certify_in_order(const std::vector<std::pair<geometry::Pose, geometry::Pose>>& motions,
                                              unsigned threads, const std::function<bool()>& stop = {}) const;

  const CertifierSettings& settings() const { return settings_; }

 private:
  /// The exact collision query at `q` (containment included), counted into
  /// `out`; an undecided answer counts as a collision (and sets *undecided).
  bool collides(const geometry::Pose& q, Certification& out, bool* undecided) const;
  /// The answer when a -> b is decided before any window: an end outside
  /// the bounds, a backend that cannot certify, or a start in collision.
  std::optional<Certification> refuse_before_windows(const geometry::Pose& a, const geometry::Pose& b,
                                                     Certification& out) const;
  /// Certifies a -> b window by window, left to right (the class comment's
  /// method); `length` bounds the motion's path length.
  Certification certify_windows(const geometry::Pose& a, const geometry::Pose& b, double length,
                                const std::function<bool()>& stop, Certification& out) const;
  /// The windows shrank below min_clearance at s: probes just ahead to tell
  /// a hit (Collision) from a graze (NotCertified).
  Certification settle_stall(const geometry::Pose& a, const geometry::Pose& b, double s, double length,
                             double pair_distance, Certification& out) const;

  const Se3Space* space_;
  const geometry::CollisionBackend* backend_;
  CertifierSettings settings_;
  double abs_margin_;  // absolute rounding allowance, scene units
};

}  // namespace rrrt::planning
