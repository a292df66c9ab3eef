#pragma once
// The procedural benchmark scenes of Zhang & Manocha (ICRA 2008): a registry
// of generators (name, parameters with ranges, defaults and units), what a
// generator returns, and writing a scene to disk.
//
// The paper's meshes were never published; these scenes are rebuilt from
// its text and figures (DESIGN.md, "Benchmarks the paper uses"). Each
// generator's header (notch_scene.h, torus_scene.h, flange_scene.h,
// alpha_scene.h) documents its geometry and the clearance of its narrow
// passage.
#include "datasets/problem_file.h"
#include "geometry/mesh.h"
#include "geometry/pose.h"
#include "geometry/scene.h"

#include <Eigen/Core>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace rrrt::datasets {

/// The one clearance the paper states: the notch's per side at its robot
/// scale 0.95 ((1 - 0.95) / 2 of a corridor 1 wide). The paper gives none for
/// the torus and the flange; their generators default to this one.
constexpr double kPaperClearance = 0.025;

/// Parameter values by name ("scale", "clearance").
using SceneParams = std::map<std::string, double>;

/// One parameter a generator accepts (the CLI option is "--" + name).
struct SceneParameter {
  std::string name;
  double min_value = 0;  ///< inclusive; outside [min, max] the scene is not valid
  double max_value = 0;  ///< inclusive
  double default_value = 0;
  std::string unit;  ///< e.g. "x corridor width", "scene units"
  std::string help;  ///< one line: what it changes
};

/// The paper's Table II row for a benchmark.
struct PaperCounts {
  int robot_triangles = 0;
  int obstacle_triangles = 0;
  int obstacle_count = 0;
};

/// A robot pose on the witness path inside a narrow passage, with the proof
/// of narrowness: the pose is collision-free, and moving the robot from it
/// by any of `blocked_shifts` (world-frame translations, scene units)
/// collides.
struct NarrowPassage {
  std::string description;
  geometry::Pose pose;
  /// Clearance by construction (scene units): the smallest gap between the
  /// robot at `pose` and the obstacles, as designed (the generator's doc
  /// says how faceting changes it).
  double clearance = 0;
  std::vector<Eigen::Vector3d> blocked_shifts;
};

/// Everything one generator run produces. Units are scene units throughout
/// (the paper's, e.g. the notch corridor is 1 wide).
struct GeneratedScene {
  std::string name;
  SceneParams parameters;  ///< the values used (defaults filled in)
  /// Body frame = mesh frame, centred on OMPL.app's robot origin (the
  /// assimp vertex mean of the mesh as written, see generate()), so loading
  /// the written files with robot_origin = mean (rrrt, OMPL.app) shifts it
  /// by float rounding only.
  geometry::TriangleMesh robot;
  std::vector<geometry::TriangleMesh> obstacles;  ///< world frame, one per obstacle object of the paper
  geometry::Pose start;
  geometry::Pose goal;
  geometry::Bounds3 bounds;  ///< bounds of the robot's origin (world frame)
  /// Witness waypoints, start first and goal last; consecutive waypoints are
  /// joined by linear interpolation of the translation and slerp of the
  /// rotation (OMPL's SE(3) interpolation). Constructed by hand from the
  /// geometry; certified by the tests with the exact backend.
  std::vector<geometry::Pose> witness;
  std::vector<NarrowPassage> passages;
  /// Robot poses that must collide (e.g. the notch's false passages), with why.
  std::vector<std::pair<std::string, geometry::Pose>> blocked_poses;

  /// The robot and obstacles as a collision-backend Scene.
  geometry::Scene scene() const;
  std::size_t obstacle_triangles() const;
};

/// A registered scene generator.
struct SceneGenerator {
  std::string name;
  std::string summary;  ///< one line for `rrrt datasets list`
  std::vector<SceneParameter> parameters;
  PaperCounts paper;
  std::function<GeneratedScene(const SceneParams&)> build;  ///< receives resolved parameters

  /// Fills in defaults and checks every value: an unknown name or a value
  /// outside [min, max] (or not finite) throws InputError naming the scene,
  /// the parameter, the value and the valid range.
  SceneParams resolve(const SceneParams& given) const;
  /// resolve(), build(), then the robot is centred on its OMPL.app origin
  /// (the mean of the vertices assimp imports from it written as OBJ) with
  /// every pose moved to keep the world placement, and the bounds widened by
  /// that shift's length.
  GeneratedScene generate(const SceneParams& given = {}) const;
};

/// All generators, in a fixed order: notch, torus, flange, alpha.
const std::vector<SceneGenerator>& scene_generators();

/// The generator called `name`; InputError listing the known names otherwise.
const SceneGenerator& scene_generator(const std::string& name);

/// Paths of the files write_scene() produced.
struct SceneFiles {
  std::string problem;  ///< DIR/NAME.cfg
  std::string robot;    ///< DIR/NAME_robot.obj
  std::string world;    ///< DIR/NAME_env.obj (all obstacles in one file: their soup union)
  std::string witness;  ///< DIR/NAME-witness.path (OMPL: x y z qx qy qz qw per line)
};

/// The Problem written into NAME.cfg (mesh paths relative to the .cfg).
///
/// [rrrt] gets robot_origin = mean (OMPL.app's rule, which OMPL.app applies
/// whatever the file says; the robot is written centred on it), generator = NAME, one key per parameter, witness = the
/// path file, and narrow_clearance = the smallest passage clearance.
Problem scene_problem(const GeneratedScene& scene);

/// Writes the scene's files into `dir` (created if missing).
///
/// Nothing is left half-written: every file is written into a hidden staging
/// folder inside `dir` first and renamed into place only when all were
/// written; on failure the staging folder (and `dir`, if this call created
/// it) is removed and InputError names the folder or file and the reason.
/// Existing files of the same names are replaced. The meshes go through
/// geometry::write_mesh (OBJ, 17 digits); output is byte-for-byte
/// deterministic. The world file is the soup union of all obstacles (the
/// paper's 3 notch blocks or 2 tori become one mesh; nothing is merged).
SceneFiles write_scene(const GeneratedScene& scene, const std::string& dir);

}  // namespace rrrt::datasets
