#pragma once
// The one interface for collision, distance and contact queries.
//
// Plain request/result structs (doubles, Eigen, indices: never CGAL or FCL
// types). Backends are chosen by name through make_collision_backend(), so
// apps and benchmarks can select "cgal" (exact, the default), "fcl" or
// "bullet" (approximate) by string.
#include "geometry/pose.h"
#include "geometry/scene.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace rrrt::geometry {

/// What a number in a result is worth (OMPL's clearance specs, extended).
enum class Guarantee {
  Exact,        ///< decided by exact predicates on the posed double coordinates
  Approximate,  ///< floating point throughout; may be wrong near contact
  LowerBound,   ///< a conservative bound, never above the true value
};

/// Whether a query reached a decision. Undecided is never reported as free.
enum class QueryStatus { Decided, Undecided };

constexpr int kNone = -1;  ///< "no index" (FCL's NONE)

/// A robot triangle and an obstacle triangle.
struct TrianglePair {
  int obstacle = kNone;           ///< index into Scene::obstacles
  int obstacle_triangle = kNone;  ///< triangle index in that obstacle mesh
  int robot_triangle = kNone;     ///< triangle index in the robot mesh
};

/// Triangle pairs that collided in a caller's recent first-hit queries, in
/// the backend's own numbering. A caller whose queries come in runs of
/// nearby poses (a motion's steps, a bisection, candidates around one
/// contact) keeps one and passes it with each request: the exact backend
/// tests these pairs before walking its trees and keeps them up to date.
/// It changes which witness a colliding query reports and how much it
/// tests, never whether it collides. One per sequence of queries, not
/// shared between threads; backends without it ignore it.
struct CollisionHint {
  static constexpr std::size_t kCapacity = 8;
  const void* scene = nullptr;  ///< what the pairs index; another scene's query clears them
  std::size_t count = 0;
  std::array<std::array<std::int32_t, 2>, kCapacity> pairs{};  ///< most recent first
};

struct CollisionRequest {
  /// Stop at the first intersecting pair (the planner's case). When false,
  /// up to max_pairs (at least 1) witness pairs are collected.
  bool first_hit_only = true;
  std::size_t max_pairs = 1;
  /// Also test containment (robot wholly inside a closed obstacle, or an
  /// obstacle inside a closed robot); only meshes detected closed take part.
  bool containment = true;
  /// Recent hits to test first (first-hit queries only); may be null.
  CollisionHint* hint = nullptr;
};

struct CollisionResult {
  bool in_collision = false;        ///< touching counts as collision
  bool by_containment = false;      ///< collision found by the containment test, no surface pair
  std::vector<TrianglePair> pairs;  ///< witnesses (empty for containment)
  int containing_obstacle = kNone;  ///< for containment: the obstacle involved (see robot_contains)
  /// For containment: false when the robot lies inside closed parts of
  /// containing_obstacle, true when (part of) that obstacle lies inside the
  /// closed robot.
  bool robot_contains = false;
  Guarantee guarantee = Guarantee::Exact;
  QueryStatus status = QueryStatus::Decided;
  void clear() { *this = CollisionResult{}; }
  /// Bounding-volume and primitive tests the query made: its effort, the
  /// same on any machine (the exact backend counts them; others give 0).
  std::uint64_t tests = 0;
};

struct DistanceRequest {
  /// Pairs farther than this need not be resolved; if the true distance is
  /// larger, the result reports a value >= upper_bound (a lower bound).
  double upper_bound = std::numeric_limits<double>::infinity();
};

