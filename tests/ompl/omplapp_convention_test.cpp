// Every generated scene loads the same in an OMPL.app-convention program as
// in rrrt. The loader here is written apart from rrrt's (only the .cfg and
// .path parsing is shared): assimp with OMPL.app's import flags, the robot
// re-centred on the float mean of the vertices assimp returns, FCL
// (BVHModel<OBBRSS>) as the state validity checker, OMPL's SE(3) space and
// its discrete motion check at OMPL's default resolution (0.01 of the
// space's maximum extent) and 10x finer.
#include "datasets/path_file.h"
#include "datasets/problem_file.h"
#include "datasets/problem_scene.h"
#include "datasets/scene_generator.h"
#include "geometry/collision_backend.h"
#include "geometry/disp.h"
#include "planning/certification/path_certification.h"
#include "planning/ompl/ompl_bridge.h"
#include "planning/space/se3_space.h"
#include "support/scratch_dir.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/collision.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/util/Console.h>
#include <assimp/Importer.hpp>

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

namespace {

namespace ob = ompl::base;
using Model = fcl::BVHModel<fcl::OBBRSSd>;

constexpr unsigned kOmplAppFlags = aiProcess_GenNormals | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                   aiProcess_SortByPType | aiProcess_OptimizeGraph;

// Vertices (every mesh of every node, in scene-graph order) and triangle
// corners of an imported scene, world frame, in assimp's float arithmetic.
void walk(const aiScene& scene, const aiNode& node, aiMatrix4x4 transform, std::vector<aiVector3D>& vertices,
          std::vector<aiVector3D>& corners) {
  transform *= node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) vertices.push_back(transform * mesh.mVertices[v]);
    for (unsigned f = 0; f < mesh.mNumFaces; ++f)
      if (mesh.mFaces[f].mNumIndices == 3)
        for (int k = 0; k < 3; ++k) corners.push_back(transform * mesh.mVertices[mesh.mFaces[f].mIndices[k]]);
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) walk(scene, *node.mChildren[c], transform, vertices, corners);
}

struct Imported {
  aiVector3D center;                // float mean of `vertices`
  std::vector<aiVector3D> corners;  // three per triangle
  double size = 0;                  // bounding-box diagonal
};

Imported import(const std::string& path) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, kOmplAppFlags);
  Imported out;
  if (!scene || !scene->mRootNode) {
    ADD_FAILURE() << "assimp cannot import " << path << ": " << importer.GetErrorString();
    return out;
  }
  std::vector<aiVector3D> vertices;
  walk(*scene, *scene->mRootNode, aiMatrix4x4(), vertices, out.corners);
  out.center = aiVector3D(0, 0, 0);
  for (const auto& v : vertices) out.center += v;
  out.center /= static_cast<float>(vertices.size());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const auto& v : vertices) {
    lo = lo.cwiseMin(Eigen::Vector3d(v.x, v.y, v.z));
    hi = hi.cwiseMax(Eigen::Vector3d(v.x, v.y, v.z));
  }
  out.size = (hi - lo).norm();
  return out;
}

std::shared_ptr<Model> fcl_model(const std::vector<aiVector3D>& corners, const aiVector3D& shift) {
  auto model = std::make_shared<Model>();
  model->beginModel();
  for (std::size_t i = 0; i + 2 < corners.size(); i += 3) {
    const aiVector3D a = corners[i] - shift, b = corners[i + 1] - shift, c = corners[i + 2] - shift;
    model->addTriangle(fcl::Vector3d(a.x, a.y, a.z), fcl::Vector3d(b.x, b.y, b.z), fcl::Vector3d(c.x, c.y, c.z));
  }
  model->endModel();
  return model;
}

// The OMPL.app view of one problem.
class OmplAppWorld {
 public:
  explicit OmplAppWorld(const rrrt::datasets::Problem& problem) {
    robot_ = import(problem.robot_mesh);
    const Imported world = import(problem.world_mesh);
    robot_model_ = fcl_model(robot_.corners, robot_.center);
    world_model_ = fcl_model(world.corners, aiVector3D(0, 0, 0));
    si_ = std::make_shared<ob::SpaceInformation>(rrrt::ompl_bridge::make_se3_space(problem.bounds));
    si_->setStateValidityChecker([this](const ob::State* s) { return valid(s); });
    si_->setup();  // OMPL's defaults: DiscreteMotionValidator, resolution 0.01
  }

  Eigen::Vector3d robot_origin() const { return {robot_.center.x, robot_.center.y, robot_.center.z}; }
  double robot_size() const { return robot_.size; }
  const ob::SpaceInformationPtr& si() const { return si_; }

