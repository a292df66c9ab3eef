#include "geometry/atomic_file.h"

#include "geometry/input_error.h"

#include <filesystem>
#include <fstream>

namespace rrrt {

void write_file_atomically(const std::string& path, const std::string& content, const std::string& what) {
  namespace fs = std::filesystem;
  const std::string tmp = path + ".tmp";
  {
    std::ofstream file(tmp, std::ios::binary | std::ios::trunc);
    if (!file) throw InputError("cannot write " + what + " (cannot create " + tmp + ")", path);
    file << content;
    file.flush();
    if (!file) {
      file.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      throw InputError("cannot write " + what + " (write failed: disk full?)", path);
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError("cannot move " + what + " into place: " + ec.message(), path);
  }
}

}  // namespace rrrt
