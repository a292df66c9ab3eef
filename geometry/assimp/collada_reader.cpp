// COLLADA import through assimp, flattened the way OMPL.app places meshes.
#include "geometry/assimp/collada_reader.h"

#include "geometry/huge_pages.h"
#include "geometry/input_error.h"
#include "geometry/mesh_file_text.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>
#include <string_view>

namespace rrrt::geometry::assimp {

namespace {

// OMPL.app's RigidBodyGeometry::addRobotMesh/addEnvironmentMesh flags. They
// decide which vertices exist after import (GenNormals + JoinIdenticalVertices
// join only vertices equal in position AND normal), hence OMPL.app's robot
// origin. ValidateDataStructure only checks (it rejects broken scenes instead
// of letting us index out of range); it changes nothing in a valid scene.
constexpr unsigned kOmplAppFlags = aiProcess_GenNormals | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                   aiProcess_SortByPType | aiProcess_OptimizeGraph;
constexpr unsigned kImportFlags = kOmplAppFlags | aiProcess_ValidateDataStructure;

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return out;
}

class Flattener {
 public:
  Flattener(const std::string& path, const aiScene& scene, ColladaSoup& out) : path_(path), scene_(scene), out_(out) {}

  // Depth-first over the node tree; each vertex gets the product of the
  // transforms from the root down to its node, in double (the matrices are
  // assimp's floats, converted exactly).
  void flatten(const aiNode& node, const Eigen::Matrix4d& parent, int depth) {
    if (depth > kMaxDepth)
      throw InputError("COLLADA scene graph deeper than " + std::to_string(kMaxDepth) + " nodes", path_);
    const Eigen::Matrix4d transform = parent * to_eigen(node.mTransformation);
    for (unsigned k = 0; k < node.mNumMeshes; ++k) {
      const unsigned index = node.mMeshes[k];
      if (index >= scene_.mNumMeshes)
        throw InputError("COLLADA node '" + std::string(node.mName.C_Str()) + "' refers to mesh " +
                             std::to_string(index) + " of " + std::to_string(scene_.mNumMeshes),
                         path_);
      add_mesh(*scene_.mMeshes[index], index, transform);
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c)
      if (node.mChildren[c]) flatten(*node.mChildren[c], transform, depth + 1);
  }

 private:
  static constexpr int kMaxDepth = 10000;

  void add_mesh(const aiMesh& mesh, unsigned mesh_index, const Eigen::Matrix4d& transform) {
    bool has_triangles = false;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      ++out_.faces;
      if (face.mNumIndices == 3)
        has_triangles = true;
      else
        ++out_.skipped_primitives;
    }
    if (!has_triangles) return;
    auto& vertices = out_.mesh.vertices;
    const std::size_t base = vertices.size();
    if (base + mesh.mNumVertices > static_cast<std::size_t>(std::numeric_limits<int>::max()))
      throw InputError("COLLADA scene has more vertices than rrrt can index", path_);
    if (!transform.allFinite())
      throw InputError("COLLADA mesh " + std::to_string(mesh_index) + " has a non-finite node transform", path_);
    // Affine node transforms have (0 0 0 1) as last row; a projective one
    // would need the division, which we do not silently perform.
    if (transform.row(3) != Eigen::RowVector4d(0, 0, 0, 1))
      throw InputError("COLLADA mesh " + std::to_string(mesh_index) + " has a non-affine node transform", path_);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      // Checked before the transform: a NaN there would poison every
      // coordinate and read as a bad transform.
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw InputError("COLLADA mesh " + std::to_string(mesh_index) + " vertex " + std::to_string(v) +
                             " has a non-finite coordinate",
                         path_);
      const Eigen::Vector3d q = (transform * Eigen::Vector4d(p.x, p.y, p.z, 1.0)).head<3>();
      if (!q.allFinite())
        throw InputError("COLLADA mesh " + std::to_string(mesh_index) + " vertex " + std::to_string(v) +
                             " is not finite after its node transforms (coordinates too large)",
                         path_);
      vertices.push_back(q);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      TriangleMesh::Triangle t{};
      for (int k = 0; k < 3; ++k) {
        const unsigned i = face.mIndices[k];
        if (i >= mesh.mNumVertices)
          throw InputError("COLLADA mesh " + std::to_string(mesh_index) + " face " + std::to_string(f) +
                               " refers to vertex " + std::to_string(i) + " of " + std::to_string(mesh.mNumVertices),
                           path_);
        t[static_cast<std::size_t>(k)] = static_cast<int>(base + i);
      }
      out_.mesh.triangles.push_back(t);
    }
  }

  const std::string& path_;
  const aiScene& scene_;
  ColladaSoup& out_;
};

