// assimp_fcl_load PROBLEM.cfg: the baseline of the loading benchmark
// (papers/load_bench.py). What OMPL.app does before it plans, and nothing of
// rrrt: reads the problem's robot and world with assimp (OMPL.app's import
// flags), centres the robot on the mean of its imported vertices, builds an
// FCL BVHModel<OBBRSS> for each, and checks the start and the goal with
// fcl::collide. Prints one line per pose: "start: free" or "start: collision".
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <assimp/Importer.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace {

using Model = fcl::BVHModel<fcl::OBBRSSd>;

// The [problem] section's key = value pairs (enough of OMPL.app's format).
std::map<std::string, std::string> read_cfg(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::map<std::string, std::string> kv;
  std::string line;
  auto trim = [](std::string s) {
    const auto a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
  };
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) kv.emplace(trim(line.substr(0, eq)), trim(line.substr(eq + 1)));
  }
  return kv;
}

// Every mesh of the imported scene, with node transforms, as OMPL.app's
// RigidBodyGeometry collects triangles.
void collect(const aiScene* scene, const aiNode* node, aiMatrix4x4 transform, std::vector<fcl::Vector3d>& points,
             std::vector<fcl::Triangle>& triangles) {
  transform *= node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const std::size_t base = points.size();
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = transform * mesh->mVertices[v];
      points.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f)
      if (mesh->mFaces[f].mNumIndices == 3)
        triangles.emplace_back(base + mesh->mFaces[f].mIndices[0], base + mesh->mFaces[f].mIndices[1],
                               base + mesh->mFaces[f].mIndices[2]);
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], transform, points, triangles);
}

std::shared_ptr<Model> load(const std::string& path, bool centre) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_GenNormals | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_SortByPType | aiProcess_OptimizeGraph);
  if (!scene) throw std::runtime_error(path + ": " + importer.GetErrorString());
  std::vector<fcl::Vector3d> points;
  std::vector<fcl::Triangle> triangles;
  collect(scene, scene->mRootNode, aiMatrix4x4(), points, triangles);
  importer.FreeScene();
  if (centre && !points.empty()) {
    fcl::Vector3d mean = fcl::Vector3d::Zero();
    for (const auto& p : points) mean += p;
    mean /= static_cast<double>(points.size());
    for (auto& p : points) p -= mean;
  }
  auto model = std::make_shared<Model>();
  model->beginModel();
  model->addSubModel(points, triangles);
  model->endModel();
  return model;
}

fcl::Transform3d pose(const std::map<std::string, std::string>& kv, const std::string& which) {
  auto num = [&](const std::string& key) { return std::stod(kv.at(which + "." + key)); };
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = fcl::Vector3d(num("x"), num("y"), num("z"));
  fcl::Vector3d axis(num("axis.x"), num("axis.y"), num("axis.z"));
  if (axis.norm() > 0) tf.linear() = Eigen::AngleAxisd(num("theta"), axis.normalized()).toRotationMatrix();
  return tf;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: assimp_fcl_load PROBLEM.cfg\n");
    return 2;
  }
  try {
    const std::string cfg = argv[1];
    const auto kv = read_cfg(cfg);
    const std::string dir = cfg.substr(0, cfg.find_last_of('/') + 1);
    const auto robot = load(dir + kv.at("robot"), true);
    const auto world = load(dir + kv.at("world"), false);
    for (const char* which : {"start", "goal"}) {
      fcl::CollisionRequestd request;
      fcl::CollisionResultd result;
      fcl::collide(robot.get(), pose(kv, which), world.get(), fcl::Transform3d::Identity(), request, result);
      std::printf("%s: %s\n", which, result.isCollision() ? "collision" : "free");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "assimp_fcl_load: %s\n", e.what());
    return 2;
  }
  return 0;
}
