// The convex hull behind the DISP metric: the one CGAL translation unit for it.
#include "geometry/convex_hull.h"

#include "geometry/cgal/cgal_types.h"
#include "geometry/input_error.h"

#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>

namespace rrrt::geometry {

namespace {

bool lexicographic_less(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  if (a.x() != b.x()) return a.x() < b.x();
  if (a.y() != b.y()) return a.y() < b.y();
  return a.z() < b.z();
}

cgal::Point to_cgal(const Eigen::Vector3d& p) { return cgal::Point(p.x(), p.y(), p.z()); }

}  // namespace

std::vector<Eigen::Vector3d> convex_hull_vertices(const std::vector<Eigen::Vector3d>& points) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite())
      throw InputError("convex hull: point " + std::to_string(i) + " has a non-finite coordinate");

  // Sorted and de-duplicated: the answer no longer depends on input order,
  // and the first point is the lexicographic minimum, an extreme point.
  std::vector<Eigen::Vector3d> unique = points;
  std::sort(unique.begin(), unique.end(), lexicographic_less);
  unique.erase(std::unique(unique.begin(), unique.end(),
                           [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a == b; }),
               unique.end());
  if (unique.size() <= 2) return unique;

  std::vector<cgal::Point> cp;
  cp.reserve(unique.size());
  for (const auto& p : unique) cp.push_back(to_cgal(p));

  // Collinear (exact predicate against the first point and one other): the
  // lexicographic order is the order along the line, so its ends are the
  // first and the last point.
  bool collinear = true;
  for (std::size_t i = 2; i < cp.size() && collinear; ++i) collinear = CGAL::collinear(cp[0], cp[1], cp[i]);
  if (collinear) return {unique.front(), unique.back()};

  // General and coplanar cases: CGAL's extreme points (coplanar input goes
  // through its 2-D hull, which reports extreme points only).
  std::vector<cgal::Point> extreme;
  CGAL::extreme_points_3(cp, std::back_inserter(extreme));

  std::vector<Eigen::Vector3d> out;
  out.reserve(extreme.size());
  // The points come back as copies of input points: convert and sort.
  for (const auto& p : extreme) out.emplace_back(p.x(), p.y(), p.z());
  std::sort(out.begin(), out.end(), lexicographic_less);
  out.erase(
      std::unique(out.begin(), out.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a == b; }),
      out.end());
  return out;
}

}  // namespace rrrt::geometry
