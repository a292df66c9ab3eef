#include "planning/base/termination.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <sstream>

namespace rrrt::planning {

using Clock = std::chrono::steady_clock;

struct Termination::Node {
  enum class Op { Leaf, Or, And } op = Op::Leaf;
  StopReason kind = StopReason::None;
  std::function<bool(const Progress&)> test;
  bool timed = false;
  Clock::time_point deadline{};
  std::string text;
  std::shared_ptr<const Node> left, right;
};

std::string to_string(StopReason reason) {
  switch (reason) {
    case StopReason::None: return "none";
    case StopReason::Time: return "time limit";
    case StopReason::Iterations: return "iteration limit";
    case StopReason::TreeSize: return "tree size limit";
    case StopReason::Solution: return "solution found";
    case StopReason::Memory: return "memory limit";
    case StopReason::Custom: return "custom condition";
  }
  return "unknown";
}

namespace {

std::shared_ptr<Termination::Node> leaf(StopReason kind, std::string text, std::function<bool(const Progress&)> test) {
  auto n = std::make_shared<Termination::Node>();
  n->kind = kind;
  n->text = std::move(text);
  n->test = std::move(test);
  return n;
}

bool eval(const Termination::Node& n, const Progress& p) {
  switch (n.op) {
    case Termination::Node::Op::Leaf: return n.test(p);
    case Termination::Node::Op::Or: return eval(*n.left, p) || eval(*n.right, p);
    case Termination::Node::Op::And: return eval(*n.left, p) && eval(*n.right, p);
  }
  return false;
}

StopReason why(const Termination::Node& n, const Progress& p) {
  switch (n.op) {
    case Termination::Node::Op::Leaf: return n.test(p) ? n.kind : StopReason::None;
    case Termination::Node::Op::Or: {
      const StopReason l = why(*n.left, p);
      return l != StopReason::None ? l : why(*n.right, p);
    }
    case Termination::Node::Op::And: return eval(*n.left, p) ? why(*n.right, p) : StopReason::None;
  }
  return StopReason::None;
}

double left_seconds(const Termination::Node& n) {
  switch (n.op) {
    case Termination::Node::Op::Leaf:
      if (!n.timed) return std::numeric_limits<double>::infinity();
      return std::chrono::duration<double>(n.deadline - Clock::now()).count();
    case Termination::Node::Op::Or: return std::min(left_seconds(*n.left), left_seconds(*n.right));
    // Both must hold: the later deadline bounds the time to fire (if both are timed).
    case Termination::Node::Op::And: return std::max(left_seconds(*n.left), left_seconds(*n.right));
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace

Termination::Termination() : node_(leaf(StopReason::None, "never", [](const Progress&) { return false; })) {}

Termination Termination::time_limit(double seconds) {
  std::ostringstream s;
  s << "time " << seconds << " s";
  const auto duration =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(std::max(0.0, seconds)));
  const Clock::time_point deadline = Clock::now() + duration;
  auto n = leaf(StopReason::Time, s.str(), [deadline](const Progress&) { return Clock::now() >= deadline; });
  n->timed = true;
  n->deadline = deadline;
  return Termination(n);
}

Termination Termination::iterations(std::uint64_t count) {
  return Termination(leaf(StopReason::Iterations, "iterations " + std::to_string(count),
                          [count](const Progress& p) { return p.iterations >= count; }));
}

Termination Termination::tree_size(std::size_t count) {
  return Termination(leaf(StopReason::TreeSize, "tree size " + std::to_string(count),
                          [count](const Progress& p) { return p.tree_size >= count; }));
}

Termination Termination::solution_found() {
  return Termination(leaf(StopReason::Solution, "solution found", [](const Progress& p) { return p.solution_found; }));
}

Termination Termination::memory_limit(std::size_t bytes) {
  return Termination(leaf(StopReason::Memory, "memory " + std::to_string(bytes) + " bytes",
                          [bytes](const Progress& p) { return p.memory_bytes >= bytes; }));
}

Termination Termination::custom(std::function<bool()> fn, std::string description) {
  return Termination(
      leaf(StopReason::Custom, std::move(description), [fn = std::move(fn)](const Progress&) { return fn(); }));
}

Termination Termination::watch(std::function<bool(const Progress&)> fn, std::string description) {
  return Termination(leaf(StopReason::Custom, std::move(description), std::move(fn)));
}

bool Termination::operator()(const Progress& progress) const { return eval(*node_, progress); }

StopReason Termination::reason(const Progress& progress) const { return why(*node_, progress); }

double Termination::seconds_left() const { return left_seconds(*node_); }

std::string Termination::description() const { return node_->text; }

Termination operator||(const Termination& a, const Termination& b) {
  auto n = std::make_shared<Termination::Node>();
  n->op = Termination::Node::Op::Or;
  n->left = a.node_;
  n->right = b.node_;
  n->text = "(" + a.description() + " || " + b.description() + ")";
  return Termination(n);
}

Termination operator&&(const Termination& a, const Termination& b) {
  auto n = std::make_shared<Termination::Node>();
  n->op = Termination::Node::Op::And;
  n->left = a.node_;
  n->right = b.node_;
  n->text = "(" + a.description() + " && " + b.description() + ")";
  return Termination(n);
}

}  // namespace rrrt::planning
