// libFuzzer target: datasets::read_path, then write_path and read_path again.
// A finding is a crash, a hang, an exception other than InputError, an
// accepted pose that is not finite or not a unit rotation, or a round trip
// that changes the number of poses or a position (17 digits read back
// exactly).
#include "fuzz_input_file.h"

#include "datasets/path_file.h"
#include "geometry/input_error.h"

#include <cmath>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const std::string path = rrrt::fuzz::write_scratch_file("input.path", data, size);
  std::vector<rrrt::geometry::Pose> poses;
  try {
    poses = rrrt::datasets::read_path(path);
  } catch (const rrrt::InputError&) {
    return 0;
  }
  if (poses.empty()) std::abort();
  for (const auto& p : poses)
    if (!p.translation.allFinite() || !p.rotation.coeffs().allFinite() || std::abs(p.rotation.norm() - 1.0) > 1e-9)
      std::abort();
  const std::string again = (rrrt::fuzz::scratch_dir() / "again.path").string();
  rrrt::datasets::write_path(poses, again);
  const std::vector<rrrt::geometry::Pose> back = rrrt::datasets::read_path(again);
  if (back.size() != poses.size()) std::abort();
  for (std::size_t i = 0; i < poses.size(); ++i)
    if (back[i].translation != poses[i].translation) std::abort();
  return 0;
}
