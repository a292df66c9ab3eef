#include "geometry/cgal/exact_collinear.h"

#include "geometry/cgal/cgal_types.h"

namespace rrrt::geometry::cgal {

bool exactly_collinear(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r) {
  return CGAL::collinear(Point(p.x(), p.y(), p.z()), Point(q.x(), q.y(), q.z()), Point(r.x(), r.y(), r.z()));
}

}  // namespace rrrt::geometry::cgal
