#pragma once
// The optimization-based retraction step (the paper's Sec. III, Optimize).
#include "geometry/disp.h"
#include "geometry/pose.h"
#include "planning/base/metered_backend.h"
#include "planning/certification/local_planner.h"
#include "planning/retraction/contact_space_search.h"
#include "planning/space/random.h"

#include <functional>
#include <string>
#include <vector>

namespace rrrt::planning {

/// Settings of the retraction (planners declare them as parameters; every
/// length is in scene units, DISP where it measures a motion).
struct RetractionSettings {
  int max_iterations = 5;         ///< the paper's value
  double contact_eps = 0.01;      ///< contact query: feature pairs closer than this
  std::size_t max_contacts = 64;  ///< at most this many pairs, closest first
  int candidates = 16;            ///< candidates per iteration (RandomProjection)
  double trust_region = 0.1;      ///< max DISP bound |v| + r|w| of a candidate step
  int shrink_attempts = 3;        ///< halve the trust region this often when all candidates collide
  double margin = 0;              ///< linearized separation required of candidates
  CandidateStrategy strategy = CandidateStrategy::RandomProjection;
};

/// "random" (the paper's) or "qp" (deterministic projection); throws InputError otherwise.
CandidateStrategy parse_candidate_strategy(const std::string& word);
std::string to_string(CandidateStrategy strategy);

/// One configuration of the sequence S.
struct RetractedConfiguration {
  geometry::Pose pose;
  bool from_contact_search = false;  ///< q_c (step 1); false: q_d (step 3) or q_r itself
  double disp_to_target = 0;         ///< DISP(pose, q_r)
};

struct RetractionOutcome {
  /// S: free configurations (each passed the exact collision check), DISP to
  /// q_r strictly decreasing; excludes the initial guess and duplicates.
  std::vector<RetractedConfiguration> sequence;
  int iterations = 0;
  bool reached_target = false;    ///< q_r itself was reached by a free motion (q_r is free)
  bool converged = false;         ///< stopped because DISP to q_r no longer decreased
  bool interrupted = false;       ///< the termination condition fired
  std::size_t contact_pairs = 0;  ///< contact pairs used, summed over iterations
};

/// Optimize(q_r, q_n): starting from the free configuration q_n, repeat at
/// most max_iterations times:
///  1. q_c = the last free configuration on the motion from the current
///     configuration toward q_r (the local planner's contact search);
///  2. the contact query at q_c (pairs within contact_eps; each pair's free
///     side decided by an exact orientation predicate);
///  3. each pair gives g_i + J_i xi >= 0 in the twist xi at q_c
///     (geometry/contact_constraint.h); candidates in that region inside the
///     trust region (contact_space_candidates) are applied to q_c, those the
///     exact backend finds colliding or out of bounds are discarded, and q_d
///     is the one closest to q_r in DISP (the trust region is halved up to
///     shrink_attempts times when every candidate collides);
///  4. stop when DISP(q_d, q_r) no longer decreases, else continue from q_d.
/// If q_r is reachable by a free motion from the current configuration, q_r
/// ends the sequence. `initial_contact`, when given, is the contact search
/// from q_n toward q_r already done by the caller (saves repeating it).
/// Exact: every configuration in S passed the exact collision check. Not
/// exact: the linearized region (a first-order model) and DISP's double
/// evaluation.
class Retraction {
 public:
  explicit Retraction(RetractionSettings settings) : settings_(settings) {}
  const RetractionSettings& settings() const { return settings_; }

  RetractionOutcome optimize(const geometry::Pose& q_r, const geometry::Pose& q_n, LocalPlanner& local,
                             MeteredBackend& backend, const geometry::DispMetric& metric, Rng& rng,
                             const std::function<bool()>& should_stop,
                             const ContactSearch* initial_contact = nullptr) const;

 private:
  /// Step 2-3 at q_c: the best free candidate, if any is closer to q_r than `best`.
  bool descend(const geometry::Pose& q_c, const geometry::Pose& q_r, LocalPlanner& local, MeteredBackend& backend,
               const geometry::DispMetric& metric, Rng& rng, double best, RetractedConfiguration& q_d,
               std::size_t& pairs_used) const;

  RetractionSettings settings_;
};

}  // namespace rrrt::planning