  bool valid(const ob::State* state) const {
    const auto* s = state->as<ob::SE3StateSpace::StateType>();
    const auto& r = s->rotation();
    const fcl::Transform3d pose =
        fcl::Translation3d(s->getX(), s->getY(), s->getZ()) * fcl::Quaterniond(r.w, r.x, r.y, r.z).normalized();
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    return fcl::collide(robot_model_.get(), pose, world_model_.get(), fcl::Transform3d::Identity(), request, result) ==
               0 &&
           si_->satisfiesBounds(state);
  }

  bool valid(const rrrt::geometry::Pose& pose) const {
    ob::ScopedState<> s(si_->getStateSpace());
    rrrt::ompl_bridge::to_state(pose, s.get());
    return valid(s.get());
  }

  // Invalid states among those OMPL's discrete motion check visits on the
  // path (both ends of every segment and validSegmentCount x `finer` steps
  // between them), and how many were checked.
  std::pair<int, int> invalid_states(const std::vector<rrrt::geometry::Pose>& path, int finer) const {
    ob::ScopedState<> a(si_->getStateSpace()), b(si_->getStateSpace()), x(si_->getStateSpace());
    int invalid = 0, checked = 0;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      rrrt::ompl_bridge::to_state(path[i], a.get());
      rrrt::ompl_bridge::to_state(path[i + 1], b.get());
      const unsigned n = si_->getStateSpace()->validSegmentCount(a.get(), b.get()) * static_cast<unsigned>(finer);
      for (unsigned k = i == 0 ? 0 : 1; k <= n; ++k) {
        si_->getStateSpace()->interpolate(a.get(), b.get(), static_cast<double>(k) / n, x.get());
        ++checked;
        invalid += valid(x.get()) ? 0 : 1;
      }
    }
    return {invalid, checked};
  }

 private:
  Imported robot_;
  std::shared_ptr<Model> robot_model_, world_model_;
  ob::SpaceInformationPtr si_;
};

struct SceneCase {
  std::string name;
  rrrt::datasets::SceneParams params;
};

std::vector<SceneCase> every_generated_scene() {
  std::vector<SceneCase> cases;
  for (double scale : {0.80, 0.85, 0.90, 0.91, 0.92, 0.93, 0.94, 0.95}) cases.push_back({"notch", {{"scale", scale}}});
  for (const char* name : {"torus", "flange", "alpha"}) cases.push_back({name, {}});
  return cases;
}

}  // namespace

TEST(OmplAppConvention, GeneratedScenesLoadTheSameAsInRrrt) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  rrrt::test::ScratchDir dir("rrrt_omplapp_convention");
  for (const SceneCase& c : every_generated_scene()) {
    const std::string label = c.name + (c.params.empty() ? "" : " scale " + std::to_string(c.params.at("scale")));
    SCOPED_TRACE(label);
    const auto scene = rrrt::datasets::scene_generator(c.name).generate(c.params);
    const auto files = rrrt::datasets::write_scene(scene, (dir.path() / label).string());
    const auto problem = rrrt::datasets::read_problem(files.problem);
    const auto witness = rrrt::datasets::read_path(files.witness);

    // rrrt's view: the exact backend, the witness certified.
    rrrt::datasets::SceneLoadInfo info;
    const auto loaded = rrrt::datasets::load_scene(problem, &info);
    const auto exact = rrrt::geometry::make_collision_backend("cgal", loaded);
    EXPECT_FALSE(exact->in_collision(problem.start));
    EXPECT_FALSE(exact->in_collision(problem.goal));
    const rrrt::planning::Se3Space space(problem.bounds,
                                         std::make_shared<const rrrt::geometry::DispMetric>(loaded.robot));
    rrrt::planning::PlannerStatistics stats;
    const auto cert = rrrt::planning::certify_path(space, *exact, witness, nullptr, stats);
    EXPECT_TRUE(cert.certified) << cert.verdict();

    // OMPL.app's view.
    const OmplAppWorld app(problem);
    const double tolerance = 1e-9 * app.robot_size();
    EXPECT_LE((app.robot_origin() - info.robot_origin).norm(), tolerance)
        << "OMPL.app origin " << app.robot_origin().transpose() << ", rrrt's " << info.robot_origin.transpose();
    // Written centred: re-centring moves the robot by float rounding only.
    EXPECT_LE(app.robot_origin().norm(), 1e-5 * app.robot_size()) << app.robot_origin().transpose();
    EXPECT_TRUE(app.valid(problem.start));
    EXPECT_TRUE(app.valid(problem.goal));
    for (int finer : {1, 10}) {
      const auto [invalid, checked] = app.invalid_states(witness, finer);
      EXPECT_EQ(invalid, 0) << invalid << " of " << checked << " witness states collide at " << finer
                            << "x OMPL's resolution";
    }
  }
}
