#include "planning/certification/path_certification.h"

#include "planning/base/metered_backend.h"

#include <cstdio>

namespace rrrt::planning {

std::string PathCertification::verdict() const {
  if (certified) return "certified";
  if (segments == 0) return "not certified: a path needs at least 2 poses";
  if (failure.outcome == CertificationOutcome::Collision) {
    char s[64];
    std::snprintf(s, sizeof s, "%.17g", failure.s);
    return "collides at segment " + std::to_string(first_failure) + ", s = " + s;
  }
  return "not certified: segment " + std::to_string(first_failure) + ": " + failure.reason;
}

PathCertification certify_path(const Se3Space& space, const geometry::CollisionBackend& certifier,
                               const std::vector<geometry::Pose>& path, const Termination* stop,
                               PlannerStatistics& stats, bool first_only) {
  PathCertification out;
  out.segments = path.size() < 2 ? 0 : path.size() - 1;
  MeteredBackend metered(certifier, stats);
  LocalPlannerSettings local;
  // The discrete-check settings are unused by certify(); they only have to be
  // valid. The clearance floor is the planners' automatic one.
  local.resolution = 0.01 * space.max_extent();
  local.contact_tolerance = 0.01 * local.resolution;
  const double r = space.metric().radius() > 0 ? space.metric().radius() : space.max_extent();
  local.certify_min_clearance = 1e-7 * r;
  LocalPlanner lp(space, metered, metered, local, stats);
  bool failed = false;
  const Progress none;  // a time or custom condition can still fire
  for (std::size_t i = 0; i < out.segments; ++i) {
    const Certification c = lp.certify(path[i], path[i + 1], stop, &none);
    if (c.outcome == CertificationOutcome::Certified) {
      ++out.certified_segments;
      ++stats.certified_segments;
      continue;
    }
    ++(c.outcome == CertificationOutcome::Collision ? out.colliding_segments : out.uncertified_segments);
    ++(c.outcome == CertificationOutcome::Collision ? stats.refuted_segments : stats.uncertified_segments);
    if (!failed) {
      failed = true;
      out.first_failure = i;
      out.failure = c;
      out.failure_pose = space.interpolate(path[i], path[i + 1], c.s);
    }
    if (first_only) break;
  }
  out.certified = out.segments > 0 && !failed;
  return out;
}

}  // namespace rrrt::planning
