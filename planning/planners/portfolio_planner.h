#pragma once
// The default planner: rrrt's planners raced on their own threads, the race
// decided by work rather than by the clock.
#include "planning/base/planner.h"
#include "planning/base/planning_context.h"

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace rrrt::planning {

/// Runs several of rrrt's tree planners on one query at once, one thread
/// (lane) each, and returns the certified path of the one that needed the
/// least work (search_work(): counted tree-walk tests and queries, not
/// seconds). A lane may hold stages, run one after another: a stage followed
/// by another stops unsolved once its own work exceeds its budget
/// (`stage_work` for a lane's first, `stage_growth` times the one before
/// for each later one: restarts with a growing budget), and the next starts
/// afresh; the lane's work is the sum of its stages'.
///
/// Why: no single planner is best everywhere. The bidirectional RRRT
/// (birrrt) solves the narrow passages (bugtrap, Twistycool, Abstract,
/// flange, notch) where OMPL's planners fail; ranged-rrt (basic RRT as
/// OMPL's, steps of 4% of the bounds in a metric where turning weighs
/// little) is the faster on open scenes (alpha-1.5, cubicles, our alpha),
/// where retraction costs more than it helps, and never solves notch, where
/// RRRT (rrrt) is the best of all. The default, birrrt+ranged-rrt>rrrt>birrrt,
/// races birrrt against ranged-rrt, which gives its thread to rrrt once it
/// has used `stage_work` unsolved (chosen past the work ranged-rrt needs on
/// the open problems, and small against what notch needs); rrrt, unsolved
/// after `stage_growth` times that, gives it to a second birrrt with its own
/// seed (repeat_seed): on a puzzle where birrrt wins (alpha 1.0), whose run
/// times spread widely from seed to seed, two runs race. Two cores run
/// both lanes for about the wall time of the faster: the winner waits until
/// the others have done as much work, which costs up to the ratio of their
/// time per unit of work (docs/planners.md, "The portfolio").
///
/// The race is reproducible: each member runs its own planner with the
/// portfolio's seed (a repeated member with repeat_seed(seed, k), which the
/// message names) and its own defaults (so `--planner NAME --seed S`
/// repeats a member's search exactly, adding its race values: for rrrt
/// `--param retraction_iterations=20`, for birrt, a member of other sets,
/// `--param extend_stop=last_valid`) and goes on until
/// it has solved or its work exceeds the least work at which some member
/// has solved (search_work: certification left out; while a member
/// certifies a path it found, the others wait once past its work, so that
/// the certification has the cores). The winner is the member that solved
/// with the least work (the first listed on a tie), whichever thread got
/// there first on the clock. Only a time limit that fires mid-race makes
/// the result depend on the machine, as for any planner.
///
/// Parameters: `members` (which planners race, '+' between lanes, '>'
/// between stages), `stage_work`, `stage_growth`, and every parameter of the
/// members (those of birrrt, and the standard extension's `extend_stop`):
/// a value the user sets goes to each member that has the parameter; the
/// others keep their own defaults. Two default to race values:
/// `extend_stop` (`race`: birrt stops at `last_valid`, a vertex one check
/// short of an obstacle, which extends further and certifies in fewer
/// windows; the others at their own default, ranged-rrt `reached`) and
/// `retraction_iterations` (`auto`: rrrt 20, which slides further along the
/// contact space into corridors such as notch's; birrrt the paper's 5), and
/// `late_retraction_work` (`auto`: birrrt slides as far once its own work
/// passes ranged-rrt's stage).
/// Result: the winner's path, tree, statistics and settings, under the
/// planner name "portfolio"; total_time is the race's wall time; message
/// names the winner and each member's work, lane by lane ("birrrt W1,
/// ranged-rrt W2 > rrrt W3 solved": the second lane's stages, the winner
/// having solved at the lane's W2 + W3).
class PortfolioPlanner : public Planner {
 public:
  PortfolioPlanner(std::shared_ptr<const PlanningContext> context, PlanningQuery query, std::uint64_t seed);
  ~PortfolioPlanner() override;

  std::string name() const override { return "portfolio"; }
  void setup() override;
  PlannerStatus solve(const Termination& termination) override;
  void clear() override;
  const PlannerResult& result() const override { return result_; }

  /// The member whose result is published (the winner once one solved).
  std::string winner() const { return members_.empty() ? std::string() : members_[winner_]->name(); }
  /// Member `i` (in `members` order; after setup()).
  const Planner& member(std::size_t i) const { return *members_.at(i); }
  /// The seed member `i` runs with: the portfolio's, or for a planner named
  /// a second time, repeat_seed(seed, 1), and so on.
  std::uint64_t member_seed(std::size_t i) const { return member_seeds_.at(i); }
  /// The published member's index (the winner once one solved).
  std::size_t winner_index() const { return winner_; }
  /// The seed of the `repeat`-th repetition of a member name (0: `seed`).
  static std::uint64_t repeat_seed(std::uint64_t seed, std::size_t repeat);
  /// Each member's work so far (search_work), in `members` order.
  std::vector<std::uint64_t> member_work() const;

  /// The lanes of a `members` value, each its stages in order
  /// ("birrrt+ranged-rrt>rrrt": {birrrt}, {ranged-rrt, rrrt}).
  static std::vector<std::vector<std::string>> lane_names(const std::string& members);
  /// The parameters `member` races with where the user left the portfolio's
  /// default, as (name, value) ({"retraction_iterations", "20"} for rrrt).
  static std::vector<std::pair<std::string, std::string>> race_values(const std::string& member);

 private:
  /// A member's solved work while it has not solved.
  static constexpr std::uint64_t kUnsolved = std::numeric_limits<std::uint64_t>::max();
  /// What the lanes of one race share (portfolio_race.cpp).
  class Race;

  void publish(const Termination& termination);
  std::unique_ptr<Planner> make_member(const std::string& member, std::uint64_t seed, bool racing) const;
  /// Runs every lane, lane 0 on the calling thread, each other on its own.
  void run_race(Race& race);
  /// Runs lane `lane`'s stages in turn until one solves or the race stops it.
  void run_lane(Race& race, std::size_t lane);

  std::shared_ptr<const PlanningContext> context_;
  PlanningQuery query_;
  std::uint64_t seed_;
  std::vector<std::unique_ptr<Planner>> members_;
  std::vector<std::uint64_t> member_seeds_;      // per member
  std::vector<std::vector<std::size_t>> lanes_;  // indices into members_, each lane's stages in order
  std::vector<std::uint64_t> solved_work_;       // per member; UINT64_MAX while unsolved
  std::size_t winner_ = 0;
  double elapsed_ = 0;
  PlannerResult result_;
};

}  // namespace rrrt::planning