struct DistanceResult {
  /// Minimum Euclidean distance between robot surface and obstacle surfaces
  /// (scene units); 0 exactly when the exact collision query reports
  /// collision (containment included). The exact backend decides zero/non-
  /// zero exactly and computes the value in double (correct to a few ulps of
  /// the coordinates' magnitude); a free pose whose gap rounds to 0 gets the
  /// smallest positive double, never 0. FCL's value is approximate.
  double distance = std::numeric_limits<double>::infinity();
  /// Closest points, world frame: robot_point on the posed robot's surface,
  /// obstacle_point on the obstacle's (on collision: the closest points of
  /// the first intersecting pair; zero vectors for containment).
  Eigen::Vector3d robot_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d obstacle_point = Eigen::Vector3d::Zero();
  TrianglePair pair;  ///< the triangles holding the witnesses (kNone fields when there are none)
  /// Exact (cgal): as described at `distance`; LowerBound: nothing closer
  /// than DistanceRequest::upper_bound, distance = upper_bound; Approximate: FCL.
  Guarantee guarantee = Guarantee::Exact;
  QueryStatus status = QueryStatus::Decided;
  /// Bounding-volume and primitive tests the query made: its effort, the
  /// same on any machine (the exact backend counts them; others give 0).
  std::uint64_t tests = 0;
};

/// The certification query: does the robot stay clear of the obstacles
/// during one window of a motion? The window's configurations are those of
/// the queried pose moved by
///   u sweep (world frame) + a rotation by u angular about `axis` (body
///   frame, through the body origin), u in [-1, 1] (the same u for both, as
///   along an interpolated motion: see planning/space/interpolation.h),
/// plus any further translation of length <= translation (rounding
/// allowances). Translation and rotation are bound together: a point p
/// moves along a unit direction n by u n . (sweep + angular w x p) to first
/// order (w the world axis), so a turn that undoes the translation's
/// approach, or that moves a point tangentially, costs only the higher
/// orders (bounded by angular^2 / 2 and angular^3 / 6 times |axis x p|).
/// The weaker isotropic bound translation + |n . sweep| + angular |axis x p|
/// holds too, and the exact backend uses whichever proves more. Surfaces
/// only: containment is not tested (the certifier decides it once per
/// motion, since it cannot change while the surfaces stay apart).
/// Where a backend may keep its traversal between the clearance queries of
/// one motion (nearby poses, similar motions): it starts the next query
/// there instead of at the tree roots, skipping their upper levels. Owned by
/// the caller, one per thread and motion; the contents are the backend's.
struct ClearanceFront {
  /// A pair of the backend's two trees, and the interval of the caller's
  /// motion parameter over which the query that recorded it proved it apart
  /// (from = until = the window's centre when it proved nothing beyond the
  /// pair's own test).
  struct Entry {
    std::int32_t robot_node = 0, obstacle_node = 0;
    double from = 0, until = 0;
  };
  std::vector<Entry> pairs;     ///< a cut of the backend's two trees
  const void* owner = nullptr;  ///< the trees it belongs to
};

struct ClearanceRequest {
  /// Optional (null: start at the roots). Read and, after a clear answer,
  /// rewritten by the query. Every answer is sound either way; where the
  /// walk starts can change which pair is met first and the reach.
  ClearanceFront* front = nullptr;
  /// The window along the caller's motion parameter: its centre and
  /// half-width (> 0 to use it). With a front, pairs that an earlier query
  /// of the same motion proved apart over an interval covering [centre -
  /// half, centre + half] are not tested again. A caller that sets it must
  /// keep one front per motion (the windows of one interpolated motion).
  double window_centre = 0;
  double window_half = 0;
  double translation = 0;                           ///< scene units, >= 0, in every direction (rounding allowances)
  Eigen::Vector3d sweep = Eigen::Vector3d::Zero();  ///< world frame: the translation is u sweep
  double angular = 0;                               ///< radians, >= 0: the rotation is u angular about `axis`
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< body-frame unit axis through the body origin
};

