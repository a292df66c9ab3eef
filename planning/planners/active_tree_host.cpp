#include "planning/planners/active_tree_host.h"

#include "planning/space/interpolation.h"

namespace rrrt::planning {

Extension TreePlanner::ActiveTreeHost::extend_from(std::size_t from, const geometry::Pose& target, VertexTag tag,
                                                   ExtendStop stop) {
  Extension e;
  e.from = from;
  const geometry::Pose start = p_.active().vertices.at(from).pose;
  if (stop == ExtendStop::Reached) {
    if (p_.local_->check_motion(start, target)) {
      e.outcome = Extension::Outcome::Reached;
      e.vertex = p_.add_vertex(target, from, tag);
    }
    return e;
  }
  const ContactSearch cs = p_.local_->find_contact(start, target, stop == ExtendStop::Contact);
  if (!cs.collided) {
    e.outcome = Extension::Outcome::Reached;
    e.vertex = p_.add_vertex(target, from, tag);
  } else if (cs.s_free > 0 && space().distance(start, cs.last_free) > 0) {
    e.outcome = Extension::Outcome::Advanced;
    e.vertex = p_.add_vertex(cs.last_free, from, VertexTag::Contact);
  }
  return e;
}

Extension TreePlanner::ActiveTreeHost::extend(const geometry::Pose& target, VertexTag tag, ExtendStop stop) {
  const Neighbor n = p_.nearest(target);
  if (!(n.distance > 0)) {
    Extension e;
    e.from = n.id;
    return e;  // already in the tree
  }
  geometry::Pose t = target;
  if (n.distance > p_.range_) t = interpolate(p_.active().vertices[n.id].pose, target, p_.range_ / n.distance);
  return extend_from(n.id, t, tag, stop);
}

const Termination& TreePlanner::ActiveTreeHost::termination() const {
  static const Termination never;
  return p_.termination_ != nullptr ? *p_.termination_ : never;
}

}  // namespace rrrt::planning
