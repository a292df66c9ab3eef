#include "datasets/flange_scene.h"

#include "datasets/mesh_builders.h"

#include <cmath>
#include <utility>
#include <vector>

namespace rrrt::datasets {

namespace {

const double kPi = std::acos(-1.0);

// Flange.
constexpr double kBore = 1.0;
constexpr double kHub = 1.6;
constexpr double kPlate = 3.6;
constexpr double kPlateThickness = 0.8;
constexpr double kHubTop = 3.0;
constexpr double kBoltCircle = 2.6;
constexpr double kBoltHole = 0.3;
constexpr int kBolts = 8;
constexpr int kArcPerSector = 12;   // hub and bore: 96 facets around
constexpr int kRimPerSector = 16;   // plate rim: 128 facets around
constexpr int kRadialSegments = 6;  // along each sector's radial edges
constexpr int kBoreLayers = 8;
constexpr int kHubLayers = 4;
constexpr int kRimLayers = 2;
constexpr int kAnnulusRings = 2;

// Elbow.
constexpr int kPipeSides = 32;
constexpr double kPipeWall = 0.2;
constexpr double kLongLeg = 4.0;
constexpr double kBendRadius = 2.0;
constexpr double kShortLeg = 1.5;
constexpr double kInsertedBottom = 0.4;  // the long leg's end, inside the bore

Eigen::Vector3d polar(double r, double theta, double z) { return {r * std::cos(theta), r * std::sin(theta), z}; }

// Plate sectors are centred on the bolt holes (angles 2 pi k / 8) and
// bounded at 2 pi k / 8 -+ pi / 8.
double boundary_angle(int k) { return -kPi / kBolts + 2 * kPi * k / kBolts; }

constexpr int kHubFacets = kBolts * kArcPerSector;  // around the hub and the bore
constexpr int kRimFacets = kBolts * kRimPerSector;  // around the plate rim

// n vertices at radius r and height z, from boundary_angle(0) on.
std::vector<int> ring(MeshBuilder& b, double r, double z, int n) {
  std::vector<int> ids;
  for (int j = 0; j < n; ++j) ids.push_back(b.vertex(polar(r, boundary_angle(0) + 2 * kPi * j / n, z)));
  return ids;
}

// A cylindrical wall of radius r from z0 to z1 in `layers` bands, facing the
// axis when `inward`, else out; returns its rings, bottom to top.
std::vector<std::vector<int>> cylinder_wall(MeshBuilder& b, double r, double z0, double z1, int layers, int n,
                                            bool inward) {
  std::vector<std::vector<int>> rings;
  for (double z : grid_lines(z0, z1, layers)) rings.push_back(ring(b, r, z, n));
  for (std::size_t l = 0; l + 1 < rings.size(); ++l) {
    if (inward)
      b.strip(rings[l + 1], rings[l], true);
    else
      b.strip(rings[l], rings[l + 1], true);
  }
  return rings;
}

// An annulus at height z from the bore ring `inner` to the hub ring `outer`,
// facing +z when `up`, else -z.
void hub_annulus(MeshBuilder& b, const std::vector<int>& inner, const std::vector<int>& outer, double z, bool up) {
  std::vector<std::vector<int>> rings = {inner};
  for (int i = 1; i < kAnnulusRings; ++i)
    rings.push_back(ring(b, kBore + (kHub - kBore) * i / kAnnulusRings, z, kHubFacets));
  rings.push_back(outer);
  for (std::size_t i = 0; i + 1 < rings.size(); ++i) {
    if (up)
      b.strip(rings[i + 1], rings[i], true);
    else
      b.strip(rings[i], rings[i + 1], true);
  }
}

// The plate's top or bottom face between the hub and the rim.
struct PlateLevel {
  double z;
  const std::vector<int>* inner;         // ring at the hub radius
  const std::vector<int>* outer;         // ring at the plate radius
  std::vector<std::vector<int>> radial;  // per boundary k: interior points outward
};

// The interior points of every sector boundary, shared by the sectors on
// either side of it.
void add_radial_points(MeshBuilder& b, PlateLevel& level) {
  for (int k = 0; k < kBolts; ++k) {
    std::vector<int> ids;
    for (int i = 1; i < kRadialSegments; ++i)
      ids.push_back(b.vertex(polar(kHub + (kPlate - kHub) * i / kRadialSegments, boundary_angle(k), level.z)));
    level.radial.push_back(std::move(ids));
  }
}

// Sector k's boundary loop, counter-clockwise around the hole centre: out
// along the lower radial edge, along the rim, in along the upper radial
// edge, back along the hub.
std::vector<int> sector_loop(const PlateLevel& level, int k) {
  std::vector<int> loop;
  const int next = (k + 1) % kBolts;
  loop.push_back((*level.inner)[static_cast<std::size_t>(k * kArcPerSector)]);
  for (int id : level.radial[static_cast<std::size_t>(k)]) loop.push_back(id);
  for (int i = 0; i < kRimPerSector; ++i)
    loop.push_back((*level.outer)[static_cast<std::size_t>(k * kRimPerSector + i)]);
  loop.push_back((*level.outer)[static_cast<std::size_t>((next * kRimPerSector) % kRimFacets)]);
  const auto& upper = level.radial[static_cast<std::size_t>(next)];
  for (auto it = upper.rbegin(); it != upper.rend(); ++it) loop.push_back(*it);
  for (int j = kArcPerSector; j >= 1; --j)
    loop.push_back((*level.inner)[static_cast<std::size_t>((k * kArcPerSector + j) % kHubFacets)]);
  return loop;
}

// Sector k around bolt hole k: a ring of quads joins the sector's boundary
// loop to the hole's circle at the top and at the bottom, each boundary
// point matched with the hole point seen in the same direction from the hole
// centre (the sector is star-shaped from there); then the hole's wall.
void plate_sector(MeshBuilder& b, const PlateLevel (&levels)[2], int k) {
  const double centre_angle = 2 * kPi * k / kBolts;
  const Eigen::Vector3d centre = polar(kBoltCircle, centre_angle, 0);
  std::vector<int> hole_top;
  std::vector<int> hole_bottom;
  const std::vector<int> loops[2] = {sector_loop(levels[0], k), sector_loop(levels[1], k)};
  // Hole points: same directions from the centre (the same at both levels).
  for (int id : loops[0]) {
    const Eigen::Vector3d d = b.mesh().vertices[static_cast<std::size_t>(id)] - centre;
    const double a = std::atan2(d.y(), d.x());
    hole_bottom.push_back(b.vertex(centre + Eigen::Vector3d(kBoltHole * std::cos(a), kBoltHole * std::sin(a), 0)));
    hole_top.push_back(
        b.vertex(centre + Eigen::Vector3d(kBoltHole * std::cos(a), kBoltHole * std::sin(a), kPlateThickness)));
  }
  b.strip(loops[1], hole_top, true);     // top face, +z
  b.strip(hole_bottom, loops[0], true);  // bottom face, -z
  b.strip(hole_top, hole_bottom, true);  // hole wall, facing the hole's axis
}

geometry::TriangleMesh flange() {
  MeshBuilder b("flange");
  // Bore wall (faces the axis), z from 0 to the hub top; hub outer wall
  // (faces out), from the plate top to the hub top.
  const auto bore = cylinder_wall(b, kBore, 0, kHubTop, kBoreLayers, kHubFacets, true);
  const auto hub = cylinder_wall(b, kHub, kPlateThickness, kHubTop, kHubLayers, kHubFacets, false);
  // Hub top (faces +z) and the bottom under the hub (faces -z): annuli from
  // the bore to the hub radius.
  const std::vector<int> hub_bottom = ring(b, kHub, 0, kHubFacets);  // under the hub, shared with the plate bottom
  hub_annulus(b, bore.back(), hub.back(), kHubTop, true);
  hub_annulus(b, bore.front(), hub_bottom, 0, false);
  // Plate rim (faces out).
  const auto rim = cylinder_wall(b, kPlate, 0, kPlateThickness, kRimLayers, kRimFacets, false);
  // The plate's top and bottom faces, one sector per bolt hole; radial edges
  // are shared by neighbouring sectors.
  PlateLevel levels[2] = {{0, &hub_bottom, &rim.front(), {}}, {kPlateThickness, &hub.front(), &rim.back(), {}}};
  for (auto& level : levels) add_radial_points(b, level);
  for (int k = 0; k < kBolts; ++k) plate_sector(b, levels, k);
  return b.take();
}

// The elbow in the flange's frame at the start pose: long leg on the z axis
// from z = 0 to 4, bend toward +x.
std::vector<Eigen::Vector3d> elbow_centreline() {
  std::vector<Eigen::Vector3d> pts;
  const int leg_segments = 8, bend_segments = 16, short_segments = 3;
  for (int i = 0; i <= leg_segments; ++i) pts.emplace_back(0, 0, kLongLeg * i / leg_segments);
  for (int i = 1; i <= bend_segments; ++i) {
    const double phi = (kPi / 2) * i / bend_segments;
    pts.emplace_back(kBendRadius * (1 - std::cos(phi)), 0, kLongLeg + kBendRadius * std::sin(phi));
  }
  for (int i = 1; i <= short_segments; ++i)
    pts.emplace_back(kBendRadius + kShortLeg * i / short_segments, 0, kLongLeg + kBendRadius);
  return pts;
}

GeneratedScene build(const SceneParams& params) {
  const double clearance = params.at("clearance");
  GeneratedScene s;
  s.parameters = params;
  s.obstacles.push_back(flange());

  // Pipe vertices at angles 2 pi k / 32 face the bore's vertices (angles are
  // multiples of pi / 48 offset by -pi / 8): the gap to the bore's facets is
  // (1 - r) cos(pi / 96) = clearance.
  const double outer = kBore - clearance / std::cos(kPi / (kBolts * kArcPerSector));
  geometry::TriangleMesh elbow =
      tube(elbow_centreline(), outer, kPipeSides, Eigen::Vector3d::UnitX(), "flange_robot_elbow", outer - kPipeWall);
  const geometry::Bounds3 box = geometry::bounds_of(elbow);
  const Eigen::Vector3d centre = (box.min + box.max) / 2;
  for (auto& p : elbow.vertices) p -= centre;
  s.robot = std::move(elbow);

  const Eigen::Vector3d inserted = centre + Eigen::Vector3d(0, 0, kInsertedBottom);
  s.start = geometry::Pose(inserted, Eigen::Quaterniond::Identity());
  const geometry::Pose out(inserted + Eigen::Vector3d(0, 0, kHubTop - kInsertedBottom + 0.9), s.start.rotation);
  const geometry::Pose lifted(inserted + Eigen::Vector3d(0, 0, 5.5), s.start.rotation);
  s.goal = geometry::Pose({7.0, 0, 6.0}, Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY())));
  s.witness = {s.start, out, lifted, s.goal};
  s.bounds.min = Eigen::Vector3d(-9, -9, -3);
  s.bounds.max = Eigen::Vector3d(10, 9, 12);

  NarrowPassage bore;
  bore.description = "long leg 1.3 deep in the bore, coaxial";
  bore.pose = geometry::Pose(inserted + Eigen::Vector3d(0, 0, 1.3), s.start.rotation);
  bore.clearance = clearance;
  // Sideways by twice the gap: the pipe's vertex toward the shift crosses
  // the bore wall.
  bore.blocked_shifts = {{2 * clearance, 0, 0}, {-2 * clearance, 0, 0}, {0, 2 * clearance, 0}, {0, -2 * clearance, 0}};
  s.passages.push_back(bore);
  return s;
}

}  // namespace

SceneGenerator flange_scene_generator() {
  SceneGenerator g;
  g.name = "flange";
  g.summary = "pipe elbow slides out of a flange's bore (paper Fig. 8)";
  g.parameters = {{"clearance", 0.01, 0.2, kPaperClearance, "scene units (bore radius 1)",
                   "radial gap between the elbow's leg and the bore"}};
  g.paper = {3525, 5306, 1};
  g.build = build;
  return g;
}

}  // namespace rrrt::datasets
