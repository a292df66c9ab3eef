#include "datasets/degenerate_suite.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

namespace rrrt::datasets {
namespace {

using geometry::Pose;
using geometry::Scene;
using geometry::TriangleMesh;
using V = Eigen::Vector3d;

TriangleMesh make_mesh(std::string name, std::vector<V> vertices, std::vector<TriangleMesh::Triangle> triangles) {
  TriangleMesh m;
  m.name = std::move(name);
  m.vertices = std::move(vertices);
  m.triangles = std::move(triangles);
  return m;
}

TriangleMesh triangle(const V& a, const V& b, const V& c) { return make_mesh("triangle", {a, b, c}, {{0, 1, 2}}); }

/// The square [x0, x1] x [y0, y1] in the plane z, as two triangles.
TriangleMesh square(double z, double x0, double x1, double y0, double y1) {
  return make_mesh("square", {V(x0, y0, z), V(x1, y0, z), V(x1, y1, z), V(x0, y1, z)}, {{0, 1, 2}, {0, 2, 3}});
}

/// A closed, outward-oriented axis-aligned box (12 triangles).
TriangleMesh box(const V& lo, const V& hi) {
  std::vector<V> v;
  for (int i = 0; i < 8; ++i)
    v.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  return make_mesh("box", v,
                   {{0, 2, 1},
                    {1, 2, 3},  // z = lo
                    {4, 5, 6},
                    {5, 7, 6},  // z = hi
                    {0, 1, 4},
                    {1, 5, 4},  // y = lo
                    {2, 6, 3},
                    {3, 6, 7},  // y = hi
                    {0, 4, 2},
                    {2, 4, 6},  // x = lo
                    {1, 3, 5},
                    {3, 7, 5}});  // x = hi
}

/// A tetrahedron with its apex at `apex` and its base 0.5 above it.
TriangleMesh tet_apex_down(const V& apex) {
  return make_mesh("tet", {apex, apex + V(-0.3, -0.3, 0.5), apex + V(0.3, -0.3, 0.5), apex + V(0, 0.4, 0.5)},
                   {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
}

TriangleMesh shifted(TriangleMesh m, const V& offset) {
  for (auto& v : m.vertices) v += offset;
  return m;
}

TriangleMesh flip_alternate(TriangleMesh m) {
  for (std::size_t i = 0; i < m.triangles.size(); i += 2) std::swap(m.triangles[i][1], m.triangles[i][2]);
  m.name += "_flipped";
  return m;
}

/// Every face twice, the copy flipped, and once more unflipped.
TriangleMesh triplicate(TriangleMesh m) {
  const auto original = m.triangles;
  for (auto t : original) {
    m.triangles.push_back(t);
    std::swap(t[1], t[2]);
    m.triangles.push_back(t);
  }
  m.name += "_duplicated";
  return m;
}

struct Builder {
  std::vector<DegenerateCase> cases;

  void add(std::string category, std::string name, std::string what, TriangleMesh robot,
           std::vector<TriangleMesh> obstacles, Pose pose, bool collides,
           std::optional<double> squared_distance = std::nullopt) {
    DegenerateCase c;
    c.name = std::move(name);
    c.category = std::move(category);
    c.what = std::move(what);
    c.scene.robot = std::move(robot);
    c.scene.obstacles = std::move(obstacles);
    c.pose = pose;
    c.designed_collision = collides;
    c.designed_squared_distance = squared_distance;
    cases.push_back(std::move(c));
  }
  void add(std::string category, std::string name, std::string what, TriangleMesh robot,
           std::vector<TriangleMesh> obstacles, bool collides, std::optional<double> squared_distance = std::nullopt) {
    add(std::move(category), std::move(name), std::move(what), std::move(robot), std::move(obstacles), Pose(), collides,
        squared_distance);
  }
};

// The gap of most near-contact cases.
constexpr double kGap = 1e-9;

// The obstacle face most cases touch: the square [-1, 1]^2 in z = 0.
TriangleMesh plane() { return square(0, -1, 1, -1, 1); }

// Zero-area triangles (a point, a collinear triple), in the robot and in the
// obstacle.
void add_zero_area_cases(Builder& b) {
  b.add("zero-area", "point_triangle_on_face", "robot triangle with three equal corners lying on a face",
        triangle(V(0.25, 0.25, 0), V(0.25, 0.25, 0), V(0.25, 0.25, 0)), {plane()}, true);
  b.add("zero-area", "point_triangle_above_face_1e-9", "three equal corners 1e-9 above a face",
        triangle(V(0.25, 0.25, kGap), V(0.25, 0.25, kGap), V(0.25, 0.25, kGap)), {plane()}, false, kGap * kGap);
  b.add("zero-area", "collinear_triangle_through_face", "collinear corners: a segment piercing a face",
        triangle(V(0.2, 0.1, -1), V(0.2, 0.1, 1), V(0.2, 0.1, 0.5)), {plane()}, true);
  b.add("zero-area", "collinear_triangle_in_face_plane", "collinear corners lying in the face's plane",
        triangle(V(-0.5, 0, 0), V(0.5, 0, 0), V(0.125, 0, 0)), {plane()}, true);
  b.add("zero-area", "collinear_triangle_parallel_1e-9", "collinear corners parallel to a face, 1e-9 above",
        triangle(V(-0.5, 0, kGap), V(0.5, 0, kGap), V(0.125, 0, kGap)), {plane()}, false, kGap * kGap);
  b.add("zero-area", "obstacle_segment_triangle_touched",
        "the obstacle is one collinear triangle (a wire) the robot face touches",
        triangle(V(0.5, -1, -1), V(0.5, 1, -1), V(0.5, 0, 1)), {triangle(V(0, 0, 0), V(1, 0, 0), V(0.75, 0, 0))}, true);
  b.add("zero-area", "obstacle_point_triangle_on_face", "the obstacle is one point-triangle on the robot's face",
        triangle(V(-1, -1, 0), V(1, -1, 0), V(0, 1, 0)), {triangle(V(0, 0, 0), V(0, 0, 0), V(0, 0, 0))}, true);
}

// Needles and slivers.
void add_needle_cases(Builder& b) {
  b.add("needle", "needle_piercing_face", "a needle (two corners 1e-13 apart) piercing a face",
        triangle(V(0.3, 0.2, -1), V(0.3 + 1e-13, 0.2, -1), V(0.3, 0.2, 1)), {plane()}, true);
  const TriangleMesh half = square(0, 0, 1, -1, 1);
  b.add("needle", "needle_beside_edge_1e-9", "a needle passing 1e-9 beside a face's edge",
        triangle(V(-kGap, 0, -1), V(-kGap - 1e-13, 0, -1), V(-kGap, 0, 1)), {half}, false, kGap * kGap);
  b.add("needle", "sliver_corner_on_face",
        "a sliver (middle corner 1e-14 off the line of the other two) touching a face with one corner",
        triangle(V(0.2, 0.2, 0), V(0.2, 0.2, 2), V(0.2 + 1e-14, 0.2, 1)), {plane()}, true);
  b.add("needle", "sliver_corner_above_face_1e-9", "the same sliver 1e-9 above the face",
        triangle(V(0.2, 0.2, kGap), V(0.2, 0.2, 2), V(0.2 + 1e-14, 0.2, 1)), {plane()}, false, kGap * kGap);
}

// Duplicated faces.
void add_duplicate_cases(Builder& b) {
  b.add("duplicate", "duplicated_faces_touching", "obstacle faces tripled (one copy flipped), robot vertex on them",
        tet_apex_down(V(0.25, 0.25, 0)), {triplicate(plane())}, true);
  b.add("duplicate", "duplicated_faces_gap_1e-9", "tripled faces, robot vertex 1e-9 above",
        tet_apex_down(V(0.25, 0.25, kGap)), {triplicate(plane())}, false, kGap * kGap);
  b.add("duplicate", "duplicated_robot_box_resting", "robot box with tripled faces resting on a plane",
        triplicate(box(V(-0.5, -0.5, 0), V(0.5, 0.5, 1))), {plane()}, true);
}

// Flipped faces.
void add_flipped_cases(Builder& b) {
  const TriangleMesh fbox = flip_alternate(box(V(0, 0, 0), V(1, 1, 1)));
  b.add("flipped", "flipped_faces_touching", "every other face of a box flipped, robot vertex on its top",
        tet_apex_down(V(0.5, 0.5, 1)), {fbox}, true);
  const double z = 1 + kGap;
  b.add("flipped", "flipped_faces_gap_1e-9", "flipped box, robot vertex 1e-9 above its top",
        tet_apex_down(V(0.5, 0.5, z)), {fbox}, false, (z - 1) * (z - 1));
}

// T-junctions.
void add_t_junction_cases(Builder& b) {
  // T1's long edge from (-1,0,0) to (1,0,0) carries the vertex (0,0,0) of T2 and T3.
  const TriangleMesh tj = make_mesh("t_junction", {V(-1, 0, 0), V(1, 0, 0), V(0, 1, 0), V(0, 0, 0), V(0, -1, 0)},
                                    {{0, 1, 2}, {0, 3, 4}, {3, 1, 4}});
  b.add("t-junction", "t_junction_vertex", "robot vertex exactly on the T-junction point", tet_apex_down(V(0, 0, 0)),
        {tj}, true);
  b.add("t-junction", "t_junction_on_split_edge", "robot vertex on the split edge, off the junction",
        tet_apex_down(V(0.5, 0, 0)), {tj}, true);
  b.add("t-junction", "t_junction_gap_1e-9", "robot vertex 1e-9 above the split edge", tet_apex_down(V(0.5, 0, kGap)),
        {tj}, false, kGap * kGap);
}

// Non-manifold edge.
void add_non_manifold_cases(Builder& b) {
  const double c = std::sqrt(3.0) / 2;
  const TriangleMesh fins = make_mesh("fins", {V(0, 0, 0), V(1, 0, 0), V(0.5, 0, 1), V(0.5, -c, -0.5), V(0.5, c, -0.5)},
                                      {{0, 1, 2}, {0, 1, 3}, {1, 0, 4}});
  b.add("non-manifold", "non_manifold_edge_touch",
        "a robot face in z = 0 touching an edge shared by three fins, between them",
        triangle(V(0.5, -1, 0), V(0.5, 1, 0), V(0.625, 0, 0)), {fins}, true);
  const double x = 1 + kGap;
  b.add("non-manifold", "non_manifold_edge_end_gap_1e-9", "the robot face 1e-9 beyond the shared edge's end",
        triangle(V(x, -1, 0), V(x, 1, 0), V(1.25, 0, 0)), {fins}, false, (x - 1) * (x - 1));
  b.add("non-manifold", "non_manifold_fin_crossing", "the robot face 1e-9 above the shared edge: it cuts the upper fin",
        triangle(V(0.5, -1, kGap), V(0.5, 1, kGap), V(0.625, 0, kGap)), {fins}, true);
}

// Coplanar contacts.
void add_coplanar_cases(Builder& b) {
  const TriangleMesh left = square(0, -1, 0, -1, 1);
  const auto flat_tet = [](const V& a, const V& b2, const V& c) {
    return make_mesh("flat_tet", {a, b2, c, (a + b2 + c) / 3 + V(0, 0, 0.5)},
                     {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}});
  };
  b.add("coplanar", "coplanar_overlap", "robot face coplanar with an obstacle face, overlapping",
        flat_tet(V(-0.5, 0, 0), V(0, -0.5, 0), V(0.25, 0.25, 0)), {left}, true);
  b.add("coplanar", "coplanar_shared_edge", "coplanar faces sharing an edge segment, disjoint interiors",
        flat_tet(V(0, -0.5, 0), V(0.5, 0, 0), V(0, 0.5, 0)), {left}, true);
  b.add("coplanar", "coplanar_vertex_on_edge", "coplanar faces, a robot vertex on the obstacle's edge",
        flat_tet(V(0, 0, 0), V(0.5, -0.5, 0), V(0.5, 0.5, 0)), {left}, true);
  b.add("coplanar", "coplanar_corner_to_corner", "coplanar squares touching at one corner", square(0, 0, 1, 1, 2),
        {square(0, -1, 0, 0, 1)}, true);
  b.add("coplanar", "coplanar_in_plane_gap_1e-9", "coplanar faces 1e-9 apart within the plane",
        flat_tet(V(kGap, 0, 0), V(0.5, -0.5, 0), V(0.5, 0.5, 0)), {left}, false, kGap * kGap);
  b.add("coplanar", "box_resting_on_plane", "a box's bottom face lying on a plane (face-face touching)",
        box(V(-0.5, -0.5, 0), V(0.5, 0.5, 1)), {plane()}, true);
  b.add("coplanar", "box_above_plane_1e-12", "the box 1e-12 above the plane", box(V(-0.5, -0.5, 1e-12), V(0.5, 0.5, 1)),
        {plane()}, false, 1e-12 * 1e-12);
}

// A vertex on and just off a slanted face.
void add_vertex_face_cases(Builder& b) {
  const TriangleMesh slanted = triangle(V(1, 0, 0), V(0, 1, 0), V(0, 0, 1));
  const auto up_tet = [](const V& apex) {
    return make_mesh("tet_up", {apex, apex + V(0.5, 0.25, 0.25), apex + V(0.25, 0.5, 0.25), apex + V(0.25, 0.25, 0.5)},
                     {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}});
  };
  b.add("vertex-face", "vertex_on_slanted_face", "robot vertex exactly on the face x + y + z = 1",
        up_tet(V(0.25, 0.25, 0.5)), {slanted}, true);
  const double e = std::ldexp(1.0, -50);
  b.add("vertex-face", "vertex_above_slanted_face_2^-50", "robot vertex 2^-50 off the slanted face along z",
        up_tet(V(0.25, 0.25, 0.5 + e)), {slanted}, false, e * e / 3);
}

// Edges crossing, touching or just apart, and collinear edges overlapping.
void add_edge_edge_cases(Builder& b) {
  const TriangleMesh down_wedge = triangle(V(0, -1, 0), V(0, 1, 0), V(0, 0, -1));
  b.add("edge-edge", "edge_edge_crossing_touch", "crossed edges touching at one point",
        triangle(V(-1, 0, 0), V(1, 0, 0), V(0, 0, 1)), {down_wedge}, true);
  b.add("edge-edge", "edge_edge_gap_1e-9", "crossed edges 1e-9 apart",
        triangle(V(-1, 0, kGap), V(1, 0, kGap), V(0, 0, 1)), {down_wedge}, false, kGap * kGap);
  b.add("edge-edge", "edge_edge_gap_1e-15", "crossed edges 1e-15 apart",
        triangle(V(-1, 0, 1e-15), V(1, 0, 1e-15), V(0, 0, 1)), {down_wedge}, false, 1e-30);
  b.add("edge-edge", "edge_edge_skew_touch", "skew edges (neither axis-aligned) meeting at (1, 1, 1)",
        triangle(V(0, 0, 0), V(2, 2, 2), V(0.5, 0.5, 2)), {triangle(V(2, 0, 1), V(0, 2, 1), V(1.5, 1.5, 0))}, true);
  b.add("edge-edge", "edge_edge_collinear_overlap",
        "collinear overlapping edges of coplanar triangles on opposite sides",
        triangle(V(0, 0, 0), V(1, 0, 0), V(0.5, 0, 1)), {triangle(V(0.5, 0, 0), V(1.5, 0, 0), V(1, 0, -1))}, true);
}

// A vertex tiny gaps above a face.
void add_tiny_gap_cases(Builder& b) {
  for (const double gap : {1e-12, 1e-20, 1e-100}) {
    char label[32];
    std::snprintf(label, sizeof label, "%.0e", gap);
    b.add("tiny-gap", std::string("vertex_above_face_") + label, std::string("robot vertex ") + label + " above a face",
          tet_apex_down(V(0.25, 0.25, gap)), {plane()}, false, gap * gap);
  }
}

// Touching and near cases with every coordinate offset by 1e6.
void add_offset_cases(Builder& b) {
  const V o(1e6, 1e6, 1e6);
  const TriangleMesh oplane = shifted(plane(), o);
  b.add("offset-1e6", "offset_vertex_on_face", "vertex on face, all coordinates offset by 1e6",
        tet_apex_down(o + V(0.25, 0.25, 0)), {oplane}, true);
  const double z1 = std::nextafter(1e6, 2e6);
  b.add("offset-1e6", "offset_gap_one_ulp", "vertex one ulp (1.2e-10) above the face at offset 1e6",
        tet_apex_down(V(1e6 + 0.25, 1e6 + 0.25, z1)), {oplane}, false, (z1 - 1e6) * (z1 - 1e6));
  const double z9 = 1e6 + kGap;
  b.add("offset-1e6", "offset_gap_1e-9", "vertex 1e-9 (rounded: 9 ulps) above the face at offset 1e6",
        tet_apex_down(V(1e6 + 0.25, 1e6 + 0.25, z9)), {oplane}, false, (z9 - 1e6) * (z9 - 1e6));
  b.add("offset-1e6", "offset_edge_edge_touch", "crossed edges touching at offset 1e6",
        shifted(triangle(V(-1, 0, 0), V(1, 0, 0), V(0, 0, 1)), o),
        {shifted(triangle(V(0, -1, 0), V(0, 1, 0), V(0, 0, -1)), o)}, true);
  b.add("offset-1e6", "offset_edge_edge_gap_1e-9", "crossed edges about 1e-9 apart at offset 1e6",
        shifted(triangle(V(-1, 0, 0), V(1, 0, 0), V(0, 0, 1)), V(1e6, 1e6, z9)),
        {shifted(triangle(V(0, -1, 0), V(0, 1, 0), V(0, 0, -1)), o)}, false, (z9 - 1e6) * (z9 - 1e6));
  b.add("offset-1e6", "offset_box_resting", "box resting on a plane at offset 1e6",
        box(o + V(-0.5, -0.5, 0), o + V(0.5, 0.5, 1)), {oplane}, true);
  b.add("offset-1e6", "offset_coplanar_gap_1e-9", "coplanar faces about 1e-9 apart in the plane at offset 1e6",
        triangle(V(z9, 1e6 - 0.5, 1e6), V(1e6 + 0.5, 1e6 - 0.5, 1e6), V(1e6 + 0.5, 1e6 + 0.5, 1e6)),
        {shifted(square(0, -1, 0, -1, 1), o)}, false, (z9 - 1e6) * (z9 - 1e6));
  b.add("offset-1e6", "offset_by_pose_vertex_on_face",
        "robot near its body origin, pose translation (1e6, 1e6, 1e6): vertex on face", tet_apex_down(V(0.25, 0.25, 0)),
        {oplane}, Pose(o, Eigen::Quaterniond::Identity()), true);
}

// Poses with exact and generic rotations near contact.
void add_rotated_cases(Builder& b) {
  const auto apex_up_tet =
      make_mesh("tet_apex_up", {V(0, 0, 0), V(-0.3, 0.3, -0.5), V(0.3, 0.3, -0.5), V(0, -0.4, -0.5)},
                {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}});
  // (w, x, y, z) = (0, 1, 0, 0): 180 degrees about x, exact in double.
  b.add("rotated", "rotated_180_vertex_on_face", "pose rotating 180 degrees about x (exact) puts a vertex on the face",
        apex_up_tet, {plane()}, Pose(V(0.25, 0.25, 0), Eigen::Quaterniond(0, 1, 0, 0)), true);
  // (0.5, 0.5, 0.5, 0.5): 120 degrees about (1,1,1), (x, y, z) -> (z, x, y).
  const auto apex_y_tet =
      make_mesh("tet_apex_y", {V(0.125, 0, 0.25), V(-0.25, 0.5, 0), V(0.25, 0.5, 0.25), V(0, 0.5, -0.25)},
                {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}});
  b.add("rotated", "rotated_120_vertex_on_face",
        "pose rotating 120 degrees about (1,1,1) (exact) puts a vertex on the face", apex_y_tet, {plane()},
        Pose(V(0.25, 0.25, 0), Eigen::Quaterniond(0.5, 0.5, 0.5, 0.5)), true);
  // A generic rotation: the translation is chosen in double so that the
  // posed apex lands exactly on z = 0 (x + (-x) == 0 in floating point).
  const Eigen::Quaterniond q = Eigen::Quaterniond(0.9, 0.3, -0.2, 0.25).normalized();
  const V apex(0.1, 0.2, 0.3);
  const auto tet = make_mesh("tet_generic",
                             {apex, apex + q.conjugate() * V(-0.3, -0.3, 0.5), apex + q.conjugate() * V(0.3, -0.3, 0.5),
                              apex + q.conjugate() * V(0, 0.4, 0.5)},
                             {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
  const V ra = q * apex;
  b.add("rotated", "rotated_generic_vertex_on_face",
        "generic rotation; translation set in double so the posed vertex is on the face", tet, {plane()},
        Pose(V(0.25, 0.25, -ra.z()), q), true);
  b.add("rotated", "rotated_generic_gap_1e-12", "the same pose raised by 1e-12 (posed gap about 1e-12 after rounding)",
        tet, {plane()}, Pose(V(0.25, 0.25, -ra.z() + 1e-12), q), false);
  // Generic rotations far from the origin: the robot's apex is its body
  // origin, so it lands exactly on the translation; the rest rounds.
  const TriangleMesh origin_tet = make_mesh("tet_origin_apex",
                                            {V(0, 0, 0), q.conjugate() * V(-0.3, -0.3, 0.5),
                                             q.conjugate() * V(0.3, -0.3, 0.5), q.conjugate() * V(0, 0.4, 0.5)},
                                            {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
  const TriangleMesh far_plane = shifted(plane(), V(1e6, 1e6, 1e6));
  const double up2 = std::nextafter(std::nextafter(1e6, 2e6), 2e6);
  const double down2 = std::nextafter(std::nextafter(1e6, 0.0), 0.0);
  b.add("rotated", "offset_rotated_vertex_on_face", "generic rotation at offset 1e6, vertex exactly on the face",
        origin_tet, {far_plane}, Pose(V(1e6 + 0.25, 1e6 + 0.25, 1e6), q), true);
  b.add("rotated", "offset_rotated_gap_2ulp",
        "generic rotation at offset 1e6, vertex two ulps (2.3e-10) above the face", origin_tet, {far_plane},
        Pose(V(1e6 + 0.25, 1e6 + 0.25, up2), q), false, (up2 - 1e6) * (up2 - 1e6));
  b.add("rotated", "offset_rotated_pierce_2ulp", "generic rotation at offset 1e6, vertex two ulps below the face",
        origin_tet, {far_plane}, Pose(V(1e6 + 0.25, 1e6 + 0.25, down2), q), true);
}

// Containment: a robot inside closed, inverted, mixed and open boxes, and an
// obstacle inside the robot.
void add_containment_cases(Builder& b) {
  const TriangleMesh closed = box(V(-1, -1, -1), V(1, 1, 1));
  TriangleMesh open = closed;
  open.triangles.erase(open.triangles.begin() + 2, open.triangles.begin() + 4);  // no top (z = 1)
  open.name = "open_box";
  const TriangleMesh inner = tet_apex_down(V(0, 0, -0.25));
  b.add("containment", "robot_inside_closed_box", "robot wholly inside a closed box: no surface contact", inner,
        {closed}, true);
  TriangleMesh inverted = closed;
  for (auto& t : inverted.triangles) std::swap(t[1], t[2]);
  b.add("containment", "robot_inside_inward_box",
        "inside a closed box whose faces all point inward (consistent, inverted)", inner, {inverted}, true);
  b.add("containment", "robot_inside_mixed_orientation_box",
        "inside a box with every other face flipped: not a consistently oriented shell, so it bounds nothing (rrrt's "
        "rule)",
        inner, {flip_alternate(closed)}, false, (1 - 0.4) * (1 - 0.4));
  b.add("containment", "robot_inside_open_box", "inside a box without its top: open, so free", inner, {open}, false,
        (1 - 0.4) * (1 - 0.4));
  b.add("containment", "obstacle_inside_closed_robot", "a small obstacle wholly inside the closed robot", closed,
        {tet_apex_down(V(0, 0, -0.25))}, true);
}

// A contact with the second of two obstacles.
void add_multi_obstacle_cases(Builder& b) {
  b.add("multi-obstacle", "second_obstacle_touch", "two obstacles: a far closed box and the plane the robot touches",
        tet_apex_down(V(0.25, 0.25, 0)), {box(V(5, 5, 5), V(6, 6, 6)), plane()}, true);
}

std::vector<DegenerateCase> build_cases() {
  Builder b;
  add_zero_area_cases(b);
  add_needle_cases(b);
  add_duplicate_cases(b);
  add_flipped_cases(b);
  add_t_junction_cases(b);
  add_non_manifold_cases(b);
  add_coplanar_cases(b);
  add_vertex_face_cases(b);
  add_edge_edge_cases(b);
  add_tiny_gap_cases(b);
  add_offset_cases(b);
  add_rotated_cases(b);
  add_containment_cases(b);
  add_multi_obstacle_cases(b);
  return std::move(b.cases);
}

}  // namespace

std::vector<DegenerateCase> degenerate_suite() {
  auto cases = build_cases();
  for (auto& c : cases) c.truth = geometry::exact_reference(c.scene, c.pose);
  return cases;
}

std::vector<std::string> degenerate_suite_names() {
  std::vector<std::string> names;
  for (const auto& c : build_cases()) names.push_back(c.name);
  return names;
}

}  // namespace rrrt::datasets
