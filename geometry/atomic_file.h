#pragma once
// Writing output files so that a failure leaves nothing half-written.
#include <string>

namespace rrrt {

/// Writes `content` to `path` through a temporary file (`path`.tmp) renamed
/// into place, so readers see the old file or the whole new one, never a
/// partial one. On failure the temporary file is removed and InputError
/// names the path and `what` ("mesh file", "path file", ...).
void write_file_atomically(const std::string& path, const std::string& content, const std::string& what);

}  // namespace rrrt
