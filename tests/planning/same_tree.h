#pragma once
// Same seed, same tree: two results' trees vertex for vertex, bit for bit.
#include "planning/base/planner_result.h"

#include <gtest/gtest.h>

namespace rrrt::test {

inline void expect_same_tree(const planning::PlannerResult& ra, const planning::PlannerResult& rb) {
  ASSERT_EQ(ra.tree.size(), rb.tree.size());
  for (std::size_t i = 0; i < ra.tree.size(); ++i) {
    EXPECT_EQ(ra.tree[i].pose.translation, rb.tree[i].pose.translation) << i;
    EXPECT_EQ(ra.tree[i].pose.rotation.coeffs(), rb.tree[i].pose.rotation.coeffs()) << i;
    EXPECT_EQ(ra.tree[i].parent, rb.tree[i].parent);
  }
}

}  // namespace rrrt::test
