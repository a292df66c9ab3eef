#include "planning/planners/portfolio_planner.h"

#include "planning/planner_factory.h"
#include "planning/planners/standard_extension.h"

#include <map>
#include <sstream>

namespace rrrt::planning {

namespace {

// ranged-rrt's stage: enough work for it to solve the open problems it is
// raced for, little against what a narrow passage such as notch's needs,
// where it never solves and hands its thread to rrrt. Each later stage gets
// stage_growth times the budget of the one before (restarts with a growing
// budget): rrrt's covers notch's corridors; a query still unsolved after it
// is a puzzle on which birrrt wins, and a second birrrt, with its own seed,
// races the first.
constexpr long long kDefaultStageWork = 8000000;
constexpr long long kDefaultStageGrowth = 8;
const char* const kDefaultMembers = "birrrt+ranged-rrt>rrrt>birrrt";

// A member's value for a parameter the user left at the portfolio's default
// (extend_stop race, retraction_iterations auto); the other members keep
// their own defaults.
struct RaceValue {
  const char* member;
  const char* parameter;
  const char* value;
};
// birrt: a vertex one check short of an obstacle extends further and
// certifies in fewer windows (it wins open scenes with it). rrrt: 20
// retraction iterations instead of the paper's 5 let a retraction slide
// further along the contact space, into a corridor such as notch's, with
// less work. birrrt keeps 5 while its work is within ranged-rrt's stage
// (with 20 from the start it loses races on open scenes that it wins with
// 5) and slides as far as rrrt after it, when the query is a puzzle such as
// alpha 1.0 (docs/notes/lab-notebook.md and docs/alpha-1.0.md).
constexpr RaceValue kRaceValues[] = {{"birrt", "extend_stop", "last_valid"},
                                     {"rrrt", "retraction_iterations", "20"},
                                     {"birrrt", "late_retraction_work", "8000000"}};

// "birrt last_valid, the other members their own default": what the race
// gives `parameter`, for its help text.
std::string race_rule(const std::string& parameter) {
  std::string rule;
  for (const RaceValue& race : kRaceValues)
    if (parameter == race.parameter) rule += std::string(race.member) + " " + race.value + ", ";
  return rule + "the other members their own default";
}

// The member sets one may race: '+' separates lanes (one thread each), '>'
// the stages of a lane (the next starts where the last stopped unsolved).
const std::vector<std::string>& member_sets() {
  static const std::vector<std::string> sets = {"birrrt+ranged-rrt>rrrt>birrrt",
                                                "birrrt+ranged-rrt>rrrt",
                                                "birrrt+ranged-rrt",
                                                "birrrt+birrt",
                                                "birrrt+birrt+ranged-rrt",
                                                "birrrt+rrrt",
                                                "birrrt+rrrt+birrt",
                                                "rrrt+birrt",
                                                "birrrt+birrrt",
                                                "ranged-rrt>rrrt>birrrt",
                                                "ranged-rrt>rrrt",
                                                "rrrt>ranged-rrt",
                                                "birrrt",
                                                "rrrt"};
  return sets;
}

// Splits `text` at every `sep`.
std::vector<std::string> split_at(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = text.find(sep, start);
    parts.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) return parts;
    start = at + 1;
  }
}

}  // namespace

std::vector<std::pair<std::string, std::string>> PortfolioPlanner::race_values(const std::string& member) {
  std::vector<std::pair<std::string, std::string>> values;
  for (const RaceValue& race : kRaceValues)
    if (member == race.member) values.emplace_back(race.parameter, race.value);
  return values;
}

std::vector<std::vector<std::string>> PortfolioPlanner::lane_names(const std::string& members) {
  std::vector<std::vector<std::string>> lanes;
  for (const std::string& lane : split_at(members, '+')) lanes.push_back(split_at(lane, '>'));
  return lanes;
}

PortfolioPlanner::PortfolioPlanner(std::shared_ptr<const PlanningContext> context, PlanningQuery query,
                                   std::uint64_t seed)
    : context_(std::move(context)), query_(query), seed_(seed) {
  // birrrt declares every parameter any member has.
  parameters_ = make_planner("birrrt", context_, query_, seed_)->parameters();
  for (const char* raced : {"retraction_iterations", "late_retraction_work"})
    parameters_.allow_auto(raced, std::string("each member's race value: ") + race_rule(raced));
  parameters_.declare_choice("members",
                             "planners raced, '+' between threads, '>' between the stages of a thread (the "
                             "least work to a certified path wins)",
                             kDefaultMembers, member_sets());
  parameters_.declare_integer("stage_work", "work units (search_work)",
                              "a lane's first stage, when another follows, stops unsolved once its search work "
                              "exceeds this",
                              kDefaultStageWork, 1, 1000000000000000LL);
  parameters_.declare_integer("stage_growth", "factor",
                              "each later stage followed by another gets this many times the work of the one before",
                              kDefaultStageGrowth, 1, 1000000);
  // The standard extension's stop (birrrt has none): "race" keeps each
  // member's race value, birrt's last_valid (it wins open scenes with it)
  // and the others' own defaults.
  std::vector<std::string> stops = StandardExtension::extend_stop_names();
  std::string listed;
  for (const std::string& s : stops) listed += (listed.empty() ? "" : ", ") + s;
  stops.insert(stops.begin(), "race");
  parameters_.declare_choice("extend_stop",
                             "where a standard extension that collides stops: race (" + race_rule("extend_stop") +
                                 ") or, for every member, one of " + listed,
                             "race", stops);
  result_.planner = name();
  result_.seed = seed_;
  result_.settings = parameters_.snapshot();
}

