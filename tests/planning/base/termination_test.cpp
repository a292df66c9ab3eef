#include "planning/base/termination.h"
#include "planning/base/parameter_set.h"

#include "geometry/input_error.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

namespace {

using namespace rrrt::planning;

TEST(Termination, NeverFiresByDefault) {
  const Termination t;
  Progress p;
  p.iterations = 1000000;
  p.solution_found = true;
  EXPECT_FALSE(t(p));
  EXPECT_EQ(t.reason(p), StopReason::None);
  EXPECT_TRUE(std::isinf(t.seconds_left()));
}

TEST(Termination, IterationsTreeSizeSolutionMemory) {
  Progress p;
  EXPECT_FALSE(Termination::iterations(10)(p));
  p.iterations = 10;
  EXPECT_TRUE(Termination::iterations(10)(p));
  EXPECT_EQ(Termination::iterations(10).reason(p), StopReason::Iterations);
  p.tree_size = 5;
  EXPECT_TRUE(Termination::tree_size(5)(p));
  EXPECT_FALSE(Termination::solution_found()(p));
  p.solution_found = true;
  EXPECT_EQ(Termination::solution_found().reason(p), StopReason::Solution);
  p.memory_bytes = 1 << 20;
  EXPECT_TRUE(Termination::memory_limit(1 << 20)(p));
  EXPECT_FALSE(Termination::memory_limit((1 << 20) + 1)(p));
}

TEST(Termination, TimeLimitFiresAfterItsDuration) {
  const Termination t = Termination::time_limit(0.05);
  EXPECT_FALSE(t(Progress{}));
  EXPECT_GT(t.seconds_left(), 0.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(80));
  EXPECT_TRUE(t(Progress{}));
  EXPECT_EQ(t.reason(Progress{}), StopReason::Time);
  EXPECT_LE(t.seconds_left(), 0.0);
  EXPECT_TRUE(Termination::time_limit(0)(Progress{}));
}

TEST(Termination, CombinesWithOrAndAnd) {
  const Termination either = Termination::iterations(3) || Termination::solution_found();
  const Termination both = Termination::iterations(3) && Termination::solution_found();
  Progress p;
  p.iterations = 3;
  EXPECT_TRUE(either(p));
  EXPECT_FALSE(both(p));
  EXPECT_EQ(either.reason(p), StopReason::Iterations);
  p.solution_found = true;
  EXPECT_TRUE(both(p));
  EXPECT_EQ(both.reason(p), StopReason::Solution);
  p.iterations = 0;
  EXPECT_EQ(either.reason(p), StopReason::Solution);
  EXPECT_EQ(either.description(), "(iterations 3 || solution found)");
  const Termination timed = Termination::time_limit(100) || Termination::time_limit(1);
  EXPECT_LE(timed.seconds_left(), 1.0);
}

TEST(Termination, CustomCondition) {
  std::atomic<bool> flag{false};
  const Termination t = Termination::custom([&] { return flag.load(); }, "interrupt");
  EXPECT_FALSE(t(Progress{}));
  flag = true;
  EXPECT_TRUE(t(Progress{}));
  EXPECT_EQ(t.reason(Progress{}), StopReason::Custom);
}

TEST(ParameterSet, DeclareSetSnapshot) {
  ParameterSet p;
  p.declare_real("goal_bias", "probability", "goal chance", 0.05, 0, 1);
  p.declare_real("range", "DISP", "step", std::numeric_limits<double>::infinity(), 0,
                 std::numeric_limits<double>::infinity());
  p.declare_auto_real("resolution", "DISP", "check step", "1% of extent", 0, 1e300);
  p.declare_integer("max_iterations", "", "retraction iterations", 5, 1, 1000);
  p.declare_bool("certify", "certify paths", true);
  p.declare_choice("nn", "structure", "kdtree", {"kdtree", "brute"});
  EXPECT_EQ(p.real("goal_bias"), 0.05);
  EXPECT_TRUE(std::isinf(p.real("range")));
  EXPECT_EQ(p.text("range"), "inf");
  EXPECT_TRUE(p.is_auto("resolution"));
  EXPECT_THROW(p.real("resolution"), std::logic_error);
  p.resolve_auto("resolution", 8.3);
  EXPECT_EQ(p.real("resolution"), 8.3);
  p.set("goal_bias", "0.1");
  p.set("max_iterations", "7");
  p.set("certify", "false");
  p.set("nn", "brute");
  p.set("range", "inf");
  EXPECT_EQ(p.real("goal_bias"), 0.1);
  EXPECT_EQ(p.integer("max_iterations"), 7);
  EXPECT_FALSE(p.flag("certify"));
  EXPECT_EQ(p.choice("nn"), "brute");
  const auto snap = p.snapshot();
  ASSERT_EQ(snap.size(), 6u);
  EXPECT_EQ(snap[2].name, "resolution");
  EXPECT_EQ(snap[2].value, "8.3");
  EXPECT_EQ(snap[2].note, "auto: 1% of extent");
  EXPECT_EQ(p.summary(), "goal_bias=0.1 range=inf resolution=8.3 max_iterations=7 certify=false nn=brute");
  p.set("resolution", "2.5");
  EXPECT_FALSE(p.is_auto("resolution"));
  EXPECT_EQ(p.real("resolution"), 2.5);
}

// allow_auto: an integer a wrapping planner leaves to each member reads
// "auto" until set, and refuses to give a number while it is.
TEST(ParameterSet, AnIntegerAllowedAutoDefaultsToAuto) {
  ParameterSet p;
  p.declare_integer("iterations", "", "retraction iterations", 5, 1, 1000);
  p.declare_integer("n", "", "count", 5, 1, 10);
  p.allow_auto("iterations", "each member's own");
  EXPECT_TRUE(p.is_auto("iterations"));
  EXPECT_TRUE(p.is_default("iterations"));
  EXPECT_EQ(p.text("iterations"), "auto");
  EXPECT_EQ(p.specs()[0].default_text, "auto");
  EXPECT_THROW(p.integer("iterations"), std::logic_error);
  EXPECT_EQ(p.snapshot()[0].note, "auto: each member's own");
  p.set("iterations", "7");
  EXPECT_FALSE(p.is_auto("iterations"));
  EXPECT_FALSE(p.is_default("iterations"));
  EXPECT_EQ(p.integer("iterations"), 7);
  EXPECT_THROW(p.set("iterations", "0"), rrrt::InputError);
  p.set("iterations", "auto");
  EXPECT_TRUE(p.is_default("iterations"));
  EXPECT_THROW(p.set("n", "auto"), rrrt::InputError);
  EXPECT_EQ(p.integer("n"), 5);
  p.declare_bool("flag", "a flag", true);
  EXPECT_THROW(p.allow_auto("flag", "no"), std::logic_error);
}

TEST(ParameterSet, BadValuesNameTheParameter) {
  ParameterSet p;
  p.declare_real("goal_bias", "probability", "goal chance", 0.05, 0, 1);
  p.declare_integer("n", "", "count", 5, 1, 10);
  p.declare_choice("nn", "structure", "kdtree", {"kdtree", "brute"});
  auto expect_error = [&](const std::string& name, const std::string& value, const std::string& needle) {
    try {
      p.set(name, value);
      FAIL() << name << "=" << value;
    } catch (const rrrt::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error("goal_bias", "2", "goal_bias");
  expect_error("goal_bias", "abc", "not a finite number");
  expect_error("goal_bias", "nan", "not a finite number");
  expect_error("goal_bias", "auto", "auto");
  expect_error("n", "2.5", "not an integer");
  expect_error("n", "11", "out of range");
  expect_error("nn", "octree", "kdtree, brute");
  expect_error("range", "1", "unknown parameter 'range'");
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(1e-7), "1e-07");
}

}  // namespace
