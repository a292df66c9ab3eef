#include "planning/planners/tree_planner.h"

#include "planning/planners/active_tree_host.h"
#include "planning/planners/tree_planner_helpers.h"

#include <stdexcept>

namespace rrrt::planning {

using tree_planner_helpers::Clock;
using tree_planner_helpers::same_pose;
using tree_planner_helpers::seconds_since;

TreePlanner::TreePlanner(std::string name, std::shared_ptr<const PlanningContext> context, PlanningQuery query,
                         std::unique_ptr<ExtensionStrategy> strategy, std::uint64_t seed, TreeMode mode)
    : name_(std::move(name)),
      context_(std::move(context)),
      query_(query),
      strategy_(std::move(strategy)),
      seed_(seed),
      mode_(mode) {
  if (!context_ || !context_->space || !context_->backend) throw std::logic_error("TreePlanner: incomplete context");
  if (!strategy_) throw std::logic_error("TreePlanner: no extension strategy");
  declare_parameters();
  strategy_->declare_parameters(parameters_);
  host_ = std::make_unique<ActiveTreeHost>(*this);
  result_.planner = name_;
  result_.seed = seed_;
  result_.settings = parameters_.snapshot();
}

TreePlanner::~TreePlanner() = default;

void TreePlanner::clear() {
  if (is_setup_) setup();  // rebuilds the run state with the same settings
}

double TreePlanner::elapsed() const { return seconds_since(run_start_); }

Progress TreePlanner::progress() const {
  Progress p;
  p.iterations = stats_.iterations;
  p.solution_found = !solution_.empty();
  for (const Tree& t : trees_) {
    p.tree_size += t.vertices.size();
    p.memory_bytes += t.vertices.capacity() * sizeof(TreeVertex) + t.nn_to_vertex.capacity() * sizeof(std::size_t) +
                      (t.nn ? t.nn->memory_bytes() : 0);
  }
  p.work = search_work(stats_);
  return p;
}

bool TreePlanner::should_stop() const { return termination_ != nullptr && (*termination_)(progress()); }

PlannerStatus TreePlanner::solve(const Termination& termination) {
  if (!is_setup_) setup();
  const auto t0 = Clock::now();
  if (!started_) start_search(t0);
  if (invalid_query_) {
    publish(query_status_, StopReason::None);
    return query_status_;
  }
  termination_ = &termination;
  local_->set_interrupt([this] { return should_stop(); });
  if (background_) background_->resume();
  StopReason reason = search(termination);
  stop_search(t0);
  const PlannerStatus status = run_status(reason);
  publish(status, reason);
  return status;
}

void TreePlanner::start_search(Clock::time_point now) {
  started_ = true;
  run_start_ = now;
  if (!check_query()) {
    invalid_query_ = true;
    return;
  }
  active_ = 0;
  add_vertex(query_.start, kNoVertex, VertexTag::Start);
  if (mode_ == TreeMode::Bidirectional) {
    active_ = 1;
    add_vertex(query_.goal, kNoVertex, VertexTag::Goal);
    active_ = 0;
  }
  if (same_pose(query_.start, query_.goal)) solution_ = {query_.start};
}

StopReason TreePlanner::search(const Termination& termination) {
  while (solution_.empty() && !cannot_certify_) {
    const Progress now = progress();
    if (termination(now)) return termination.reason(now);
    grow_once();
    settle_pending_joins();
  }
  return StopReason::None;
}

void TreePlanner::grow_once() {
  ++stats_.iterations;
  // The trees alternate (bidirectional mode), start tree first.
  active_ = mode_ == TreeMode::Bidirectional && stats_.iterations % 2 == 0 ? 1 : 0;
  // Always draw the bias coin, then the sample: a fixed sequence per seed.
  const bool goal_sample = rng_->bernoulli(goal_bias_);
  const geometry::Pose& target = mode_ == TreeMode::Single ? query_.goal : trees_[1 - active_].vertices[0].pose;
  const geometry::Pose q_r = goal_sample ? target : context_->space->sample_uniform(*rng_);
  const std::size_t before = active().vertices.size();
  strategy_->extend(q_r, goal_sample, *host_);
  if (mode_ == TreeMode::Bidirectional && pending_joins_.empty() && active().vertices.size() > before &&
      !host_->should_stop())
    connect_step(active().vertices.size() - 1);
  active_ = 0;
}

void TreePlanner::stop_search(Clock::time_point solve_start) {
  termination_ = nullptr;
  local_->set_interrupt({});
  if (background_) {
    background_->pause();  // no CPU between solve() calls
    stats_.background_certification_time = background_->busy_seconds();
  }
  stats_.total_time += seconds_since(solve_start);
}

PlannerStatus TreePlanner::run_status(StopReason& reason) const {
  if (!solution_.empty()) {
    if (reason == StopReason::None) reason = StopReason::Solution;
    return PlannerStatus::CertifiedSolution;
  }
  if (!failed_path_.empty()) return PlannerStatus::SolvedNotCertified;
  if (reason == StopReason::Memory) return PlannerStatus::MemoryLimit;
  return PlannerStatus::Timeout;
}

}  // namespace rrrt::planning
