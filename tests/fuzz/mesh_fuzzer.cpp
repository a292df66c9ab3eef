// libFuzzer target: geometry::read_mesh on one format (the extension is
// RRRT_FUZZ_MESH_EXTENSION, set per target in tests/fuzz/CMakeLists.txt).
//
// A finding is anything but "a valid soup" or InputError: a crash or
// sanitizer report, another exception, a hang (-timeout), a huge allocation
// (-rss_limit_mb), or a soup that breaks read_mesh's promises (an index out
// of range, a non-finite coordinate, no triangles). Accepted soups also go
// through mesh_stats, which mesh-info runs on whatever the reader accepts.
#include "fuzz_input_file.h"

#include "geometry/input_error.h"
#include "geometry/mesh_io.h"
#include "geometry/mesh_stats.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const std::string path = rrrt::fuzz::write_scratch_file(std::string("input") + RRRT_FUZZ_MESH_EXTENSION, data, size);
  rrrt::geometry::TriangleMesh mesh;
  try {
    mesh = rrrt::geometry::read_mesh(path);
  } catch (const rrrt::InputError&) {
    return 0;  // rejected with a message: the documented outcome
  }
  if (mesh.triangles.empty()) std::abort();
  const int nv = static_cast<int>(mesh.vertices.size());
  for (const auto& v : mesh.vertices)
    if (!v.allFinite()) std::abort();
  for (const auto& t : mesh.triangles)
    for (int k : t)
      if (k < 0 || k >= nv) std::abort();
  (void)rrrt::geometry::mesh_stats(mesh);
  return 0;
}
