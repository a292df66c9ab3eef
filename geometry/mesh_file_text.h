#pragma once
// Mesh files as text, for the structural checks (mesh_file_checks.h): the
// whole file, its whitespace-separated tokens, numbers as CGAL's readers
// accept them, and tokens quoted for error messages. Internal to geometry/.
#include <string>
#include <vector>

namespace rrrt::geometry::detail {

/// The file's bytes; throws InputError when it cannot be opened or read.
std::string read_all(const std::string& path);

/// The whitespace-separated tokens of `s`.
std::vector<std::string> split(const std::string& s);

/// A decimal number as C++ streams read it (no hex, no inf/nan words), finite
/// after conversion: what CGAL's readers accept, minus overflow.
bool parse_finite(const std::string& token, double& value);

/// A decimal integer (optional sign) that fits in a long long.
bool parse_integer(const std::string& token, long long& value);

/// `s` in single quotes, cut after 40 characters, for error messages.
std::string quoted(const std::string& s);

}  // namespace rrrt::geometry::detail
