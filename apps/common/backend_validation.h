#pragma once
// Approximate collision backends (FCL, Bullet) against the exact one: the
// data of `rrrt validate` and of the Python module's validate() and
// validate_suite().
#include "datasets/degenerate_suite.h"
#include "geometry/collision_backend.h"
#include "geometry/mesh.h"
#include "geometry/pose.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace rrrt::validation {

/// Agreement counts over one pose set.
struct ValidationCounts {
  std::size_t poses = 0, agree = 0, false_positive = 0, false_negative = 0, exact_collisions = 0;
};

/// A pose where an approximate backend and the exact one answer the
/// collision query differently.
struct Disagreement {
  std::string backend;    ///< the approximate backend's name
  std::string set;        ///< "uniform" or "near-contact"
  std::size_t index = 0;  ///< in BackendValidation::poses
  geometry::Pose pose;
  bool exact = false;               ///< the exact backend's answer (undecided counts as collision)
  bool approximate = false;         ///< the approximate backend's
  double exact_distance = 0;        ///< NaN when the backend has no distance query
  double approximate_distance = 0;  ///< NaN when the backend has no distance query
};

/// Query times on one pose set (the same poses for every backend, up to 1000).
struct ValidationTimes {
  std::size_t n = 0;
  double exact_distance = 0, approximate_distance = 0;  ///< seconds, summed
  /// The exact clearance query at `tolerance` (the certification query)
  /// against the approximate backend's collision query.
  double exact_clearance = 0, approximate_collision = 0;
  /// |approximate - exact| distance over the n poses, where both answer
  /// distance (max and sum; the exact value is the reference).
  double max_distance_error = 0, sum_distance_error = 0;
};

/// One approximate backend's answers on the shared poses.
struct ApproximateReport {
  std::string name;
  ValidationCounts uniform, near_contact, all;
  double collision_time = 0;  ///< seconds over all poses
  std::vector<Disagreement> disagreements;
  /// By set name; only when both this backend and the exact one answer
  /// distance (the distance times and errors; the clearance is timed then too).
  std::map<std::string, ValidationTimes> times;
  bool has_distance = false;
};

struct BackendValidation {
  std::vector<std::pair<std::string, geometry::Pose>> poses;  ///< (set, pose), uniform ones first
  std::vector<bool> exact_answers;                            ///< per pose
  /// Per pose when asked for (ValidationOptions::exact_clearances): the exact
  /// distance, 0 for a colliding pose; empty otherwise.
  std::vector<double> exact_clearances;
  double exact_collision_time = 0;          ///< seconds over all poses
  std::vector<ApproximateReport> backends;  ///< in the order asked
  double tolerance = 0;  ///< the clearance of the timed certification queries: 1% of the bounds' largest extent
  // The first backend's figures (what a single-backend validation reports).
  const ApproximateReport& first() const { return backends.front(); }
};

/// Where validate_backends is, for a progress display: (stage, done, total).
using ValidationProgress = std::function<void(const std::string&, std::size_t, std::size_t)>;

struct ValidationOptions {
  bool exact_clearances = false;  ///< the exact distance of every free pose (for the plot)
};

/// `samples` poses uniform in `bounds` (sample_uniform_poses' rule, one
/// Rng(seed) for everything), then up to `samples` near-contact poses:
/// bisection with exact answers on the motion from a random free pose (or
/// `start` when none turns up in 1000 tries) to a random colliding one,
/// until the two ends are equal in double, taking the free and the
/// colliding end in turn. Every pose is asked every backend's collision
/// query (timed); disagreements get both distances; distance and clearance
/// are timed on up to 1000 poses of each set for the backends with a
/// distance query. Same seed, same poses and counts (times differ).
BackendValidation validate_backends(const geometry::CollisionBackend& exact,
                                    const std::vector<const geometry::CollisionBackend*>& approximate,
                                    const geometry::Bounds3& bounds, const geometry::Pose& start, std::size_t samples,
                                    std::uint64_t seed, const ValidationProgress& progress = {},
                                    const ValidationOptions& options = {});

/// One backend's answer on a case of the degenerate suite.
struct SuiteAnswer {
  bool collide = false;
  double distance = 0;  ///< NaN when the backend has no distance query
};

/// One case of the degenerate suite with every backend's answers.
struct SuiteRow {
  const datasets::DegenerateCase* c = nullptr;
  SuiteAnswer exact;
  std::vector<SuiteAnswer> approximate;  ///< in the order of the names asked
};

/// Builds "cgal" and every backend of `approximate` over every case of
/// `cases` and asks each at the case's pose (collision, and distance where
/// the backend answers it). `progress` as above.
std::vector<SuiteRow> validate_suite(const std::vector<datasets::DegenerateCase>& cases,
                                     const std::vector<std::string>& approximate,
                                     const ValidationProgress& progress = {});

/// The approximate backends named in a comma-separated list ("fcl,bullet"):
/// known, not the exact "cgal", none twice; InputError naming `option` otherwise.
std::vector<std::string> approximate_backend_list(const std::string& list, const std::string& option);

}  // namespace rrrt::validation