// OMPL.app's scene::sceneCenter, reproduced operation for operation: vertices
// of every mesh of every node in depth-first order, each mapped by the float
// product of the node transforms (assimp's own operators), summed in float,
// divided by float(count). Reproducing the float arithmetic is what makes
// the origin OMPL.app's to the bit rather than a close double.
void ompl_center_sum(const aiScene& scene, const aiNode& node, aiMatrix4x4 transform, aiVector3D& sum,
                     std::size_t& count, int depth) {
  if (depth > 10000) return;  // Flattener already rejected such scenes
  transform *= node.mTransformation;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    if (node.mMeshes[k] >= scene.mNumMeshes) continue;
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      sum += transform * mesh.mVertices[v];
      ++count;
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    if (node.mChildren[c]) ompl_center_sum(scene, *node.mChildren[c], transform, sum, count, depth + 1);
}

int line_of(const std::string& text, std::size_t pos) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

// Whether `open` ("<p") at `at` opens that element, not a longer name ("<param").
bool opens_element(const std::string& text, std::size_t at, const std::string& open) {
  const std::size_t after = at + open.size();
  if (text.compare(at, open.size(), open) != 0 || after >= text.size()) return false;
  const char next = text[after];
  return next == '>' || next == '/' || next == ' ' || next == '\t' || next == '\n' || next == '\r';
}

// The count attribute of an element's opening tag text, if it has one.
// `tag_text` lies inside a NUL-terminated text and is followed there by the
// tag's '>', where std::atoll stops as it would at the view's end.
std::optional<long long> count_attribute(std::string_view tag_text) {
  const std::size_t c = tag_text.find(" count=\"");
  if (c == std::string_view::npos) return std::nullopt;
  return std::atoll(tag_text.data() + c + 8);
}

// Whitespace-separated tokens in text[begin, end), as a C-locale stream reads them.
long long count_tokens(const std::string& text, std::size_t begin, std::size_t end) {
  long long tokens = 0;
  bool in_token = false;
  for (std::size_t i = begin; i < end; ++i) {
    const char c = text[i];
    const bool space = c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
    if (!space && !in_token) ++tokens;
    in_token = !space;
  }
  return tokens;
}

// assimp 5.2 sizes its buffers by an <input>'s offset (its slot in each <p>
// tuple) and by count and stride attributes before it checks them against
// the data (found by the dae fuzzer: offset="01111111111" asked for 26 GB).
// Each must be a whole number; an offset below the number of <input>
// elements (a tuple has no more slots), a count or stride at most the
// file's length (each item takes at least a byte).
void check_collada_sizes(const std::string& text, const std::string& path) {
  std::size_t inputs = 0;
  for (std::size_t at = text.find("<input"); at != std::string::npos; at = text.find("<input", at + 1)) ++inputs;
  for (std::size_t open = text.find('<'); open != std::string::npos; open = text.find('<', open + 1)) {
    const std::size_t close = text.find('>', open);
    if (close == std::string::npos) break;
    const std::string_view tag(text.data() + open, close - open);  // searched alone: linear in the file
    static const std::string keys[] = {" offset=\"", " count=\"", " stride=\""};
    for (const std::string& key : keys) {
      const std::size_t ka = tag.find(key);
      if (ka == std::string_view::npos) continue;
      const std::string name = key.substr(1, key.size() - 3);
      const std::size_t kq = tag.find('"', ka + key.size());
      if (kq == std::string_view::npos) continue;
      const std::size_t a = open + ka;
      const std::string value(tag.substr(ka + key.size(), kq - ka - key.size()));
      const bool digits = !value.empty() && value.size() <= 18 &&
                          std::all_of(value.begin(), value.end(), [](char c) { return c >= '0' && c <= '9'; });
      const unsigned long long n = digits ? std::stoull(value) : 0;
      const bool offset = name == "offset";
      const unsigned long long limit = offset ? (inputs == 0 ? 0 : inputs - 1) : text.size();
      if (!digits || n > limit)
        throw InputError(std::string("COLLADA ") + name + "=\"" + value + "\" is not a whole number " +
                             (offset ? "below the number of <input> elements (" + std::to_string(inputs) + ")"
                                     : "at most the file's length (" + std::to_string(text.size()) + " bytes)"),
                         path, line_of(text, a));
    }
  }
}

