#include "planning/planners/portfolio_planner.h"

#include "planning/planner_factory.h"
#include "planning/planners/standard_extension.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>

namespace rrrt::planning {

namespace {

constexpr std::uint64_t kUnsolved = std::numeric_limits<std::uint64_t>::max();
// ranged-rrt solved every open problem within this (20 seeds each of
// alpha-1.5, cubicles, our alpha and Easy, but alpha-1.5's seed 17 at 18.9M,
// which birrrt solves at 0.3 s), about 0.3 s of its search on notch, where it
// never solves (README, "The default planner").
constexpr long long kDefaultStageWork = 8000000;
const char* const kDefaultMembers = "birrrt+ranged-rrt>rrrt";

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
// further along the contact space: notch 0.95, seeds 1-60, a median 17.5M
// units of work against 28.7M (seeds 1-30) and 51.6M (31-60) with 5 (README,
// "On 347ab58"). birrrt keeps 5: with 20 it loses Easy's and the flange's
// races it wins now.
constexpr RaceValue kRaceValues[] = {{"birrt", "extend_stop", "last_valid"},
                                     {"rrrt", "retraction_iterations", "20"}};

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
  static const std::vector<std::string> sets = {"birrrt+ranged-rrt>rrrt",
                                                "birrrt+ranged-rrt",
                                                "birrrt+birrt",
                                                "birrrt+birrt+ranged-rrt",
                                                "birrrt+rrrt",
                                                "birrrt+rrrt+birrt",
                                                "rrrt+birrt",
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

// Lowers `target` to `value` if that is smaller (a lock-free running minimum).
void lower_to(std::atomic<std::uint64_t>& target, std::uint64_t value) {
  std::uint64_t now = target.load();
  while (value < now && !target.compare_exchange_weak(now, value)) {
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
  parameters_.allow_auto("retraction_iterations", "each member's race value: " + race_rule("retraction_iterations"));
  parameters_.declare_choice("members",
                             "planners raced, '+' between threads, '>' between the stages of a thread (the "
                             "least work to a certified path wins)",
                             kDefaultMembers, member_sets());
  parameters_.declare_integer("stage_work", "work units (search_work)",
                              "a stage followed by another stops unsolved once its search work exceeds this",
                              kDefaultStageWork, 1, 1000000000000000LL);
  // The standard extension's stop (birrrt has none): "race" keeps each
  // member's race value, birrt's last_valid (it wins open scenes with it;
  // README, "The default planner") and the others' own defaults.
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

void PortfolioPlanner::setup() {
  members_.clear();
  lanes_.clear();
  const std::vector<std::vector<std::string>> lanes = lane_names(parameters_.choice("members"));
  for (const auto& lane : lanes) {
    lanes_.emplace_back();
    for (const std::string& member : lane) {
      lanes_.back().push_back(members_.size());
      members_.push_back(make_member(member, lanes.size() > 1));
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

std::unique_ptr<Planner> PortfolioPlanner::make_member(const std::string& member, bool racing) const {
  auto planner = make_planner(member, context_, query_, seed_);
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

PlannerStatus PortfolioPlanner::solve(const Termination& termination) {
  if (members_.empty()) setup();
  const auto t0 = std::chrono::steady_clock::now();
  std::atomic<std::uint64_t> least_work{kUnsolved};
  for (std::uint64_t w : solved_work_) lower_to(least_work, w);
  if (least_work.load() == kUnsolved) {
    // The caller's condition may hold state that is not thread safe (a
    // progress line): members evaluate it one at a time.
    std::mutex outer;
    // While a member certifies a path it found with work W, the others wait
    // once past W instead of taking the cores its certification needs: if
    // the path certifies, W is the least work and they stop; if not, they go
    // on. Waiting changes no member's search, only when it runs.
    std::vector<std::atomic<std::uint64_t>> certifying_at(lanes_.size());
    for (auto& w : certifying_at) w = kUnsolved;
    std::mutex verdict_mutex;
    std::condition_variable verdict;
    auto tell = [&](std::size_t lane, std::uint64_t work) {
      if (certifying_at[lane].exchange(work) == work) return;
      const std::lock_guard<std::mutex> lock(verdict_mutex);
      verdict.notify_all();
    };
    auto another_certifies_below = [&](std::size_t lane, std::uint64_t work) {
      for (std::size_t k = 0; k < lanes_.size(); ++k)
        if (k != lane && certifying_at[k].load() < work) return true;
      return false;
    };
    const auto stage_work = static_cast<std::uint64_t>(parameters_.integer("stage_work"));
    // A lane's work is its finished stages' plus its current stage's, so a
    // lane of stages races as one planner would.
    auto run = [&](std::size_t lane) {
      std::uint64_t done = 0;
      const std::vector<std::size_t>& stages = lanes_[lane];
      for (std::size_t k = 0; k < stages.size(); ++k) {
        const std::size_t i = stages[k];
        const bool staged = k + 1 < stages.size();
        std::atomic<bool> outer_fired{false};  // the caller's condition, not the race, stopped the stage
        const Termination stop = Termination::watch(
            [&, lane, done, staged](const Progress& own) {
              Progress p = own;
              p.work += done;
              tell(lane, p.certifying ? p.work : kUnsolved);
              while (!p.certifying && p.work <= least_work.load() && another_certifies_below(lane, p.work)) {
                {
                  const std::lock_guard<std::mutex> lock(outer);
                  if (termination(p)) return outer_fired = true;  // the time limit holds while waiting
                }
                std::unique_lock<std::mutex> lock(verdict_mutex);
                verdict.wait_for(lock, std::chrono::milliseconds(2));
              }
              if (p.work > least_work.load()) return true;
              if (staged && !own.certifying && own.work > stage_work) return true;
              const std::lock_guard<std::mutex> lock(outer);
              if (!termination(p)) return false;
              return outer_fired = true;
            },
            "(" + termination.description() + " || another member solved with less work" +
                (staged ? " || the stage used up stage_work)" : ")"));
        const PlannerStatus status = members_[i]->solve(stop);
        const std::uint64_t work = done + search_work(members_[i]->result().stats);
        if (status == PlannerStatus::ExactSolution) {
          solved_work_[i] = work;
          lower_to(least_work, work);
          break;
        }
        // The next stage starts only where this one used up its work.
        if (outer_fired || work > least_work.load() || status == PlannerStatus::InvalidStart ||
            status == PlannerStatus::InvalidGoal)
          break;
        done = work;
      }
      tell(lane, kUnsolved);
    };
    std::vector<std::thread> threads;
    for (std::size_t i = 1; i < lanes_.size(); ++i) threads.emplace_back(run, i);
    run(0);
    for (auto& t : threads) t.join();
  }
  elapsed_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  publish(termination);
  return result_.status;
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
  note << members_[winner_]->name() << ": " << result_.message << " (race by work:";
  const std::vector<std::uint64_t> work = member_work();
  for (std::size_t lane = 0; lane < lanes_.size(); ++lane) {
    for (std::size_t k = 0; k < lanes_[lane].size(); ++k) {
      const std::size_t i = lanes_[lane][k];
      if (k > 0 && work[i] == 0) break;  // a stage never started
      const char* before = k > 0 ? " > " : lane > 0 ? ", " : " ";
      note << before << members_[i]->name() << " " << work[i] << (solved_work_[i] != kUnsolved ? " solved" : "");
    }
  }
  note << ")";
  result_.message = note.str();
}

}  // namespace rrrt::planning
