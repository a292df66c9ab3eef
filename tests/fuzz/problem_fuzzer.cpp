// libFuzzer target: datasets::read_problem on a .cfg written beside two tiny
// valid meshes (robot.obj, world.obj), so inputs that name them get past the
// mesh checks to the pose and bounds rules. A finding is a crash, a hang,
// an exception other than InputError, or an accepted problem that breaks
// read_problem's promises (non-finite values, a non-unit rotation, min > max).
#include "fuzz_input_file.h"

#include "datasets/problem_file.h"
#include "geometry/input_error.h"

#include <cmath>
#include <cstdlib>
#include <cstring>

namespace {

void write_mesh_once(const char* name) {
  static const char kTriangle[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  rrrt::fuzz::write_scratch_file(name, reinterpret_cast<const unsigned char*>(kTriangle), std::strlen(kTriangle));
}

void check_pose(const rrrt::geometry::Pose& p) {
  if (!p.translation.allFinite() || !p.rotation.coeffs().allFinite()) std::abort();
  if (std::abs(p.rotation.norm() - 1.0) > 1e-9) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  static const bool meshes = (write_mesh_once("robot.obj"), write_mesh_once("world.obj"), true);
  (void)meshes;
  const std::string path = rrrt::fuzz::write_scratch_file("problem.cfg", data, size);
  rrrt::datasets::Problem problem;
  try {
    problem = rrrt::datasets::read_problem(path);
  } catch (const rrrt::InputError&) {
    return 0;
  }
  check_pose(problem.start);
  check_pose(problem.goal);
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(problem.bounds.min[k]) || !std::isfinite(problem.bounds.max[k]) ||
        problem.bounds.min[k] > problem.bounds.max[k])
      std::abort();
  if (problem.time_limit && !(*problem.time_limit > 0)) std::abort();
  return 0;
}