// Debian's assimp 5.2 is built with its debug assertions, and aborts the
// process (found by the dae fuzzer) when a <triangles>, <polylist> or
// <polygons> element holds other than its count of primitives in <p>
// elements: one <p> for all the primitives of a <triangles> or <polylist>
// (any number when count is 0), one <p> per polygon of a <polygons>.
// assimp counts every <p> below the element (those in a <ph> too), and so
// does this check, before assimp sees the file.
void check_collada_primitive_counts(const std::string& text, const std::string& path) {
  for (const std::string name : {"triangles", "polylist", "polygons"}) {
    const std::string open = "<" + name, close_tag = "</" + name + ">";
    for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, at + 1)) {
      if (!opens_element(text, at, open)) continue;
      const std::size_t head_end = text.find('>', at);
      if (head_end == std::string::npos) return;  // malformed XML: assimp refuses it
      const long long declared = count_attribute(std::string_view(text).substr(at, head_end - at)).value_or(0);
      const bool self_closing = text[head_end - 1] == '/';
      const std::size_t end = self_closing ? head_end : text.find(close_tag, head_end);
      if (end == std::string::npos) return;
      long long lists = 0;
      for (std::size_t p = text.find("<p", head_end); p != std::string::npos && p < end; p = text.find("<p", p + 1))
        if (opens_element(text, p, "<p")) ++lists;
      const bool polygons = name == "polygons";
      const long long expected = polygons ? declared : (declared > 0 ? 1 : lists);
      if (lists != expected)
        throw InputError("COLLADA <" + name + " count=\"" + std::to_string(declared) + "\"> holds " +
                             std::to_string(lists) + " <p> index lists (expected " +
                             (polygons ? "one per polygon" : "one") + ")",
                         path, line_of(text, at));
    }
  }
}

// assimp 5.2's COLLADA parser loops forever on an index list (<p>, <vcount>,
// ...) holding anything but digits and whitespace, and XML forbids control
// characters anyway: both are rejected here, before assimp sees the file.
void check_collada_text(const std::string& path) {
  const std::string text = detail::read_all(path);
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", c);
      throw InputError(std::string("control character ") + hex + " in a COLLADA (XML) file", path, line_of(text, i));
    }
  }
  // assimp 5.2 dereferences a null pointer on a <float_array> without a
  // count attribute (found by the dae fuzzer): require it, and require it to
  // match the values listed.
  for (std::size_t at = text.find("<float_array"); at != std::string::npos; at = text.find("<float_array", at + 1)) {
    const std::size_t close = text.find('>', at);
    if (close == std::string::npos) break;
    const std::optional<long long> count = count_attribute(std::string_view(text).substr(at, close - at));
    if (!count) throw InputError("COLLADA <float_array> has no count attribute", path, line_of(text, at));
    const long long declared = *count;
    const std::size_t end = text.find('<', close + 1);
    const long long listed = count_tokens(text, close + 1, end == std::string::npos ? text.size() : end);
    if (declared != listed)
      throw InputError("COLLADA <float_array> declares count " + std::to_string(declared) + " but lists " +
                           std::to_string(listed) + " values",
                       path, line_of(text, at));
  }
  check_collada_sizes(text, path);
  check_collada_primitive_counts(text, path);
  for (const char* tag : {"p", "vcount", "v", "h", "int_array"}) {
    const std::string open = std::string("<") + tag;
    for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, at + 1)) {
      if (!opens_element(text, at, open)) continue;  // <param ...
      const std::size_t close = text.find('>', at + open.size());
      if (close == std::string::npos) break;
      if (text[close - 1] == '/') continue;  // <p/>
      const std::size_t end = text.find('<', close + 1);
      const std::size_t stop = end == std::string::npos ? text.size() : end;
      for (std::size_t i = close + 1; i < stop; ++i) {
        const char c = text[i];
        if ((c >= '0' && c <= '9') || c == ' ' || c == '\t' || c == '\n' || c == '\r') continue;
        throw InputError(std::string("COLLADA <") + tag + "> holds '" + std::string(1, c) +
                             "' (expected whitespace-separated non-negative whole numbers)",
                         path, line_of(text, i));
      }
    }
  }
}

