#include "geometry/cgal/exact_scene_cache.h"

#include "geometry/scene_cache.h"

#include <type_traits>

namespace rrrt::geometry::cgal {
namespace {

// The payloads copy these types as bytes: their layout must be plain data.
static_assert(std::is_standard_layout_v<ObbNode> && sizeof(ObbNode) % 8 == 0);
static_assert(sizeof(Point) == 3 * sizeof(double) && sizeof(Eigen::Vector3d) == 3 * sizeof(double));
static_assert(std::is_standard_layout_v<Shape>);

void hash_mesh(StreamHash& h, const TriangleMesh& mesh) {
  const std::uint64_t counts[2] = {mesh.vertices.size(), mesh.triangles.size()};
  h.update(counts, sizeof counts);
  h.update(mesh.vertices.data(), mesh.vertices.size() * sizeof(Eigen::Vector3d));
  h.update(mesh.triangles.data(), mesh.triangles.size() * sizeof(TriangleMesh::Triangle));
}

CacheEntry entry_for(const Scene& scene) {
  CacheEntry entry;
  entry.kind = "exact-scene";
  StreamHash h;
  hash_mesh(h, scene.robot);
  entry.name = "robot " + scene.robot.name;
  for (const auto& o : scene.obstacles) {
    hash_mesh(h, o);
    entry.name += ", obstacle " + o.name;
  }
  entry.key = h.digest();
  // Meshes without names (made in memory) are told apart by their contents.
  if (scene.robot.name.empty()) entry.name += " #" + std::to_string(entry.key);
  return entry;
}

void write_groups(CacheWriter& out, const DuplicateGroups& g) {
  out.vector(g.offset);
  out.vector(g.members);
  out.vector(g.representatives);
}

void read_groups(CacheReader& in, DuplicateGroups& g) {
  in.vector(g.offset);
  in.vector(g.members);
  in.vector(g.representatives);
}

// The large arrays are used in place from the mapped file, which `keep` keeps.
template <class T>
void write_array(CacheWriter& out, const SharedArray<T>& a) {
  out.aligned_array(a.data(), a.size());
}

template <class T>
SharedArray<T> read_array(CacheReader& in, const std::shared_ptr<const void>& keep) {
  std::size_t count = 0;
  const T* data = in.view<T>(count);
  return SharedArray<T>::view(data, count, keep);
}

void write_tree(CacheWriter& out, const ObbTree& tree) {
  write_array(out, tree.nodes());
  write_array(out, tree.order());
  out.value(tree.coordinate_scale());
}

void read_tree(CacheReader& in, ObbTree& tree, const std::shared_ptr<const void>& keep) {
  auto nodes = read_array<ObbNode>(in, keep);
  auto order = read_array<std::int32_t>(in, keep);
  tree.restore(std::move(nodes), std::move(order), in.value<double>());
}

void write_scene(CacheWriter& out, const ExactScene& s) {
  const RobotModel& r = s.robot;
  out.vector(r.vertices);
  out.vector(r.triangles);
  out.vector(r.winding_weight);
  write_groups(out, r.duplicates);
  out.vector(r.component_vertex);
  out.value(r.any_closed);
  write_tree(out, r.tree);
  out.value(r.scale);
  const ObstacleModel& o = s.obstacles;
  write_array(out, o.shapes);
  out.vector(o.obstacle);
  out.vector(o.local);
  out.vector(o.corners);
  out.value(static_cast<std::uint64_t>(o.vertices.size()));
  for (const auto& v : o.vertices) out.vector(v);
  out.vector(o.winding_weight);
  write_groups(out, o.duplicates);
  write_tree(out, o.tree);
  out.value(o.scale);
  out.vector(o.solids);
  out.vector(o.component_point);
  out.vector(o.component_obstacle);
  out.value(static_cast<std::uint64_t>(s.num_obstacles));
}

std::shared_ptr<ExactScene> read_scene(CacheReader& in, const std::shared_ptr<const void>& keep) {
  auto s = std::make_shared<ExactScene>();
  RobotModel& r = s->robot;
  in.vector(r.vertices);
  in.vector(r.triangles);
  in.vector(r.winding_weight);
  read_groups(in, r.duplicates);
  in.vector(r.component_vertex);
  r.any_closed = in.value<bool>();
  read_tree(in, r.tree, keep);
  r.scale = in.value<double>();
  ObstacleModel& o = s->obstacles;
  o.shapes = read_array<Shape>(in, keep);
  in.vector(o.obstacle);
  in.vector(o.local);
  in.vector(o.corners);
  const auto meshes = in.value<std::uint64_t>();
  if (meshes > in.remaining()) throw CacheFormatError();
  o.vertices.resize(static_cast<std::size_t>(meshes));
  for (auto& v : o.vertices) in.vector(v);
  in.vector(o.winding_weight);
  read_groups(in, o.duplicates);
  read_tree(in, o.tree, keep);
  o.scale = in.value<double>();
  in.vector(o.solids);
  in.vector(o.component_point);
  in.vector(o.component_obstacle);
  s->num_obstacles = static_cast<std::size_t>(in.value<std::uint64_t>());
  if (!in.done() || s->num_obstacles != o.vertices.size()) throw CacheFormatError();
  return s;
}

}  // namespace

std::shared_ptr<const ExactScene> cached_exact_scene(const Scene& scene) {
  if (!scene_cache_settings().enabled) return ExactScene::build(scene);
  const CacheEntry entry = entry_for(scene);
  if (std::shared_ptr<const MappedPayload> mapped = open_cache_entry(entry)) {
    try {
      CacheReader in(mapped->begin(), mapped->end());
      return read_scene(in, mapped);
    } catch (const CacheFormatError& e) {
      report_unreadable_entry(entry, e.what());
    }
  }
  auto built = ExactScene::build(scene);
  store_cache_entry(entry, [&](CacheWriter& out) { write_scene(out, *built); });
  return built;
}

}  // namespace rrrt::geometry::cgal
