#pragma once
// The one exception type for bad input (files, values, options).
#include <stdexcept>
#include <string>

namespace rrrt {

/// Thrown for bad input: a missing or malformed file, a bad value, an unknown
/// option. what() reads "FILE:LINE: MESSAGE" (line omitted when 0, file when
/// empty), naming what was found and what was expected. The apps print it and
/// exit with status 2; planning outcomes are statuses, never this exception.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message, const std::string& file = {}, int line = 0)
      : std::runtime_error(format(message, file, line)), file_(file), line_(line) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  static std::string format(const std::string& message, const std::string& file, int line) {
    std::string out;
    if (!file.empty()) {
      out += file;
      if (line > 0) out += ":" + std::to_string(line);
      out += ": ";
    }
    return out + message;
  }
  std::string file_;
  int line_;
};

}  // namespace rrrt
