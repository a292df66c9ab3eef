#pragma once
// Exact leaf geometry: a soup triangle as the point set it really is.
//
// Internal to geometry/cgal/ (includes CGAL through cgal_types.h). CGAL's
// Triangle_3 and Segment_3 predicates require non-degenerate input, and only
// check it in debug builds. So each triangle is classified once, exactly, as
// a triangle, a segment (collinear corners, or two equal corners) or a point
// (three equal corners), and every pair is sent to the predicate for what
// the two sets really are. Nothing is dropped.
#include "geometry/cgal/cgal_types.h"

#include <array>
#include <cstdint>

namespace rrrt::geometry::cgal {

enum class ShapeKind : std::uint8_t { Triangle, Segment, Point };

/// The exact point set of one soup triangle. Triangle: p[0..2] (the corners
/// in mesh order, so orientation is kept); Segment: the two extreme points
/// p[0], p[1]; Point: p[0].
struct Shape {
  ShapeKind kind = ShapeKind::Point;
  std::array<Point, 3> p;
};

/// Classifies the triangle (a, b, c) exactly (CGAL::collinear and
/// collinear_are_ordered_along_line on the given coordinates).
Shape classify_triangle(const Point& a, const Point& b, const Point& c);

/// Whether the closed point sets of `s` and `t` intersect (touching counts),
/// decided by exact predicates on their coordinates.
bool shapes_intersect(const Shape& s, const Shape& t);

/// How a segment [p, q] meets one surface element, for ray-crossing
/// (winding number) containment tests.
enum class CrossingKind : std::uint8_t {
  None,        ///< no contact
  Proper,      ///< crosses the triangle's relative interior transversally
  Degenerate,  ///< touches an edge or vertex, lies in the plane, or meets a degenerate shape away from p: pick another
               ///< ray
  OnSurface,   ///< p itself lies on the shape
};

struct Crossing {
  CrossingKind kind = CrossingKind::None;
  int sign = 0;  ///< for Proper: +1 or -1, the side of the triangle's oriented plane that p is on
};

/// Classifies how [p, q] meets `s`, with exact predicates. Precondition:
/// p != q.
Crossing segment_crossing(const Point& p, const Point& q, const Shape& s);

}  // namespace rrrt::geometry::cgal
