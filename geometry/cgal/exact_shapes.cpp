#include "geometry/cgal/exact_shapes.h"

#include <CGAL/intersections.h>

#include <utility>

namespace rrrt::geometry::cgal {

Shape classify_triangle(const Point& a, const Point& b, const Point& c) {
  Shape s;
  s.p = {a, b, c};
  if (a == b && b == c) {
    s.kind = ShapeKind::Point;
    return s;
  }
  if (!CGAL::collinear(a, b, c)) {
    s.kind = ShapeKind::Triangle;
    return s;
  }
  s.kind = ShapeKind::Segment;
  // Keep the two extreme points: the third lies between them.
  if (a == b) {
    s.p = {a, c, c};
  } else if (a == c || b == c) {
    s.p = {a, b, b};
  } else if (CGAL::collinear_are_ordered_along_line(a, b, c)) {
    s.p = {a, c, c};
  } else if (CGAL::collinear_are_ordered_along_line(b, a, c)) {
    s.p = {b, c, c};
  } else {
    s.p = {a, b, b};
  }
  return s;
}

namespace {

Triangle triangle_of(const Shape& s) { return Triangle(s.p[0], s.p[1], s.p[2]); }
Segment segment_of(const Shape& s) { return Segment(s.p[0], s.p[1]); }

bool point_on_segment(const Point& x, const Shape& s) {
  return CGAL::collinear(s.p[0], s.p[1], x) && CGAL::collinear_are_ordered_along_line(s.p[0], x, s.p[1]);
}

}  // namespace

bool shapes_intersect(const Shape& s, const Shape& t) {
  // Order so that s.kind <= t.kind (Triangle < Segment < Point).
  if (static_cast<int>(s.kind) > static_cast<int>(t.kind)) return shapes_intersect(t, s);
  switch (s.kind) {
    case ShapeKind::Triangle:
      switch (t.kind) {
        case ShapeKind::Triangle: return CGAL::do_intersect(triangle_of(s), triangle_of(t));
        case ShapeKind::Segment: return CGAL::do_intersect(triangle_of(s), segment_of(t));
        case ShapeKind::Point: return CGAL::do_intersect(triangle_of(s), t.p[0]);
      }
      break;
    case ShapeKind::Segment:
      if (t.kind == ShapeKind::Segment) return CGAL::do_intersect(segment_of(s), segment_of(t));
      return point_on_segment(t.p[0], s);
    case ShapeKind::Point: return s.p[0] == t.p[0];
  }
  return true;  // unreachable; "intersecting" is the safe answer
}

Crossing segment_crossing(const Point& p, const Point& q, const Shape& s) {
  Crossing out;
  if (s.kind != ShapeKind::Triangle) {
    // A degenerate shape has no interior to cross; the ray meeting it at all
    // is a degenerate event (p on it is "on the surface").
    Shape ray;
    ray.kind = ShapeKind::Segment;
    ray.p = {p, q, q};
    Shape at_p;
    at_p.p = {p, p, p};
    if (shapes_intersect(at_p, s)) {
      out.kind = CrossingKind::OnSurface;
    } else if (shapes_intersect(ray, s)) {
      out.kind = CrossingKind::Degenerate;
    }
    return out;
  }
  const Point& a = s.p[0];
  const Point& b = s.p[1];
  const Point& c = s.p[2];
  const CGAL::Orientation sp = CGAL::orientation(a, b, c, p);
  const CGAL::Orientation sq = CGAL::orientation(a, b, c, q);
  if (sp == CGAL::COPLANAR) {
    if (CGAL::do_intersect(triangle_of(s), p)) {
      out.kind = CrossingKind::OnSurface;
    } else if (sq == CGAL::COPLANAR && CGAL::do_intersect(triangle_of(s), Segment(p, q))) {
      out.kind = CrossingKind::Degenerate;  // runs inside the plane through the triangle
    }
    return out;  // otherwise leaves the plane at p, outside the triangle
  }
  if (sq == sp) return out;
  if (sq == CGAL::COPLANAR) {
    // q on the plane: only an issue if it is on the triangle.
    if (CGAL::do_intersect(triangle_of(s), q)) out.kind = CrossingKind::Degenerate;
    return out;
  }
  // p and q strictly on opposite sides: the line crosses the plane once;
  // the signs of the three edge tetrahedra say where.
  const CGAL::Orientation o1 = CGAL::orientation(p, q, a, b);
  const CGAL::Orientation o2 = CGAL::orientation(p, q, b, c);
  const CGAL::Orientation o3 = CGAL::orientation(p, q, c, a);
  const bool has_pos = o1 == CGAL::POSITIVE || o2 == CGAL::POSITIVE || o3 == CGAL::POSITIVE;
  const bool has_neg = o1 == CGAL::NEGATIVE || o2 == CGAL::NEGATIVE || o3 == CGAL::NEGATIVE;
  if (has_pos && has_neg) return out;  // misses the triangle
  if (o1 == CGAL::COPLANAR || o2 == CGAL::COPLANAR || o3 == CGAL::COPLANAR) {
    out.kind = CrossingKind::Degenerate;  // through an edge or a vertex
    return out;
  }
  out.kind = CrossingKind::Proper;
  out.sign = sp == CGAL::POSITIVE ? 1 : -1;
  return out;
}

}  // namespace rrrt::geometry::cgal
