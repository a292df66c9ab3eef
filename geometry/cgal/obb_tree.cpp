#include "geometry/cgal/obb_tree.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rrrt::geometry::cgal {
namespace {

// Relative rounding bound for a fitted box: the projection a . (x - c) of a
// point costs a handful of roundings of quantities no larger than a few times
// the coordinate scale, so its error is below 20 eps * scale; 1e-12 * scale is
// ~450 times that, and costs nothing measurable in culling.
constexpr double kFitRelativeMargin = 1e-12;

// Half extents of `points` about `center` along the columns of `axes`.
Eigen::Vector3d measure(const std::vector<Eigen::Vector3d>& points, const Eigen::Matrix3d& axes,
                        const Eigen::Vector3d& center) {
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  for (const auto& p : points) h = h.cwiseMax((axes.transpose() * (p - center)).cwiseAbs());
  return h;
}

// Box with the given axes: center from the projected extremes, then half
// extents measured about that (double) center, so the stored box is what
// was measured.
Obb box_with_axes(const std::vector<Eigen::Vector3d>& points, const Eigen::Matrix3d& axes) {
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(inf), hi = Eigen::Vector3d::Constant(-inf);
  for (const auto& p : points) {
    const Eigen::Vector3d q = axes.transpose() * p;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  Obb box;
  box.axes = axes;
  box.center = axes * (0.5 * (lo + hi));
  box.half = measure(points, axes, box.center);
  return box;
}

double surface(const Eigen::Vector3d& h) { return h.x() * h.y() + h.y() * h.z() + h.z() * h.x(); }

}  // namespace

Obb fit_obb(const std::vector<Eigen::Vector3d>& points, double scale, double margin) {
  Obb best;
  if (points.empty()) return best;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector3d d = p - mean;
    cov += d * d.transpose();
  }
  best = box_with_axes(points, Eigen::Matrix3d::Identity());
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

void ObbTree::build(const std::vector<Corners>& triangles, int leaf_size, double margin,
                    const std::vector<std::int32_t>* ids) {
  nodes_.clear();
  order_.clear();
  scale_ = 0;
  if (triangles.empty()) return;
  leaf_size = std::max(1, leaf_size);
  for (const auto& t : triangles)
    for (const auto& p : t) scale_ = std::max(scale_, p.cwiseAbs().maxCoeff());

  const std::size_t n = triangles.size();
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0);
  std::vector<Eigen::Vector3d> centroid(n);
  for (std::size_t i = 0; i < n; ++i) centroid[i] = (triangles[i][0] + triangles[i][1] + triangles[i][2]) / 3.0;

  nodes_.reserve(2 * n);
  nodes_.emplace_back();
  // Explicit work list instead of recursion: deep trees on degenerate input
  // (thousands of identical triangles) must not overflow the stack.
  struct Task {
    std::int32_t node, begin, end;
  };
  std::vector<Task> tasks{{0, 0, static_cast<std::int32_t>(n)}};
  std::vector<Eigen::Vector3d> pts;
  while (!tasks.empty()) {
    const Task task = tasks.back();
    tasks.pop_back();
    pts.clear();
    for (std::int32_t s = task.begin; s < task.end; ++s)
      for (const auto& p : triangles[static_cast<std::size_t>(order_[static_cast<std::size_t>(s)])]) pts.push_back(p);
    ObbNode node;
    node.box = fit_obb(pts, scale_, margin);
    const std::int32_t count = task.end - task.begin;
    if (count <= leaf_size) {
      node.first = task.begin;
      node.count = count;
      nodes_[static_cast<std::size_t>(task.node)] = node;
      continue;
    }
    // Split along the longest box axis at the mean centroid.
    int axis = 0;
    node.box.half.maxCoeff(&axis);
    const Eigen::Vector3d dir = node.box.axes.col(axis);
    auto key = [&](std::int32_t prim) { return dir.dot(centroid[static_cast<std::size_t>(prim)]); };
    double mean = 0;
    for (std::int32_t s = task.begin; s < task.end; ++s) mean += key(order_[static_cast<std::size_t>(s)]);
    mean /= count;
    auto first = order_.begin() + task.begin, last = order_.begin() + task.end;
    auto mid = std::partition(first, last, [&](std::int32_t prim) { return key(prim) < mean; });
    if (mid == first || mid == last) {
      mid = first + count / 2;
      std::nth_element(first, mid, last, [&](std::int32_t a, std::int32_t b) { return key(a) < key(b); });
    }
    const auto split = static_cast<std::int32_t>(mid - order_.begin());
    node.child = static_cast<std::int32_t>(nodes_.size());
    nodes_[static_cast<std::size_t>(task.node)] = node;
    nodes_.emplace_back();
    nodes_.emplace_back();
    tasks.push_back({node.child, task.begin, split});
    tasks.push_back({node.child + 1, split, task.end});
  }
  if (ids)
    for (auto& prim : order_) prim = (*ids)[static_cast<std::size_t>(prim)];
}

}  // namespace rrrt::geometry::cgal
