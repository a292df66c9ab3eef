#include "common/args.h"

#include "datasets/path_file.h"
#include "geometry/input_error.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace rrrt::app {

namespace {
std::string format_number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", x);
  return buffer;
}
}  // namespace

double parse_finite(const std::string& token, const std::string& what) {
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(begin, &end);
  if (token.empty() || end != begin + token.size() || errno == ERANGE)
    throw InputError(what + ": '" + token + "' is not a number");
  if (!std::isfinite(value)) throw InputError(what + ": '" + token + "' is not a finite number");
  return value;
}

Args::Args(const std::string& command, const std::vector<OptionSpec>& specs, const std::vector<std::string>& tokens)
    : command_(command) {
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& token = tokens[i];
    if (token.size() < 2 || token.compare(0, 2, "--") != 0 || token == "--") {
      positional_.push_back(token);
      continue;
    }
    auto spec = std::find_if(specs.begin(), specs.end(), [&](const OptionSpec& s) { return s.name == token; });
    if (spec == specs.end()) {
      std::string known;
      for (const auto& s : specs) known += (known.empty() ? "" : ", ") + s.name;
      throw InputError("unknown option '" + token + "' (expected one of: " + known + ")");
    }
    if (values_.count(token) && !spec->repeatable) throw InputError("option " + token + " given twice");
    std::vector<std::string>& values = values_[token];
    for (int k = 0; k < spec->arity; ++k) {
      if (i + 1 >= tokens.size())
        throw InputError("option " + token + " expects " + std::to_string(spec->arity) +
                         " value(s): " + spec->value_hint);
      values.push_back(tokens[++i]);
    }
  }
}

std::string Args::single_positional(const std::string& what) const {
  if (positional_.empty()) throw InputError("missing argument " + what);
  if (positional_.size() > 1)
    throw InputError("unexpected argument '" + positional_[1] + "' (expected only " + what + ")");
  return positional_[0];
}

const std::vector<std::string>& Args::raw(const std::string& option) const {
  static const std::vector<std::string> none;
  auto it = values_.find(option);
  return it == values_.end() ? none : it->second;
}

std::string Args::text(const std::string& option, const std::string& fallback) const {
  const auto& v = raw(option);
  return v.empty() ? fallback : v.front();
}

double Args::number(const std::string& option, double fallback) const {
  const auto& v = raw(option);
  return v.empty() ? fallback : parse_finite(v.front(), option);
}

double Args::number_in(const std::string& option, double fallback, double lo, double hi) const {
  const double value = number(option, fallback);
  if (value < lo || value > hi)
    throw InputError(option + ": " + text(option, "") + " is out of range (expected " + format_number(lo) + " to " +
                     format_number(hi) + ")");
  return value;
}

long long Args::integer(const std::string& option, long long fallback, long long lo, long long hi) const {
  const auto& v = raw(option);
  if (v.empty()) return fallback;
  const std::string& token = v.front();
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(token.c_str(), &end, 10);
  if (token.empty() || end != token.c_str() + token.size() || errno == ERANGE)
    throw InputError(option + ": '" + token + "' is not a whole number");
  if (value < lo || value > hi)
    throw InputError(option + ": " + token + " is out of range (expected " + format_number(lo) + " to " +
                     format_number(hi) + ")");
  return value;
}

std::vector<double> Args::numbers(const std::string& option) const {
  std::vector<double> out;
  for (const auto& token : raw(option)) out.push_back(parse_finite(token, option));
  return out;
}

void check_output_file(const std::string& path, const std::string& option) {
  if (path.empty()) throw InputError(option + ": empty file name");
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError(option + ": directory '" + dir.string() + "' does not exist", path);
  if (std::filesystem::is_directory(path, ec)) throw InputError(option + ": is a directory", path);
}

std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

geometry::Pose pose_option(const Args& args, const std::string& name) {
  const auto v = args.numbers(name);
  std::array<double, 7> values{};
  std::copy(v.begin(), v.end(), values.begin());
  try {
    return datasets::pose_from_values(values);
  } catch (const InputError& e) {
    throw InputError(name + ": " + e.what());
  }
}

}  // namespace rrrt::app
