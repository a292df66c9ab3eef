#include "planning/certification/certification_order.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace rrrt::planning {
namespace {

// The tree the order reads (parents and pruned flags), grown with it.
struct Grown {
  std::vector<TreeVertex> vertices;
  CertificationOrder order;
  std::size_t add(std::int64_t parent, double length) {
    TreeVertex v;
    v.parent = parent;
    vertices.push_back(v);
    order.added(parent, length);
    return vertices.size() - 1;
  }
  std::vector<std::size_t> drain() {
    std::vector<std::size_t> out;
    while (auto v = order.next(vertices)) out.push_back(*v);
    return out;
  }
};

TEST(CertificationOrder, DeepestChainRootFirstThenOldest) {
  Grown g;
  g.add(-1, 0);   // 0: the root has no edge
  g.add(0, 1);    // 1, depth 1
  g.add(1, 1);    // 2, depth 2
  g.add(0, 0.5);  // 3, depth 0.5
  g.add(2, 1);    // 4, depth 3: the deepest
  EXPECT_EQ(g.drain(), (std::vector<std::size_t>{1, 2, 4, 3}));
  // A new deepest vertex below handed edges: only its own edge is left.
  g.add(3, 10);   // 5, depth 10.5
  g.add(1, 0.1);  // 6
  EXPECT_EQ(g.drain(), (std::vector<std::size_t>{5, 6}));
}

TEST(CertificationOrder, FollowsTheDeepestChainAsItGrows) {
  Grown g;
  g.add(-1, 0);
  g.add(0, 1);  // 1
  g.add(1, 1);  // 2
  EXPECT_EQ(*g.order.next(g.vertices), 1u);
  g.add(0, 0.1);  // 3: shallow, waits
  g.add(2, 1);    // 4: extends the deepest chain
  EXPECT_EQ(g.drain(), (std::vector<std::size_t>{2, 4, 3}));
}

TEST(CertificationOrder, SkipsPrunedVertices) {
  Grown g;
  g.add(-1, 0);
  g.add(0, 1);    // 1
  g.add(1, 1);    // 2, the deepest
  g.add(0, 0.5);  // 3
  g.vertices[2].pruned = true;
  EXPECT_EQ(g.drain(), (std::vector<std::size_t>{1, 3}));
}

TEST(CertificationOrder, HandsEveryEdgeOverOnceInAnyInterleaving) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    Grown g;
    g.add(-1, 0);
    std::vector<int> seen(1, 0);
    for (int step = 0; step < 400; ++step) {
      if (rng() % 3 != 0) {
        const auto parent = static_cast<std::int64_t>(rng() % g.vertices.size());
        g.add(parent, std::uniform_real_distribution<double>(0, 1)(rng));
        seen.push_back(0);
      } else if (auto v = g.order.next(g.vertices)) {
        ++seen[*v];
      }
    }
    for (std::size_t v : g.drain()) ++seen[v];
    EXPECT_EQ(seen[0], 0);
    for (std::size_t v = 1; v < seen.size(); ++v) EXPECT_EQ(seen[v], 1) << "vertex " << v;
  }
}

}  // namespace
}  // namespace rrrt::planning
