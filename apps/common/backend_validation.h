#pragma once
// An approximate collision backend (FCL) against the exact one: the data of
// `rrrt validate` and of the Python module's validate() and validate_suite().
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

/// A pose where the two backends answer the collision query differently.
struct Disagreement {
  std::string set;        ///< "uniform" or "near-contact"
  std::size_t index = 0;  ///< in BackendValidation::poses
  geometry::Pose pose;
  bool exact = false;               ///< the exact backend's answer (undecided counts as collision)
  bool approximate = false;         ///< the approximate backend's
  double exact_distance = 0;        ///< NaN when the backend has no distance query
  double approximate_distance = 0;  ///< NaN when the backend has no distance query
};

/// Query times on one pose set (both backends, the same poses, up to 1000).
struct ValidationTimes {
  std::size_t n = 0;
  double exact_distance = 0, approximate_distance = 0;  ///< seconds, summed
  /// The exact clearance query at `tolerance` (the certification query)
  /// against the approximate backend's collision query.
  double exact_clearance = 0, approximate_collision = 0;
};

struct BackendValidation {
  std::vector<std::pair<std::string, geometry::Pose>> poses;  ///< (set, pose), uniform ones first
  ValidationCounts uniform, near_contact, all;
  double exact_collision_time = 0, approximate_collision_time = 0;  ///< seconds over all poses
  std::vector<Disagreement> disagreements;
  std::map<std::string, ValidationTimes> times;  ///< by set name
  double tolerance = 0;  ///< the clearance of the timed certification queries: 1% of the bounds' largest extent
};

/// Where validate_backends is, for a progress display: (stage, done, total).
using ValidationProgress = std::function<void(const std::string&, std::size_t, std::size_t)>;

/// `samples` poses uniform in `bounds` (sample_uniform_poses' rule, one
/// Rng(seed) for everything), then up to `samples` near-contact poses:
/// bisection with exact answers on the motion from a random free pose (or
/// `start` when none turns up in 1000 tries) to a random colliding one,
/// until the two ends are equal in double, taking the free and the
/// colliding end in turn. Every pose is asked both backends' collision
/// query (timed); disagreements get both distances; distance and clearance
/// are timed on up to 1000 poses of each set. Same seed, same poses and
/// counts (times differ).
BackendValidation validate_backends(const geometry::CollisionBackend& exact,
                                    const geometry::CollisionBackend& approximate, const geometry::Bounds3& bounds,
                                    const geometry::Pose& start, std::size_t samples, std::uint64_t seed,
                                    const ValidationProgress& progress = {});

/// One case of the degenerate suite with both backends' answers.
struct SuiteRow {
  const datasets::DegenerateCase* c = nullptr;
  bool exact = false, fcl = false;
  double exact_distance = 0, fcl_distance = 0;
};

/// Builds "cgal" and "fcl" over every case of `cases` and asks both at the
/// case's pose (collision and distance). `progress` as above.
std::vector<SuiteRow> validate_suite(const std::vector<datasets::DegenerateCase>& cases,
                                     const ValidationProgress& progress = {});

}  // namespace rrrt::validation
