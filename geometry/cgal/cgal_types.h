#pragma once
// The one place CGAL's kernel and tree types are named. Only
// geometry/cgal/*.cpp include this header; it also absorbs renames between
// CGAL versions (CGAL 6 renamed AABB_traits to AABB_traits_3).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace rrrt::geometry::cgal {

/// Filtered exact predicates on double coordinates, inexact constructions.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Segment = Kernel::Segment_3;
using Triangle = Kernel::Triangle_3;

}  // namespace rrrt::geometry::cgal
