#include "geometry/collision_backend.h"

#include <stdexcept>

namespace rrrt::geometry {

void QueryCounters::reset() {
  collision_queries = 0;
  collision_ns = 0;
  distance_queries = 0;
  distance_ns = 0;
  contact_queries = 0;
  contact_ns = 0;
  clearance_queries = 0;
  clearance_ns = 0;
}

void CollisionBackend::distance(const Pose&, const DistanceRequest&, DistanceResult&) const {
  throw std::logic_error("backend '" + name() + "' does not support distance queries");
}

void CollisionBackend::contacts(const Pose&, const ContactRequest&, ContactResult&) const {
  throw std::logic_error("backend '" + name() + "' does not support contact queries");
}

void CollisionBackend::clearance(const Pose&, const ClearanceRequest&, ClearanceResult&) const {
  throw std::logic_error("backend '" + name() + "' does not support clearance queries");
}

bool CollisionBackend::in_collision(const Pose& robot_pose) const {
  CollisionResult result;
  collide(robot_pose, CollisionRequest{}, result);
  // Undecided is never "free".
  return result.in_collision || result.status == QueryStatus::Undecided;
}

}  // namespace rrrt::geometry

namespace rrrt::geometry {

const char* feature_kind_name(FeatureKind kind) {
  switch (kind) {
    case FeatureKind::VertexFace: return "VF";
    case FeatureKind::FaceVertex: return "FV";
    case FeatureKind::EdgeEdge: return "EE";
    case FeatureKind::VertexEdge: return "VE";
    case FeatureKind::EdgeVertex: return "EV";
    case FeatureKind::VertexVertex: return "VV";
  }
  return "?";
}

}  // namespace rrrt::geometry