PortfolioPlanner::~PortfolioPlanner() = default;

std::uint64_t PortfolioPlanner::repeat_seed(std::uint64_t seed, std::size_t repeat) {
  if (repeat == 0) return seed;
  // splitmix64's finalizer: nearby seeds and repeats give unrelated streams.
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * repeat;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

void PortfolioPlanner::setup() {
  members_.clear();
  member_seeds_.clear();
  lanes_.clear();
  const std::vector<std::vector<std::string>> lanes = lane_names(parameters_.choice("members"));
  std::map<std::string, std::size_t> repeats;
  for (const auto& lane : lanes) {
    lanes_.emplace_back();
    for (const std::string& member : lane) {
      lanes_.back().push_back(members_.size());
      member_seeds_.push_back(repeat_seed(seed_, repeats[member]++));
      members_.push_back(make_member(member, member_seeds_.back(), lanes.size() > 1));
    }
  }
  solved_work_.assign(members_.size(), kUnsolved);
  winner_ = 0;
  elapsed_ = 0;
  result_ = PlannerResult{};
  result_.planner = name();
  result_.seed = seed_;
  result_.settings = parameters_.snapshot();
}

std::unique_ptr<Planner> PortfolioPlanner::make_member(const std::string& member, std::uint64_t seed,
                                                       bool racing) const {
  auto planner = make_planner(member, context_, query_, seed);
  // Each member keeps its own defaults (ranged-rrt's range and metric) but
  // for its race values; what the user set on the portfolio goes to every
  // member that has it.
  for (const ParameterSpec& spec : planner->parameters().specs()) {
    if (!parameters_.is_default(spec.name)) {
      planner->parameters().set(spec.name, parameters_.text(spec.name));
      continue;
    }
    for (const auto& [parameter, value] : race_values(member))
      if (spec.name == parameter) planner->parameters().set(parameter, value);
  }
  // Two or more lanes keep both cores busy: no core is idle for a
  // background certifier.
  if (racing) planner->parameters().set("certify_background", "false");
  planner->setup();  // throws InputError for a bad value, naming the parameter
  return planner;
}

std::vector<std::uint64_t> PortfolioPlanner::member_work() const {
  std::vector<std::uint64_t> work;
  for (const auto& m : members_) work.push_back(search_work(m->result().stats));
  return work;
}

void PortfolioPlanner::clear() {
  if (!members_.empty()) setup();
}

void PortfolioPlanner::publish(const Termination& termination) {
  // The winner: least work among those solved (the first on a tie); with no
  // solution, the first member whose outcome says most (not certified before
  // timeout), else the first.
  winner_ = 0;
  for (std::size_t i = 0; i < members_.size(); ++i) {
    if (solved_work_[i] < solved_work_[winner_] ||
        (solved_work_[winner_] == kUnsolved && solved_work_[i] == kUnsolved &&
         members_[i]->result().status == PlannerStatus::SolvedNotCertified &&
         members_[winner_]->result().status != PlannerStatus::SolvedNotCertified))
      winner_ = i;
  }
  const PlannerResult& w = members_[winner_]->result();
  result_ = w;
  result_.planner = name();
  result_.seed = seed_;  // the portfolio's, also when a repeated member won with its own
  result_.stats.total_time = elapsed_;
  result_.settings.push_back({"members", parameters_.choice("members"), "", ""});
  if (w.status == PlannerStatus::InvalidStart || w.status == PlannerStatus::InvalidGoal) return;
  if (solved_work_[winner_] == kUnsolved) {
    // Members stopped by the race's own condition: say what stopped the race.
    Progress p;
    p.iterations = w.stats.iterations;
    p.tree_size = w.stats.tree_size;
    p.memory_bytes = w.stats.memory_bytes;
    p.work = search_work(w.stats);
    result_.stop_reason = termination.reason(p);
    if (w.status != PlannerStatus::SolvedNotCertified)
      result_.message = "no path yet (" + to_string(result_.stop_reason) + ")";
  }
  std::ostringstream note;
  auto named = [this](std::size_t i) {
    std::string text = members_[i]->name();
    if (member_seeds_[i] != seed_) text += " (seed " + std::to_string(member_seeds_[i]) + ")";
    return text;
  };
  note << named(winner_) << ": " << result_.message << " (race by work:";
  const std::vector<std::uint64_t> work = member_work();
  for (std::size_t lane = 0; lane < lanes_.size(); ++lane) {
    for (std::size_t k = 0; k < lanes_[lane].size(); ++k) {
      const std::size_t i = lanes_[lane][k];
      if (k > 0 && work[i] == 0) break;  // a stage never started
      const char* before = k > 0 ? " > " : lane > 0 ? ", " : " ";
      note << before << named(i) << " " << work[i] << (solved_work_[i] != kUnsolved ? " solved" : "");
    }
  }
  note << ")";
  result_.message = note.str();
}

}  // namespace rrrt::planning
