#pragma once
// Candidate generation in the local contact space (paper Sec. III, step 3).
//
// At a contact configuration q_c the contact query gives feature pairs, each
// a constraint g_i(q) >= 0 whose side was fixed by an exact predicate.
// Linearized in a twist xi at q_c they bound a polyhedron
//     { xi : g_i + J_i xi >= margin }  (intersected with a trust region)
// that approximates the free space near q_c. Candidates are twists in that
// polyhedron, on its boundary when they had to be projected; the retraction
// applies them to q_c, discards those the exact backend finds colliding and
// keeps the one closest to q_r in DISP. Nothing here is exact: the
// polyhedron is a first-order model, and every candidate is verified later.
#include "planning/retraction/twist.h"

#include <functional>
#include <vector>

namespace rrrt::planning {

/// g + J xi >= 0: a contact constraint linearized at the contact pose.
struct LinearizedConstraint {
  Eigen::Matrix<double, 1, 6> jacobian = Eigen::Matrix<double, 1, 6>::Zero();
  double value = 0;  ///< g at the contact pose (signed separation, scene units)
};

/// How candidates are generated.
enum class CandidateStrategy {
  /// The paper's: random twists around the direction to q_r, projected onto
  /// the linearized free region (landing on its boundary when outside).
  RandomProjection,
  /// Beyond the paper: the minimizer of the object-norm (mean squared point
  /// displacement) surrogate of the distance to q_r over the region, by a
  /// small QP; deterministic. A few shrunk copies guard against
  /// linearization error.
  QuadraticProjection,
};

struct ContactSpaceQuery {
  geometry::Pose contact_pose;  ///< q_c, free (bisected onto the contact space)
  geometry::Pose target;        ///< q_r
  std::vector<LinearizedConstraint> constraints;
  std::vector<Eigen::Vector3d> hull_body;  ///< robot convex-hull vertices, body frame
  double hull_radius = 1;                  ///< max |hull vertex| about the body origin
};

struct ContactSpaceSearchSettings {
  int candidates = 16;      ///< random candidates per call (RandomProjection)
  double trust_region = 1;  ///< max |v| + r |w| of a candidate (DISP bound, scene units)
  double margin = 0;        ///< required linearized separation of candidates (scene units)
  double spread = 0.5;      ///< random part's size, as a fraction of trust_region
};

/// Candidate twists at q.contact_pose for `strategy`. `normal` draws standard
/// normal variates (seeded by the caller); QuadraticProjection never calls it.
std::vector<Twist> contact_space_candidates(const ContactSpaceQuery& query, const ContactSpaceSearchSettings& settings,
                                            CandidateStrategy strategy, const std::function<double()>& normal);

/// Upper bound on the displacement of any hull point under xi to first
/// order: |v| + r |w|.
double twist_disp_bound(const Twist& xi, double hull_radius);

}  // namespace rrrt::planning
