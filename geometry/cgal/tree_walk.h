#pragma once
// Tree traversals shared by every exact query: the two-tree walk (robot tree
// against obstacle tree) and a single-tree walk along a segment.
//
// Internal to geometry/cgal/. The walks know only the tree structure; a
// traits object per query kind decides (CGAL's traversal-traits idea):
//
//   struct Traits {
//     // Bounding-volume test for a (robot node, obstacle node) pair: false
//     // prunes the pair. Must be conservative for the query's purpose.
//     bool overlap(std::int32_t robot_node, std::int32_t obstacle_node);
//     // A (robot triangle, obstacle triangle) pair at two leaves; return
//     // true to stop the whole walk (first hit found, enough pairs, ...).
//     bool leaf(std::int32_t robot_triangle, std::int32_t obstacle_triangle);
//     // Optional, for best-first style queries (distance balls): when
//     // kOrdered is true, of the two child pairs made by a split, the one with
//     // the smaller priority is visited first, and the priority computed then
//     // is kept with the pair: when it is popped, visit(r, o, priority)
//     // decides in place of overlap() (no second box computation).
//     static constexpr bool kOrdered = false;
//     double priority(std::int32_t robot_node, std::int32_t obstacle_node);
//     bool visit(std::int32_t robot_node, std::int32_t obstacle_node, double priority);
//   };
//
// Collision uses first-hit traits; a distance query would use traits whose
// overlap() compares a box-distance lower bound with the current best
// (shrinking ball) and kOrdered = true; a contact query, traits that collect
// every leaf pair within eps.
#include "geometry/cgal/obb_overlap.h"
#include "geometry/cgal/obb_tree.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

namespace rrrt::geometry::cgal {

namespace detail {

inline thread_local std::uint64_t walk_tests = 0;

/// Adds a walk's count of tests to this thread's total when the walk ends.
struct TestTally {
  std::uint64_t count = 0;
  ~TestTally() { walk_tests += count; }
};

/// A stack with inline storage for the usual depths, spilling to the heap
/// only for degenerate (very deep) trees: no allocation per query.
template <class T, std::size_t N = 128>
class SmallStack {
 public:
  void push(const T& v) {
    if (size_ < N) {
      inline_[size_++] = v;
    } else {
      spill_.push_back(v);
      ++size_;
    }
  }
  T pop() {
    --size_;
    if (size_ >= N) {
      T v = spill_.back();
      spill_.pop_back();
      return v;
    }
    return inline_[size_];
  }
  bool empty() const { return size_ == 0; }

 private:
  std::array<T, N> inline_{};
  std::vector<T> spill_;
  std::size_t size_ = 0;
};

template <class T, class = void>
struct IsOrdered : std::false_type {};
template <class T>
struct IsOrdered<T, std::void_t<decltype(T::kOrdered)>> : std::integral_constant<bool, T::kOrdered> {};

}  // namespace detail

/// Node pairs and primitive pairs tested by this thread's walks so far. A
/// query's difference of two readings is its effort, the same on any
/// machine (CollisionResult::tests and the like).
inline std::uint64_t walk_tests() { return detail::walk_tests; }

/// Depth-first simultaneous descent of `robot` and `obstacles`. At each
/// overlapping pair the larger node (by circumscribed radius) is split, as
/// FCL and RAPID do; leaf pairs go to traits.leaf for every primitive pair.
/// `start` (optional): a cut of the two trees to begin from instead of the
/// roots (every primitive pair under exactly one of its pairs), such as the
/// pairs where an earlier walk stopped. `unvisited` (optional): where a leaf
/// stops the walk, the pairs it had not visited yet are appended (with the
/// pairs visited so far they make a cut).
template <class Traits>
void two_tree_walk(const ObbTree& robot, const ObbTree& obstacles, Traits& traits,
                   const std::vector<std::pair<std::int32_t, std::int32_t>>* start = nullptr,
                   std::vector<std::pair<std::int32_t, std::int32_t>>* unvisited = nullptr) {
  if (robot.empty() || obstacles.empty()) return;
  constexpr bool kOrdered = detail::IsOrdered<Traits>::value;
  struct Pair {
    std::int32_t r, o;
    double priority;
  };
  detail::SmallStack<Pair> stack;
  auto seed = [&](std::int32_t r, std::int32_t o) {
    Pair p{r, o, 0.0};
    if constexpr (kOrdered) p.priority = traits.priority(r, o);
    stack.push(p);
  };
  if (start != nullptr && !start->empty()) {
    for (auto it = start->rbegin(); it != start->rend(); ++it) seed(it->first, it->second);
  } else {
    seed(0, 0);
  }
  detail::TestTally tally;
  while (!stack.empty()) {
    const Pair p = stack.pop();
    ++tally.count;
    if constexpr (kOrdered) {
      if (!traits.visit(p.r, p.o, p.priority)) continue;
    } else {
      if (!traits.overlap(p.r, p.o)) continue;
    }
    const ObbNode& rn = robot.node(p.r);
    const ObbNode& on = obstacles.node(p.o);
    if (rn.leaf() && on.leaf()) {
      tally.count += static_cast<std::uint64_t>(rn.count) * static_cast<std::uint64_t>(on.count);
      for (std::int32_t i = rn.first; i < rn.first + rn.count; ++i)
        for (std::int32_t j = on.first; j < on.first + on.count; ++j)
          if (traits.leaf(robot.primitive(i), obstacles.primitive(j))) {
            if (unvisited != nullptr)
              while (!stack.empty()) {
                const Pair rest = stack.pop();
                unvisited->emplace_back(rest.r, rest.o);
              }
            return;
          }
      continue;
    }
    const bool split_robot = on.leaf() || (!rn.leaf() && rn.box.radius >= on.box.radius);
    Pair first = split_robot ? Pair{rn.child, p.o, 0.0} : Pair{p.r, on.child, 0.0};
    Pair second = split_robot ? Pair{rn.child + 1, p.o, 0.0} : Pair{p.r, on.child + 1, 0.0};
    if constexpr (kOrdered) {
      first.priority = traits.priority(first.r, first.o);
      second.priority = traits.priority(second.r, second.o);
      if (second.priority < first.priority) std::swap(first, second);
    }
    stack.push(second);
    stack.push(first);  // popped next
  }
}

/// Depth-first walk of one tree along the segment [p, q] (world frame).
/// `box_of(node)` gives the node's world-frame box (posed for the robot);
/// nodes whose box is certainly disjoint from the segment (with `margin`)
/// are pruned; `leaf(primitive)` returns true to stop the walk.
template <class BoxOf, class Leaf>
void segment_walk(const ObbTree& tree, const Eigen::Vector3d& p, const Eigen::Vector3d& q, double margin,
                  BoxOf&& box_of, Leaf&& leaf) {
  if (tree.empty()) return;
  detail::SmallStack<std::int32_t> stack;
  stack.push(0);
  detail::TestTally tally;
  while (!stack.empty()) {
    const std::int32_t n = stack.pop();
    ++tally.count;
    if (segment_obb_disjoint(p, q, box_of(n), margin)) continue;
    const ObbNode& node = tree.node(n);
    if (node.leaf()) {
      tally.count += static_cast<std::uint64_t>(node.count);
      for (std::int32_t i = node.first; i < node.first + node.count; ++i)
        if (leaf(tree.primitive(i))) return;
      continue;
    }
    stack.push(node.child + 1);
    stack.push(node.child);
  }
}

}  // namespace rrrt::geometry::cgal