struct ClearanceResult {
  /// Proven: the robot's surface stays clear of the obstacles' under every
  /// motion within the request's bounds (see ClearanceRequest). The exact
  /// backend proves it by separating axes of bounding-box pairs and, where
  /// those do not suffice, by the exact triangle-intersection predicate plus
  /// the closest points of the (then proven disjoint) triangles in double,
  /// with a relative rounding allowance of 1e-9 (see CgalBackend::clearance).
  bool clear = false;
  /// A triangle pair was found intersecting (touching included), decided by
  /// the exact predicate: the pose is in collision. Not clear then.
  bool in_collision = false;
  /// When clear: a factor >= 1 by which translation, sweep and angular may
  /// all grow and the answer stays clear (infinity when nothing is near;
  /// the exact backend's bounds that couple translation and rotation claim
  /// at most 4, and without a window it computes box pairs' reaches only
  /// until one exceeds 1, so the factor is then often just above 1).
  double reach = 0;
  /// When clear and the request gave a window: the parameter up to which
  /// the motion is proven clear, from the window's own pairs and the
  /// front's (>= centre + half; infinity when nothing is near).
  double until = 0;
  /// When not clear: the pair found closer than required, and its distance
  /// (0 when in_collision).
  TrianglePair pair;
  double pair_distance = 0;
  Guarantee guarantee = Guarantee::Exact;
  QueryStatus status = QueryStatus::Decided;
  /// Bounding-volume and primitive tests the query made: its effort, the
  /// same on any machine (the exact backend counts them; others give 0).
  std::uint64_t tests = 0;
};

/// Which features of a closest pair are involved (robot feature first).
///
/// VertexFace, FaceVertex and EdgeEdge are the paper's three contact kinds.
/// The other three are what a pair reduces to when the closest points sit
/// at a vertex against an edge or a vertex (convex corners and edges, and
/// the edges and points that degenerate triangles really are); their normal
/// is the direction between the witnesses.
enum class FeatureKind { VertexFace, FaceVertex, EdgeEdge, VertexEdge, EdgeVertex, VertexVertex };

/// "VF", "FV", "EE", "VE", "EV", "VV".
const char* feature_kind_name(FeatureKind kind);

struct ContactRequest {
  double eps = 1e-3;            ///< feature pairs at distance <= eps are reported (scene units, >= 0)
  std::size_t max_pairs = 256;  ///< at most this many, closest first
  /// The caller vouches that this backend's collision query found the pose
  /// free (as the contact search's last free configuration was): the query
  /// then reports in_collision false without checking again.
  bool known_free = false;
};

/// One certified contact constraint: a robot feature near an obstacle feature.
///
/// The constraint is g(q) >= 0, g the signed separation of the two features
/// along `normal` (see geometry/contact_constraint.h for g as a function of
/// the pose, its gradient in a 6-D twist and its linearization). Which side
/// is free is decided exactly, on the posed double coordinates, by
/// `exact_side`; `separation` and the witnesses are floating point.
struct ContactPair {
  FeatureKind kind = FeatureKind::VertexFace;
  TrianglePair triangles;
  /// Robot-side feature in body-frame vertex indices: a vertex (a, -1, -1), an
  /// edge (a, b, -1) or a face (a, b, c), faces in mesh order (that order
  /// fixes the face normal (b - a) x (c - a) that exact_side refers to).
  /// Obstacle side in its mesh's indices (mesh triangles.obstacle).
  std::array<int, 3> robot_feature{kNone, kNone, kNone};
  std::array<int, 3> obstacle_feature{kNone, kNone, kNone};
  Eigen::Vector3d robot_point = Eigen::Vector3d::Zero();     ///< world frame witness
  Eigen::Vector3d obstacle_point = Eigen::Vector3d::Zero();  ///< world frame witness
  /// Unit normal pointing from the obstacle feature toward the free side for
  /// the robot feature: moving the robot point along +normal increases g.
  /// Never NaN; when exact_side is 0 (features touching) it is a best-effort
  /// unit vector (the face or edge-pair normal, else +z).
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  /// g at the query pose (scene units): the distance of the features along
  /// `normal`, > 0 for a free pair (0 when exact_side is 0); floating point,
  /// but its sign never contradicts the exact predicate.
  double separation = 0;
  /// The exact orientation predicate's sign at the query pose, on the posed
  /// double coordinates: which side is free.
  ///   VF: sign of CGAL::orientation(a, b, c, v), obstacle face (a, b, c) in
  ///       mesh order, robot vertex v (+1: v is on the side of (b-a)x(c-a)).
  ///   FV: sign of orientation(a, b, c, o), robot face (a, b, c), obstacle vertex o.
  ///   EE: sign of orientation(q0, q1, p0, p1), robot edge (p0, p1) =
  ///       robot_feature[0..1], obstacle edge (q0, q1), i.e. the sign of
  ///       ((p1-p0) x (q1-q0)) . (p0-q0).
  ///   VE, EV, VV: +1 (the distance is unsigned).
  /// 0 when the features touch (possible only at a colliding pose).
  int exact_side = 0;
};

