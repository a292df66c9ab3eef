#include "render/tree_file.h"

#include "geometry/input_error.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace rrrt::render {

namespace {

const char* const kColumns[] = {"id", "parent", "tag", "time", "x", "y", "z", "qx", "qy", "qz", "qw"};
constexpr std::size_t kNumColumns = 11;

/// Fields of a line: split on commas (each field trimmed) when the line has
/// any, else on whitespace. "1,,2" keeps its empty field (a count error).
std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  if (line.find(',') != std::string::npos) {
    std::stringstream in(line);
    std::string field;
    while (std::getline(in, field, ',')) {
      const auto b = field.find_first_not_of(" \t\r");
      const auto e = field.find_last_not_of(" \t\r");
      fields.push_back(b == std::string::npos ? std::string() : field.substr(b, e - b + 1));
    }
    if (!line.empty() && line.back() == ',') fields.emplace_back();
  } else {
    std::istringstream in(line);
    std::string field;
    while (in >> field) fields.push_back(field);
  }
  return fields;
}

double parse_number(const std::string& token, const char* column, const std::string& name, int line) {
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (token.empty() || end != begin + token.size())
    throw InputError(std::string("column ") + column + ": '" + token + "' is not a number", name, line);
  if (errno == ERANGE || !std::isfinite(v))
    throw InputError(std::string("column ") + column + ": '" + token + "' is not a finite number", name, line);
  return v;
}

long long parse_integer(const std::string& token, const char* column, const std::string& name, int line) {
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(begin, &end, 10);
  if (token.empty() || end != begin + token.size() || errno == ERANGE || v < -2147483647LL || v > 2147483647LL)
    throw InputError(std::string("column ") + column + ": '" + token + "' is not an integer", name, line);
  return v;
}

void check_tree(const TreeDrawing& tree) {
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const auto& n = tree.nodes[i];
    if (n.parent < -1 || n.parent >= static_cast<int>(i))
      throw std::invalid_argument("write_tree: node " + std::to_string(i) + " has parent " + std::to_string(n.parent) +
                                  " (expected -1 or an earlier node)");
    if (!std::isfinite(n.time) || n.time < 0 || !n.pose.translation.allFinite() ||
        !n.pose.rotation.coeffs().allFinite())
      throw std::invalid_argument("write_tree: node " + std::to_string(i) + " has a non-finite value or negative time");
  }
}

}  // namespace

std::string tag_name(int tag) {
  switch (tag) {
    case kTagFreeSample: return "free";
    case kTagContact: return "contact";
    case kTagRetracted: return "retracted";
    case kTagEnhancement: return "enhancement";
    default: return "tag " + std::to_string(tag);
  }
}

TreeDrawing read_tree(std::istream& in, const std::string& name) {
  TreeDrawing tree;
  std::string line;
  int line_no = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::vector<std::string> fields = split_fields(line);
    if (!have_header) {
      bool ok = fields.size() == kNumColumns;
      for (std::size_t k = 0; ok && k < kNumColumns; ++k) ok = fields[k] == kColumns[k];
      if (!ok)
        throw InputError("expected the tree header 'id,parent,tag,time,x,y,z,qx,qy,qz,qw', found '" + line + "'", name,
                         line_no);
      have_header = true;
      continue;
    }
    if (fields.size() != kNumColumns)
      throw InputError(
          "expected 11 fields (id,parent,tag,time,x,y,z,qx,qy,qz,qw), found " + std::to_string(fields.size()), name,
          line_no);
    const long long id = parse_integer(fields[0], "id", name, line_no);
    const long long parent = parse_integer(fields[1], "parent", name, line_no);
    const long long tag = parse_integer(fields[2], "tag", name, line_no);
    const auto expected = static_cast<long long>(tree.nodes.size());
    if (id != expected)
      throw InputError("node id " + std::to_string(id) + " out of sequence (expected " + std::to_string(expected) + ")",
                       name, line_no);
    if (parent < -1 || parent >= id)
      throw InputError(
          "node " + std::to_string(id) + ": parent " + std::to_string(parent) + " is not -1 or an earlier node id",
          name, line_no);
    TreeDrawing::Node node;
    node.parent = static_cast<int>(parent);
    node.tag = static_cast<int>(tag);
    node.time = parse_number(fields[3], "time", name, line_no);
    if (node.time < 0)
      throw InputError("column time: " + fields[3] + " is negative (expected seconds >= 0)", name, line_no);
    double v[7];
    for (int k = 0; k < 7; ++k)
      v[k] = parse_number(fields[static_cast<std::size_t>(4 + k)], kColumns[4 + k], name, line_no);
    node.pose.translation = Eigen::Vector3d(v[0], v[1], v[2]);
    node.pose.rotation = Eigen::Quaterniond(v[6], v[3], v[4], v[5]);
    const double norm = node.pose.rotation.norm();
    if (std::abs(norm - 1.0) > 1e-6)
      throw InputError("quaternion (" + fields[7] + ", " + fields[8] + ", " + fields[9] + ", " + fields[10] +
                           ") has norm " + std::to_string(norm) + " (expected a unit quaternion)",
                       name, line_no);
    node.pose.rotation.normalize();
    tree.nodes.push_back(node);
  }
  if (!have_header)
    throw InputError("empty tree file (expected the header 'id,parent,tag,time,x,y,z,qx,qy,qz,qw')", name);
  return tree;
}

TreeDrawing read_tree_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot open tree file", path);
  return read_tree(in, path);
}

void write_tree(const TreeDrawing& tree, std::ostream& out) {
  check_tree(tree);
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s << std::setprecision(17);
  s << "# rrrt tree v1: one node per line; parent -1 = root; tag 0 free, 1 contact, 2 retracted, 3 enhancement\n";
  s << "id,parent,tag,time,x,y,z,qx,qy,qz,qw\n";
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const auto& n = tree.nodes[i];
    const auto& t = n.pose.translation;
    const auto& q = n.pose.rotation;
    s << i << ',' << n.parent << ',' << n.tag << ',' << n.time << ',' << t.x() << ',' << t.y() << ',' << t.z() << ','
      << q.x() << ',' << q.y() << ',' << q.z() << ',' << q.w() << '\n';
  }
  out << s.str();
}

void write_tree_file(const TreeDrawing& tree, const std::string& path) {
  check_tree(tree);
  const std::string tmp = path + ".tmp";
  bool ok = false;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (out) {
      write_tree(tree, out);
      out.flush();
      ok = static_cast<bool>(out);
    }
  }
  std::error_code ec;
  if (ok) std::filesystem::rename(tmp, path, ec);
  if (!ok || ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError("cannot write tree file", path);
  }
}

}  // namespace rrrt::render
