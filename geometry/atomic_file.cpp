#include "geometry/atomic_file.h"

#include "geometry/input_error.h"

#include <unistd.h>

#include <filesystem>

namespace rrrt {

AtomicFile::AtomicFile(const std::string& path, const std::string& what, bool per_process)
    : path_(path),
      tmp_(per_process ? path + "." + std::to_string(::getpid()) + ".tmp" : path + ".tmp"),
      what_(what),
      file_(tmp_, std::ios::binary | std::ios::trunc) {
  if (!file_) throw InputError("cannot write " + what + " (cannot create " + tmp_ + ")", path);
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  file_.close();
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

void AtomicFile::commit() {
  file_.flush();
  if (!file_) throw InputError("cannot write " + what_ + " (write failed: disk full?)", path_);
  file_.close();
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) throw InputError("cannot move " + what_ + " into place: " + ec.message(), path_);
  committed_ = true;
}

void write_file_atomically(const std::string& path, const std::string& content, const std::string& what) {
  AtomicFile file(path, what);
  file.stream() << content;
  file.commit();
}

}  // namespace rrrt