struct ContactResult {
  bool in_collision = false;       ///< the exact collision answer at the pose
  std::vector<ContactPair> pairs;  ///< closest first
  bool truncated = false;  ///< more than max_pairs within eps were found, or may exist (the walk skipped boxes beyond
                           ///< the max_pairs-th closest)
  QueryStatus status = QueryStatus::Decided;
  /// Bounding-volume and primitive tests the query made: its effort, the
  /// same on any machine (the exact backend counts them; others give 0).
  std::uint64_t tests = 0;
};

/// What a backend can answer.
struct Capabilities {
  bool exact = false;  ///< collision answers are Guarantee::Exact
  bool distance = false;
  bool contacts = false;
  bool containment = false;  ///< tests containment for closed meshes
  bool clearance = false;    ///< answers clearance() (the certification query)
};

/// Query counts and time, kept where the work happens (thread safe).
struct QueryCounters {
  std::atomic<std::uint64_t> collision_queries{0};
  std::atomic<std::uint64_t> collision_ns{0};
  std::atomic<std::uint64_t> distance_queries{0};
  std::atomic<std::uint64_t> distance_ns{0};
  std::atomic<std::uint64_t> contact_queries{0};
  std::atomic<std::uint64_t> contact_ns{0};
  std::atomic<std::uint64_t> clearance_queries{0};
  std::atomic<std::uint64_t> clearance_ns{0};
  void reset();
};

/// A collision backend over a fixed Scene, queried at robot poses.
///
/// All queries are const and thread safe: several threads may query one
/// backend at once. A query that is not supported throws std::logic_error
/// (never a silent "free").
class CollisionBackend {
 public:
  virtual ~CollisionBackend() = default;

  virtual std::string name() const = 0;
  virtual Capabilities capabilities() const = 0;

  virtual void collide(const Pose& robot_pose, const CollisionRequest& request, CollisionResult& result) const = 0;
  virtual void distance(const Pose& robot_pose, const DistanceRequest& request, DistanceResult& result) const;
  virtual void contacts(const Pose& robot_pose, const ContactRequest& request, ContactResult& result) const;
  virtual void clearance(const Pose& robot_pose, const ClearanceRequest& request, ClearanceResult& result) const;

  /// Convenience: first-hit collision test with containment.
  bool in_collision(const Pose& robot_pose) const;

  const QueryCounters& counters() const { return counters_; }
  void reset_counters() const { counters_.reset(); }

 protected:
  mutable QueryCounters counters_;
};

/// Names accepted by make_collision_backend ("cgal", and "fcl" and "bullet"
/// where this build has them).
std::vector<std::string> collision_backend_names();

/// Builds the backend `name` over `scene`; throws InputError for an unknown
/// name or an unusable scene (empty robot, no obstacle triangles at all is
/// allowed: everything is then free).
std::unique_ptr<CollisionBackend> make_collision_backend(const std::string& name, const Scene& scene);

}  // namespace rrrt::geometry
