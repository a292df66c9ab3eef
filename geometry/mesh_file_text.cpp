#include "geometry/mesh_file_text.h"

#include "geometry/input_error.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

namespace rrrt::geometry::detail {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError("cannot open mesh file", path);
  // One read of the known size (a character at a time is slow on large files).
  const std::streamoff size = in.tellg();
  std::string data;
  if (size > 0) {
    data.resize(static_cast<std::size_t>(size));
    in.seekg(0);
    in.read(data.data(), size);
    data.resize(static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError("read error", path);
  char extra = 0;  // a file that grew while it was read: the rest too
  while (in.get(extra)) data.push_back(extra);
  return data;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string token;
  while (in >> token) out.push_back(token);
  return out;
}

bool parse_finite(const std::string& token, double& value) {
  if (token.empty() || token.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
  char* end = nullptr;
  value = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size() && std::isfinite(value);
}

bool parse_integer(const std::string& token, long long& value) {
  if (token.empty() || token.find_first_not_of("0123456789+-") != std::string::npos) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtoll(token.c_str(), &end, 10);
  return end == token.c_str() + token.size() && errno != ERANGE;
}

std::string quoted(const std::string& s) {
  const std::size_t limit = 40;
  return "'" + (s.size() > limit ? s.substr(0, limit) + "..." : s) + "'";
}

}  // namespace rrrt::geometry::detail
