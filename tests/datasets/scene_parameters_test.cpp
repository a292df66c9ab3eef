// The narrowness parameters of the torus and flange generators (--clearance):
// across their range the scene stays valid (closed outward meshes, free
// start, goal and passage poses), the exact distance at each narrow passage
// is the clearance asked for (up to the faceting stated in the generator's
// header), and a narrower setting gives a narrower passage. Bad values are
// refused with the option and the value named.
#include "datasets/mesh_builders.h"
#include "datasets/scene_generator.h"
#include "geometry/collision_backend.h"
#include "geometry/input_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <regex>
#include <string>
#include <vector>

using rrrt::datasets::GeneratedScene;
using rrrt::geometry::Pose;

namespace {

GeneratedScene generate(const std::string& name, double clearance) {
  return rrrt::datasets::scene_generator(name).generate({{"clearance", clearance}});
}

// The exact distance between the robot at `pose` and the obstacles.
double exact_gap(const GeneratedScene& s, const Pose& pose) {
  const auto backend = rrrt::geometry::make_collision_backend("cgal", s.scene());
  rrrt::geometry::DistanceResult result;
  backend->distance(pose, rrrt::geometry::DistanceRequest{}, result);
  EXPECT_EQ(result.guarantee, rrrt::geometry::Guarantee::Exact);
  return result.distance;
}

// How much wider than the clearance the measured gap may be: the torus's
// rim facets leave up to 0.002 more at A's rim vertices (torus_scene.h); the
// flange's pipe vertices face the bore's facets at exactly the clearance
// (flange_scene.h), so only rounding is allowed there.
double faceting_slack(const std::string& name) { return name == "torus" ? 0.0025 : 1e-9; }

const std::vector<double> kClearances = {0.01, 0.02, 0.025, 0.05, 0.1, 0.2};

}  // namespace

TEST(SceneParameters, TorusAndFlangeStayValidAcrossTheirClearanceRange) {
  for (const std::string name : {"torus", "flange"}) {
    for (double c : kClearances) {
      const GeneratedScene s = generate(name, c);
      EXPECT_DOUBLE_EQ(s.parameters.at("clearance"), c) << name;
      std::vector<const rrrt::geometry::TriangleMesh*> meshes = {&s.robot};
      for (const auto& o : s.obstacles) meshes.push_back(&o);
      for (const auto* m : meshes) {
        const auto check = rrrt::datasets::check_mesh(*m);
        EXPECT_TRUE(check.finite) << name << " " << c << " " << m->name;
        EXPECT_TRUE(check.closed_oriented) << name << " " << c << " " << m->name;
        EXPECT_EQ(check.degenerate_triangles, 0) << name << " " << c << " " << m->name;
        EXPECT_GT(check.signed_volume, 0) << name << " " << c << " " << m->name;
      }
      const auto backend = rrrt::geometry::make_collision_backend("cgal", s.scene());
      EXPECT_FALSE(backend->in_collision(s.start)) << name << " " << c;
      EXPECT_FALSE(backend->in_collision(s.goal)) << name << " " << c;
      EXPECT_TRUE(s.bounds.contains(s.start.translation)) << name << " " << c;
      EXPECT_TRUE(s.bounds.contains(s.goal.translation)) << name << " " << c;
      ASSERT_FALSE(s.passages.empty()) << name;
      for (const auto& passage : s.passages) EXPECT_DOUBLE_EQ(passage.clearance, c) << name;
    }
  }
}

// The measured gap at every passage pose is the parameter: at least c (the
// pose is free and nothing is closer) and at most c plus the faceting.
TEST(SceneParameters, ExactGapAtEachPassageIsTheClearanceAskedFor) {
  for (const std::string name : {"torus", "flange"}) {
    for (double c : kClearances) {
      const GeneratedScene s = generate(name, c);
      for (const auto& passage : s.passages) {
        const double gap = exact_gap(s, passage.pose);
        EXPECT_GE(gap, c * (1 - 1e-9)) << name << " --clearance " << c << ": " << passage.description;
        EXPECT_LE(gap, c + faceting_slack(name)) << name << " --clearance " << c << ": " << passage.description;
      }
    }
  }
}

// Narrower setting, narrower passage: the gap grows strictly with the
// parameter, and a shift by 1.5 c into the nearest obstacle collides (the
// passage is no wider than stated) while 0.9 c does not.
TEST(SceneParameters, SmallerClearanceGivesANarrowerPassage) {
  for (const std::string name : {"torus", "flange"}) {
    double previous = 0;
    for (double c : kClearances) {
      const GeneratedScene s = generate(name, c);
      const auto backend = rrrt::geometry::make_collision_backend("cgal", s.scene());
      const auto& passage = s.passages.front();
      const double gap = exact_gap(s, passage.pose);
      EXPECT_GT(gap, previous) << name << " --clearance " << c;
      previous = gap;
      rrrt::geometry::DistanceResult closest;
      backend->distance(passage.pose, rrrt::geometry::DistanceRequest{}, closest);
      const Eigen::Vector3d toward = (closest.obstacle_point - closest.robot_point).normalized();
      Pose moved = passage.pose;
      moved.translation += 1.5 * c * toward;
      EXPECT_TRUE(backend->in_collision(moved))
          << name << " --clearance " << c << ", shift 1.5 c toward " << toward.transpose();
      moved = passage.pose;
      moved.translation += 0.9 * c * toward;
      EXPECT_FALSE(backend->in_collision(moved)) << name << " --clearance " << c << ", shift 0.9 c";
    }
  }
}

TEST(SceneParameters, BadClearanceIsRefusedNamingTheOptionAndValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const std::string name : {"torus", "flange"}) {
    for (const auto& [value, text] : std::vector<std::pair<double, std::string>>{
             {-0.05, "-0.05"}, {0, "0"}, {nan, "nan"}, {inf, "inf"}, {0.5, "0.5"}}) {
      try {
        generate(name, value);
        ADD_FAILURE() << name << ": --clearance " << text << " was accepted";
      } catch (const rrrt::InputError& e) {
        EXPECT_TRUE(std::regex_search(
            e.what(), std::regex("scene '" + name + "': --clearance " + text + " is out of range \\(expected ")))
            << e.what();
      }
    }
  }
}
