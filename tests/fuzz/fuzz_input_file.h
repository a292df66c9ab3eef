#pragma once
// libFuzzer targets read their input through the real file readers: the
// bytes go to a scratch file (in /dev/shm when it exists, so no disk I/O per
// input) whose name ends in the extension the reader dispatches on.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace rrrt::fuzz {

/// A folder private to this fuzzing process (removed at exit).
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path base =
        std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
    std::filesystem::path d = base / ("rrrt-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    static const std::string remove_at_exit = d.string();
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(remove_at_exit, ec);
    });
    return d;
  }();
  return dir;
}

/// Writes `size` bytes to scratch_dir()/`name` and returns its path. Aborts
/// when the file cannot be written (a broken harness, not a finding).
inline std::string write_scratch_file(const std::string& name, const unsigned char* data, std::size_t size) {
  const std::string path = (scratch_dir() / name).string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || (size > 0 && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) std::abort();
  return path;
}

}  // namespace rrrt::fuzz
