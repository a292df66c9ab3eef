#include "planning/retraction/retraction.h"

#include "geometry/contact_constraint.h"
#include "geometry/input_error.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace rrrt::planning {

CandidateStrategy parse_candidate_strategy(const std::string& word) {
  if (word == "random") return CandidateStrategy::RandomProjection;
  if (word == "qp") return CandidateStrategy::QuadraticProjection;
  throw InputError("unknown candidate strategy '" + word + "' (expected random or qp)");
}

std::string to_string(CandidateStrategy strategy) {
  return strategy == CandidateStrategy::QuadraticProjection ? "qp" : "random";
}

bool Retraction::descend(const geometry::Pose& q_c, const geometry::Pose& q_r, LocalPlanner& local,
                         MeteredBackend& backend, const geometry::DispMetric& metric, Rng& rng, double best,
                         RetractedConfiguration& q_d, std::size_t& pairs_used) const {
  geometry::ContactRequest request;
  request.eps = settings_.contact_eps;
  request.max_pairs = settings_.max_contacts;
  request.known_free = true;  // q_c: the contact search's last free configuration
  geometry::ContactResult contacts;
  backend.contacts(q_c, request, contacts);
  if (contacts.in_collision || contacts.status != geometry::QueryStatus::Decided) return false;

  ContactSpaceQuery query;
  query.contact_pose = q_c;
  query.target = q_r;
  query.hull_body = metric.hull_vertices();
  query.hull_radius = metric.radius();
  query.constraints.reserve(contacts.pairs.size());
  for (const auto& pair : contacts.pairs)
    query.constraints.push_back({geometry::contact_jacobian(pair, q_c), pair.separation});
  pairs_used += contacts.pairs.size();

  ContactSpaceSearchSettings search;
  search.candidates = settings_.candidates;
  search.margin = settings_.margin;
  search.trust_region = std::min(settings_.trust_region, metric.distance(q_c, q_r));
  bool found = false;
  std::vector<std::pair<double, geometry::Pose>> ranked;  // candidates closer than `best`, with their DISP
  for (int attempt = 0; attempt <= settings_.shrink_attempts && !found; ++attempt, search.trust_region *= 0.5) {
    const auto twists = contact_space_candidates(query, search, settings_.strategy, [&rng] { return rng.normal(); });
    // The valid candidate nearest q_r (the first of them on a tie): tried
    // nearest first, so the first valid one is it and the others need no
    // collision query.
    ranked.clear();
    for (const auto& xi : twists) {
      const geometry::Pose candidate = apply_twist(q_c, xi);
      const double d = metric.distance(candidate, q_r);
      if (d < best) ranked.emplace_back(d, candidate);
    }
    std::stable_sort(ranked.begin(), ranked.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    for (const auto& [d, candidate] : ranked) {
      if (!local.is_valid(candidate)) continue;
      best = d;
      q_d = {candidate, false, d};
      found = true;
      break;
    }
  }
  return found;
}

RetractionOutcome Retraction::optimize(const geometry::Pose& q_r, const geometry::Pose& q_n, LocalPlanner& local,
                                       MeteredBackend& backend, const geometry::DispMetric& metric, Rng& rng,
                                       const std::function<bool()>& should_stop,
                                       const ContactSearch* initial_contact) const {
  RetractionOutcome out;
  geometry::Pose current = q_n;
  double best = metric.distance(q_n, q_r);
  for (; out.iterations < settings_.max_iterations; ++out.iterations) {
    if (should_stop && should_stop()) {
      out.interrupted = true;
      break;
    }
    // 1. Project into the contact space along the motion toward q_r.
    const ContactSearch contact =
        out.iterations == 0 && initial_contact ? *initial_contact : local.find_contact(current, q_r);
    if (!contact.collided) {
      out.sequence.push_back({q_r, false, 0.0});
      out.reached_target = true;
      break;
    }
    const geometry::Pose q_c = contact.last_free;
    const double d_c = metric.distance(q_c, q_r);
    if (d_c < best) {
      out.sequence.push_back({q_c, true, d_c});
      best = d_c;
    }
    // 2-3. Contact query and the search of the local contact space.
    RetractedConfiguration q_d;
    if (!descend(q_c, q_r, local, backend, metric, rng, best, q_d, out.contact_pairs)) {
      out.converged = true;  // 4. no candidate decreases DISP to q_r
      break;
    }
    out.sequence.push_back(q_d);
    best = q_d.disp_to_target;
    current = q_d.pose;
  }
  return out;
}

}  // namespace rrrt::planning
