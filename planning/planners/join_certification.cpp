#include "planning/planners/tree_planner.h"

#include "planning/planners/path_shortcut.h"
#include "planning/planners/tree_planner_helpers.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace rrrt::planning {

using tree_planner_helpers::Clock;
using tree_planner_helpers::seconds_since;

TreePlanner::JoinOutcome TreePlanner::try_join(const Join& join) {
  JoinedPath path = joined_path(join);
  const auto t0 = Clock::now();
  const Progress progress_now = certification_progress();
  const EdgeAnswers answers = certify_edges(path.edges, progress_now);
  std::size_t next_found = 0;
  for (std::size_t k = 0; k < path.edges.size(); ++k) {
    const PathEdge& e = path.edges[k];
    TreeVertex& child = trees_[e.tree].vertices[e.child];
    if (child.certified) continue;
    const std::optional<Certification>& ready = answers.from_background[k];
    if (ready) {
      local_->record(*ready);
      ++stats_.background_certified_segments;
    } else if (next_found >= answers.found.size() || answers.certified_now[next_found] != k) {
      throw std::logic_error("TreePlanner::try_join: a path edge without an answer");
    }
    const Certification& c = ready ? *ready : answers.found[next_found++];
    if (c.outcome == CertificationOutcome::Certified) {
      child.certified = true;
      ++stats_.certified_segments;
      continue;
    }
    stats_.certification_time += seconds_since(t0);
    return reject_join(join, path, k, c);
  }
  stats_.certification_time += seconds_since(t0);
  if (shortcut_attempts_ > 0) path.poses = shortcut(std::move(path.poses), progress_now);
  solution_ = std::move(path.poses);
  return JoinOutcome::Solved;
}

std::vector<std::size_t> TreePlanner::chain_to(int tree, std::size_t vertex) const {
  std::vector<std::size_t> chain;
  const std::vector<TreeVertex>& vs = trees_[tree].vertices;
  for (std::int64_t v = static_cast<std::int64_t>(vertex); v >= 0; v = vs[static_cast<std::size_t>(v)].parent)
    chain.push_back(static_cast<std::size_t>(v));
  std::reverse(chain.begin(), chain.end());
  return chain;
}

TreePlanner::JoinedPath TreePlanner::joined_path(const Join& join) const {
  // The path: start-tree root -> join vertex, then (bidirectional) back down
  // the goal tree to its root. Edges in path order; a motion is certified in
  // either direction, so goal-tree edges are checked parent -> child.
  JoinedPath path;
  const std::vector<std::size_t> a = chain_to(0, join.start_vertex);
  for (std::size_t i = 0; i < a.size(); ++i) {
    path.poses.push_back(trees_[0].vertices[a[i]].pose);
    if (i > 0) path.edges.push_back({0, a[i - 1], a[i]});
  }
  if (join.goal_vertex != kNoVertex) {
    const std::vector<std::size_t> b = chain_to(1, join.goal_vertex);
    for (std::size_t i = b.size(); i-- > 1;) {
      path.poses.push_back(trees_[1].vertices[b[i - 1]].pose);
      path.edges.push_back({1, b[i - 1], b[i]});
    }
  }
  return path;
}

Progress TreePlanner::certification_progress() const {
  Progress progress_now = progress();
  progress_now.certifying = true;
  // Said once before the first check (a short certification has none); a
  // stop it asks for is seen at the next check.
  if (termination_ != nullptr) (void)(*termination_)(progress_now);
  return progress_now;
}

TreePlanner::EdgeAnswers TreePlanner::certify_edges(const std::vector<PathEdge>& edges, const Progress& progress_now) {
  // The edges not certified yet: the background certifier's finished
  // answers are taken (up to the first that fails), the rest certified
  // here in path order on certify_threads threads.
  EdgeAnswers answers;
  answers.from_background.resize(edges.size());
  std::vector<std::pair<geometry::Pose, geometry::Pose>> motions;
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const PathEdge& e = edges[k];
    if (trees_[e.tree].vertices[e.child].certified) continue;
    std::optional<Certification>& ready = answers.from_background[k];
    if (background_) ready = background_->take(edge_key(e.tree, e.child));
    if (ready) {
      if (ready->outcome != CertificationOutcome::Certified) break;
      continue;
    }
    answers.certified_now.push_back(k);
    motions.emplace_back(trees_[e.tree].vertices[e.parent].pose, trees_[e.tree].vertices[e.child].pose);
  }
  // The background worker waits meanwhile: on a busy core its slices (nice
  // or not) would stall the path's own certification.
  if (background_ && !motions.empty()) background_->pause();
  answers.found = local_->certify_in_order(motions, termination_, &progress_now);
  if (background_ && !motions.empty()) background_->resume();
  feed_background();
  return answers;
}

TreePlanner::JoinOutcome TreePlanner::reject_join(const Join& join, const JoinedPath& path, std::size_t edge,
                                                  const Certification& c) {
  const PathEdge& e = path.edges[edge];
  failed_path_ = path.poses;
  std::ostringstream o;
  o << "segment " << edge + 1 << " of " << path.edges.size() << " (" << (e.tree == 1 ? "goal-tree " : "") << "vertex "
    << e.parent << " -> " << e.child << ") "
    << (c.outcome == CertificationOutcome::Collision ? "collides" : "is not certified") << ": " << c.reason;
  failure_message_ = o.str();
  if (c.unsupported) {
    // No motion can be certified with this backend: keep the tree, stop.
    ++stats_.uncertified_segments;
    cannot_certify_ = true;
    return JoinOutcome::Refuted;
  }
  if (c.interrupted) {
    // Out of time: keep the edge; a later solve() checks this join again.
    pending_joins_.insert(pending_joins_.begin(), join);
    return JoinOutcome::Interrupted;
  }
  if (c.outcome == CertificationOutcome::Collision)
    ++stats_.refuted_segments;
  else
    ++stats_.uncertified_segments;
  prune(e.tree, e.child);
  return JoinOutcome::Refuted;
}

std::vector<geometry::Pose> TreePlanner::shortcut(std::vector<geometry::Pose> path, const Progress& progress_now) {
  const auto t0 = Clock::now();
  ShortcutStats st;
  path = shortcut_path(std::move(path), *local_, *rng_, shortcut_attempts_, &st, termination_, &progress_now);
  stats_.shortcut_time += seconds_since(t0);
  stats_.shortcut_attempts += st.attempts;
  stats_.shortcuts_accepted += st.accepted;
  return path;
}

}  // namespace rrrt::planning
