#include "geometry/cgal/obb_tree.h"
#include "geometry/huge_pages.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <thread>

namespace rrrt::geometry::cgal {
namespace {

// Relative rounding bound for a fitted box: the projection a . (x - c) of a
// point costs a handful of roundings of quantities no larger than a few times
// the coordinate scale, so its error is below 20 eps * scale; 1e-12 * scale is
// ~450 times that, and costs nothing measurable in culling.
constexpr double kFitRelativeMargin = 1e-12;

// Below this many triangles the tree is built on one thread (a thread costs
// more than the work it would share).
constexpr std::size_t kParallelBuildMin = 1 << 14;

// The points of a list, visited in order.
struct PointList {
  const std::vector<Eigen::Vector3d>& points;
  template <class F>
  void each(F&& f) const {
    for (const auto& p : points) f(p);
  }
  std::size_t size() const { return points.size(); }
};

// The corners of the triangles in slots [begin, end) of a tree's order, in
// slot order then corner order: the points of one node, without copying them.
struct NodeCorners {
  const std::vector<ObbTree::Corners>& triangles;
  const std::int32_t* slots;
  std::int32_t count;
  template <class F>
  void each(F&& f) const {
    for (std::int32_t s = 0; s < count; ++s)
      for (const auto& p : triangles[static_cast<std::size_t>(slots[s])]) f(p);
  }
  std::size_t size() const { return 3 * static_cast<std::size_t>(count); }
};

// Box with the given axes, the low/high projections already measured: center
// from the projected extremes, then half extents measured about that (double)
// center, so the stored box is what was measured.
template <class Points>
Obb box_from_extremes(const Points& points, const Eigen::Matrix3d& axes, const Eigen::Vector3d& lo,
                      const Eigen::Vector3d& hi) {
  Obb box;
  box.axes = axes;
  box.center = axes * (0.5 * (lo + hi));
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  points.each([&](const Eigen::Vector3d& p) { h = h.cwiseMax((axes.transpose() * (p - box.center)).cwiseAbs()); });
  box.half = h;
  return box;
}

template <class Points>
Obb box_with_axes(const Points& points, const Eigen::Matrix3d& axes) {
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(inf), hi = Eigen::Vector3d::Constant(-inf);
  points.each([&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d q = axes.transpose() * p;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  });
  return box_from_extremes(points, axes, lo, hi);
}

double surface(const Eigen::Vector3d& h) { return h.x() * h.y() + h.y() * h.z() + h.z() * h.x(); }

// fit_obb over any point list. The mean and the coordinate box's extremes
// share one pass, the covariance and the coordinate box's extents another:
// every sum runs in point order, so the box is the one separate passes give.
template <class Points>
Obb fit_points(const Points& points, double scale, double margin) {
  Obb best;
  if (points.size() == 0) return best;
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(inf), hi = Eigen::Vector3d::Constant(-inf);
  points.each([&](const Eigen::Vector3d& p) {
    mean += p;
    const Eigen::Vector3d q = identity.transpose() * p;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  });
  mean /= static_cast<double>(points.size());
  best.axes = identity;
  best.center = identity * (0.5 * (lo + hi));
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  points.each([&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = p - mean;
    cov += d * d.transpose();
    h = h.cwiseMax((identity.transpose() * (p - best.center)).cwiseAbs());
  });
  best.half = h;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  if (eig.info() == Eigen::Success) {
    Eigen::Matrix3d axes = eig.eigenvectors();
    // Re-orthonormalize (cheap insurance) and make the frame right-handed.
    axes.col(0).normalize();
    axes.col(1) = (axes.col(1) - axes.col(0).dot(axes.col(1)) * axes.col(0)).normalized();
    axes.col(2) = axes.col(0).cross(axes.col(1)).normalized();
    if (axes.allFinite()) {
      Obb oriented = box_with_axes(points, axes);
      if (surface(oriented.half) < surface(best.half)) best = oriented;
    }
  }
  best.half.array() += kFitRelativeMargin * scale + margin;
  best.radius = best.half.norm();
  return best;
}

}  // namespace

Obb fit_obb(const std::vector<Eigen::Vector3d>& points, double scale, double margin) {
  return fit_points(PointList{points}, scale, margin);
}

void ObbTree::fit_node(const BuildInput& in, const Task& task, std::int32_t& split) {
  const std::int32_t count = task.end - task.begin;
  ObbNode node;
  node.box = fit_points(NodeCorners{*in.triangles, building_order_.data() + task.begin, count}, scale_, in.margin);
  split = -1;
  if (count <= in.leaf_size) {
    node.first = task.begin;
    node.count = count;
    building_[static_cast<std::size_t>(task.node)] = node;
    return;
  }
  // Split along the longest box axis at the mean centroid.
  int axis = 0;
  node.box.half.maxCoeff(&axis);
  const Eigen::Vector3d dir = node.box.axes.col(axis);
  const auto& centroid = *in.centroid;
  auto key = [&](std::int32_t prim) { return dir.dot(centroid[static_cast<std::size_t>(prim)]); };
  double mean = 0;
  for (std::int32_t s = task.begin; s < task.end; ++s) mean += key(building_order_[static_cast<std::size_t>(s)]);
  mean /= count;
  auto first = building_order_.begin() + task.begin, last = building_order_.begin() + task.end;
  auto mid = std::partition(first, last, [&](std::int32_t prim) { return key(prim) < mean; });
  if (mid == first || mid == last) {
    mid = first + count / 2;
    std::nth_element(first, mid, last, [&](std::int32_t a, std::int32_t b) { return key(a) < key(b); });
  }
  split = static_cast<std::int32_t>(mid - building_order_.begin());
  building_[static_cast<std::size_t>(task.node)] = node;
}

void ObbTree::build_subtree(const BuildInput& in, Task root, std::int32_t next_free) {
  // Explicit work list instead of recursion: deep trees on degenerate input
  // (thousands of identical triangles) must not overflow the stack.
  std::vector<Task> tasks{root};
  while (!tasks.empty()) {
    const Task task = tasks.back();
    tasks.pop_back();
    std::int32_t split = -1;
    fit_node(in, task, split);
    if (split < 0) continue;
    const std::int32_t child = next_free;
    next_free += 2;
    building_[static_cast<std::size_t>(task.node)].child = child;
    tasks.push_back({child, task.begin, split});
    tasks.push_back({child + 1, split, task.end});
  }
}

void ObbTree::build(const std::vector<Corners>& triangles, int leaf_size, double margin,
                    const std::vector<std::int32_t>* ids) {
  std::vector<std::int32_t> all(triangles.size());
  std::iota(all.begin(), all.end(), 0);
  build_over(triangles, std::move(all), leaf_size, margin, ids);
}

void ObbTree::build_subset(const std::vector<Corners>& triangles, std::vector<std::int32_t> subset, int leaf_size,
                           double margin) {
  build_over(triangles, std::move(subset), leaf_size, margin, nullptr);
}

void ObbTree::build_over(const std::vector<Corners>& triangles, std::vector<std::int32_t> slots, int leaf_size,
                         double margin, const std::vector<std::int32_t>* ids) {
  nodes_ = {};
  order_ = {};
  scale_ = 0;
  if (slots.empty()) return;
  leaf_size = std::max(1, leaf_size);
  for (std::int32_t f : slots)
    for (const auto& p : triangles[static_cast<std::size_t>(f)]) scale_ = std::max(scale_, p.cwiseAbs().maxCoeff());

  const std::size_t n = slots.size();
  building_order_ = std::move(slots);
  std::vector<Eigen::Vector3d> centroid;
  reserve_huge(centroid, triangles.size());
  centroid.resize(triangles.size());
  for (std::int32_t f : building_order_) {
    const auto& t = triangles[static_cast<std::size_t>(f)];
    centroid[static_cast<std::size_t>(f)] = (t[0] + t[1] + t[2]) / 3.0;
  }
  const BuildInput in{&triangles, &centroid, leaf_size, margin};

  // A binary tree with at least one triangle per leaf has at most 2n - 1 nodes.
  reserve_huge(building_, 2 * n - 1);
  building_.resize(2 * n - 1);
  const Task root{0, 0, static_cast<std::int32_t>(n)};
  std::int32_t split = -1;
  fit_node(in, root, split);
  if (split >= 0) {
    // The two halves are built side by side, each in its own part of the
    // node array (a subtree over m triangles needs at most 2m - 2 nodes
    // below its root), then numbered as one thread would have numbered them.
    building_[0].child = 1;
    const Task left{1, 0, split}, right{2, split, root.end};
    const std::int32_t right_free = 3 + 2 * split - 2;
    if (n >= kParallelBuildMin && std::thread::hardware_concurrency() > 1) {
      std::thread other([&] { build_subtree(in, right, right_free); });
      build_subtree(in, left, 3);
      other.join();
    } else {
      build_subtree(in, left, 3);
      build_subtree(in, right, right_free);
    }
  }
  number_in_build_order();
  if (ids)
    for (auto& prim : building_order_) prim = (*ids)[static_cast<std::size_t>(prim)];
  nodes_ = SharedArray<ObbNode>(std::move(building_));
  order_ = SharedArray<std::int32_t>(std::move(building_order_));
  building_ = {};
  building_order_ = {};
}

void ObbTree::number_in_build_order() {
  // One thread processes nodes last in, first out (the right child first)
  // and numbers a node's children when it processes the node.
  std::vector<std::int32_t> index(building_.size(), -1);
  std::vector<std::int32_t> stack{0};
  index[0] = 0;
  std::int32_t next = 1;
  while (!stack.empty()) {
    const std::int32_t old = stack.back();
    stack.pop_back();
    const std::int32_t child = building_[static_cast<std::size_t>(old)].child;
    if (child < 0) continue;
    index[static_cast<std::size_t>(child)] = next;
    index[static_cast<std::size_t>(child) + 1] = next + 1;
    next += 2;
    stack.push_back(child);
    stack.push_back(child + 1);
  }
  // Move every node to its number in place (each swap puts one node where
  // it belongs; slots a subtree did not need end up past the last number).
  for (std::size_t old = 0; old < building_.size(); ++old) {
    auto& child = building_[old].child;
    if (index[old] >= 0 && child >= 0) child = index[static_cast<std::size_t>(child)];
  }
  for (std::size_t i = 0; i < building_.size(); ++i) {
    while (index[i] >= 0 && static_cast<std::size_t>(index[i]) != i) {
      const auto j = static_cast<std::size_t>(index[i]);
      std::swap(building_[i], building_[j]);
      std::swap(index[i], index[j]);
    }
  }
  building_.resize(static_cast<std::size_t>(next));
  building_.shrink_to_fit();
}

}  // namespace rrrt::geometry::cgal