OmplAppCenter center_of(const aiScene& scene) {
  aiVector3D sum(0.0f, 0.0f, 0.0f);
  OmplAppCenter out;
  if (scene.mRootNode) ompl_center_sum(scene, *scene.mRootNode, aiMatrix4x4(), sum, out.vertices, 0);
  if (out.vertices > 0) {
    sum /= static_cast<float>(out.vertices);
    out.center = Eigen::Vector3d(sum.x, sum.y, sum.z);
  }
  return out;
}

OmplAppCenter checked_center(const aiScene* scene, const Assimp::Importer& importer, const std::string& what) {
  if (!scene) {
    std::string why = importer.GetErrorString();
    throw InputError("assimp cannot import it as OMPL.app does: " + (why.empty() ? std::string("unknown error") : why),
                     what);
  }
  if (!scene->HasMeshes()) throw InputError("assimp finds no mesh in it (OMPL.app would refuse it)", what);
  const OmplAppCenter c = center_of(*scene);
  if (c.vertices == 0 || !c.center.allFinite())
    throw InputError("OMPL.app's robot center (assimp's vertex mean) is not finite", what);
  return c;
}

}  // namespace

OmplAppCenter ompl_app_center(const std::string& path) {
  Assimp::Importer importer;
  return checked_center(importer.ReadFile(path, kImportFlags), importer, path);
}

OmplAppCenter ompl_app_center_of_text(const std::string& text, const std::string& extension, const std::string& what) {
  Assimp::Importer importer;
  return checked_center(importer.ReadFileFromMemory(text.data(), text.size(), kImportFlags, extension.c_str()),
                        importer, what);
}

ColladaSoup read_collada(const std::string& path) {
  // The checks' copy of the text and assimp's document, several times the
  // file's size in small nodes, come from a heap of huge pages.
  std::error_code ec;
  const std::uintmax_t file_bytes = std::filesystem::file_size(path, ec);
  const HugeHeapScope heap(ec ? 0 : static_cast<std::size_t>(std::min<std::uintmax_t>(file_bytes, 1u << 30)) * 8);
  check_collada_text(path);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, kImportFlags);
  if (!scene) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "unknown assimp error";
    throw InputError("cannot import COLLADA file: " + why, path);
  }
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode)
    throw InputError("COLLADA file imported incompletely (no complete scene graph)", path);
  if (!scene->HasMeshes()) throw InputError("COLLADA file has no meshes (expected triangles)", path);

  ColladaSoup out;
  out.mesh.name = path;
  Flattener(path, *scene, out).flatten(*scene->mRootNode, Eigen::Matrix4d::Identity(), 0);
  if (out.mesh.triangles.empty())
    throw InputError(
        "COLLADA file has no triangles (" + std::to_string(out.skipped_primitives) + " line/point primitives only)",
        path);

  const OmplAppCenter center = center_of(*scene);
  if (center.vertices > 0) {
    out.ompl_vertex_mean = center.center;
    out.ompl_vertex_count = center.vertices;
    // Line and point meshes are not checked by the flattening; their
    // vertices still enter this mean.
    if (!out.ompl_vertex_mean.allFinite())
      throw InputError("COLLADA file has a non-finite vertex coordinate (in a line or point primitive)", path);
  }
  return out;
}

}  // namespace rrrt::geometry::assimp
