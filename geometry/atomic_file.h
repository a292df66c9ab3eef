#pragma once
// Writing output files so that a failure leaves nothing half-written.
#include <fstream>
#include <string>

namespace rrrt {

/// Writes `content` to `path` through a temporary file (`path`.tmp) renamed
/// into place, so readers see the old file or the whole new one, never a
/// partial one. On failure the temporary file is removed and InputError
/// names the path and `what` ("mesh file", "path file", ...).
void write_file_atomically(const std::string& path, const std::string& content, const std::string& what);

/// A file written in pieces through a temporary renamed into place by
/// commit(); destroyed without commit() (an error, an exception), the
/// temporary is removed and `path` is untouched. With `per_process`, the
/// temporary is named for this process (`path`.PID.tmp), for files that
/// several processes may write at once (the scene cache): each renames its
/// own whole file into place.
class AtomicFile {
 public:
  AtomicFile(const std::string& path, const std::string& what, bool per_process = false);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  std::ofstream& stream() { return file_; }
  /// Flushes, checks and renames into place; throws InputError on failure.
  void commit();

 private:
  std::string path_, tmp_, what_;
  std::ofstream file_;
  bool committed_ = false;
};

}  // namespace rrrt
