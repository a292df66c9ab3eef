#include "common/install_layout.h"

#include <unistd.h>

#include <stdexcept>
#include <vector>

namespace rrrt::app {

std::string self_executable() {
  std::vector<char> exe(4096);
  const ssize_t n = readlink("/proc/self/exe", exe.data(), exe.size() - 1);
  if (n <= 0) throw std::runtime_error("cannot resolve /proc/self/exe");
  return std::string(exe.data(), static_cast<std::size_t>(n));
}

std::string program_folder() {
  const std::string path = self_executable();
  return path.substr(0, path.rfind('/'));
}

std::string installed_data_file(const std::string& name) {
  // RRRT_DATA_DIR: the data folder relative to the prefix ("share/rrrt").
  return program_folder() + "/../" RRRT_DATA_DIR "/" + name;
}

}  // namespace rrrt::app
