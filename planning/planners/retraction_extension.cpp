#include "planning/planners/retraction_extension.h"

#include "geometry/input_error.h"

#include <algorithm>
#include <chrono>
#include <limits>

namespace rrrt::planning {

void RetractionExtension::declare_parameters(ParameterSet& p) {
  p.declare_integer("retraction_iterations", "", "max iterations of one retraction step (the paper's 5)", 5, 1, 1000);
  constexpr double kNever = std::numeric_limits<double>::infinity();
  const char* const late_work =
      "once the run's search work exceeds this, a retraction step may take "
      "late_retraction_iterations (inf: never)";
  p.declare_real("late_retraction_work", "work units (search_work)", late_work, kNever, 0, kNever);
  p.declare_integer("late_retraction_iterations", "",
                    "max iterations of one retraction step after late_retraction_work (at least retraction_iterations)",
                    20, 1, 1000);
  p.declare_auto_real("contact_eps", "scene units", "contact query tolerance: feature pairs closer than this",
                      "max(2 x contact_tolerance, 2% of the robot's hull radius)", 0, 1e300);
  p.declare_auto_real("trust_region", "DISP (scene units)", "max step of a retraction candidate",
                      "50% of the robot's hull radius", 0, 1e300);
  p.declare_integer("max_contacts", "pairs", "contact query: at most this many feature pairs, the closest", 64, 1,
                    100000);
  p.declare_integer("candidates", "", "candidates per retraction iteration (random strategy)", 16, 1, 100000);
  p.declare_choice("candidate_strategy", "random: the paper's sampling; qp: deterministic projection", "random",
                   {"random", "qp"});
  p.declare_choice("retract", "which samples are retracted: all (the paper's) or colliding ones only", "all",
                   {"all", "colliding"});
  p.declare_integer("enhancement_samples", "", "extra samples of vertex enhancement (0: off)", 4, 0, 1000);
  p.declare_auto_real("enhancement_radius", "DISP (scene units)", "vertex enhancement: sampling radius",
                      "2 x trust_region", 0, 1e300);
}

void RetractionExtension::setup(ParameterSet& p, const PlanningContext& context) {
  if (!context.backend->capabilities().contacts)
    throw InputError("the retraction needs contact queries, which backend '" + context.backend->name() +
                     "' does not answer: search with the exact backend (cgal), or choose a planner without "
                     "retraction (rrt, ranged-rrt, birrt)");
  const double radius = context.space->metric().radius();
  const double scale = radius > 0 ? radius : context.space->max_extent();
  if (p.is_auto("contact_eps")) p.resolve_auto("contact_eps", std::max(2 * p.real("contact_tolerance"), 0.02 * scale));
  if (p.is_auto("trust_region")) p.resolve_auto("trust_region", 0.5 * scale);
  if (p.is_auto("enhancement_radius")) p.resolve_auto("enhancement_radius", 2 * p.real("trust_region"));
  RetractionSettings s;
  s.max_iterations = static_cast<int>(p.integer("retraction_iterations"));
  s.contact_eps = p.real("contact_eps");
  s.trust_region = p.real("trust_region");
  s.max_contacts = static_cast<std::size_t>(p.integer("max_contacts"));
  s.candidates = static_cast<int>(p.integer("candidates"));
  s.strategy = parse_candidate_strategy(p.choice("candidate_strategy"));
  // Candidates keep a linearized clearance of the contact tolerance, so that
  // they are separated rather than touching.
  s.margin = p.real("contact_tolerance");
  if (!(s.contact_eps > s.margin))
    throw InputError("parameter contact_eps: must exceed contact_tolerance (" + p.text("contact_tolerance") +
                     "), got " + p.text("contact_eps"));
  if (!(s.trust_region > 0))
    throw InputError("parameter trust_region: must be positive, got " + p.text("trust_region"));
  retraction_ = std::make_unique<Retraction>(s);
  late_work_ = p.real("late_retraction_work");
  s.max_iterations = std::max(s.max_iterations, static_cast<int>(p.integer("late_retraction_iterations")));
  late_retraction_ = std::make_unique<Retraction>(s);
  retract_free_samples_ = p.choice("retract") == "all";
  enhancement_samples_ = static_cast<int>(p.integer("enhancement_samples"));
  enhancement_radius_ = p.real("enhancement_radius");
}

void RetractionExtension::extend(const geometry::Pose& q_r, bool goal_sample, ExtensionHost& host) {
  (void)goal_sample;
  const Neighbor n = host.nearest(q_r);
  if (!(n.distance > 0)) return;  // already in the tree
  const geometry::Pose q_n = host.vertices()[n.id].pose;
  LocalPlanner& local = host.local_planner();
  const ContactSearch contact = local.find_contact(q_n, q_r);
  if (!contact.collided) {
    host.add_vertex(q_r, n.id, VertexTag::FreeSample);
    return;
  }
  if (!retract_free_samples_ && local.is_valid(q_r)) {
    // Ablation: free samples get only the standard extension.
    if (contact.s_free > 0) host.add_vertex(contact.last_free, n.id, VertexTag::Contact);
    return;
  }

  // A run still unsolved after late_work_ is a narrow passage, where sliding
  // further along the contact space pays; a quick one keeps the short step.
  const Retraction& retraction =
      static_cast<double>(search_work(host.statistics())) > late_work_ ? *late_retraction_ : *retraction_;
  const auto t0 = std::chrono::steady_clock::now();
  const RetractionOutcome s = retraction.optimize(
      q_r, q_n, local, host.backend(), host.space().metric(), host.rng(), [&host] { return host.should_stop(); },
      &contact);
  PlannerStatistics& stats = host.statistics();
  stats.retraction_time += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++stats.retraction_count;

  // The standard extension toward every q_i. A q_c found by a contact search
  // from a configuration already in the tree (q_n, or the previous q_d once
  // added) was checked on exactly that motion: it is linked to it directly.
  std::size_t linked_from = n.id;
  for (const auto& q_i : s.sequence) {
    if (host.should_stop()) return;
    if (q_i.from_contact_search && linked_from != kNoVertex) {
      if (host.space().distance(host.vertices()[linked_from].pose, q_i.pose) > 0)
        linked_from = host.add_vertex(q_i.pose, linked_from, VertexTag::Contact);
      continue;
    }
    const VertexTag tag = q_i.from_contact_search   ? VertexTag::Contact
                          : q_i.disp_to_target == 0 ? VertexTag::FreeSample
                                                    : VertexTag::Retracted;
    const Extension e = host.extend(q_i.pose, tag);
    linked_from = e.outcome == Extension::Outcome::Reached ? e.vertex : kNoVertex;
    if (e.outcome != Extension::Outcome::Reached && enhancement_samples_ > 0 && e.from != kNoVertex &&
        host.space().distance(host.vertices()[e.from].pose, q_i.pose) <= enhancement_radius_)
      enhance(q_i.pose, host);
  }
}

void RetractionExtension::enhance(const geometry::Pose& q_i, ExtensionHost& host) {
  const double radius = host.space().metric().radius();
  const double r = radius > 0 ? radius : 1.0;
  for (int k = 0; k < enhancement_samples_ && !host.should_stop(); ++k) {
    Twist xi;
    for (int j = 0; j < 6; ++j) xi[j] = host.rng().normal() * (j < 3 ? 1.0 : 1.0 / r);
    const double bound = twist_disp_bound(xi, r);
    if (!(bound > 0)) continue;
    xi *= enhancement_radius_ * host.rng().uniform01() / bound;
    const geometry::Pose sample = apply_twist(q_i, xi);
    if (host.local_planner().is_valid(sample)) host.extend(sample, VertexTag::Enhancement);
  }
}

}  // namespace rrrt::planning
