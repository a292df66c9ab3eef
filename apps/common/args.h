#pragma once
// Option parsing shared by the front ends (the rrrt program and the Python
// module): options by name with their arity, finite numbers, output checks.
// Every failure is an InputError naming the option and the value.
#include "geometry/pose.h"

#include <map>
#include <string>
#include <vector>

namespace rrrt::app {

/// One option a command accepts: "--seed" with 1 value, "--quiet" with 0,
/// "--pose" with 7.
struct OptionSpec {
  std::string name;
  int arity = 1;
  std::string value_hint;   ///< e.g. "N", "FILE", "x y z qx qy qz qw"
  std::string help;         ///< includes the default and unit
  bool repeatable = false;  ///< may be given several times; raw() holds every value in order
};

/// Parsed command line of one sub-command. Unknown options, missing values
/// and malformed numbers throw InputError naming the option and the value.
class Args {
 public:
  Args(const std::string& command, const std::vector<OptionSpec>& specs, const std::vector<std::string>& tokens);

  bool has(const std::string& option) const { return values_.count(option) > 0; }
  const std::vector<std::string>& positional() const { return positional_; }
  /// The one positional argument `what` (e.g. "PROBLEM.cfg"); throws if absent or extra.
  std::string single_positional(const std::string& what) const;

  std::string text(const std::string& option, const std::string& fallback) const;
  /// Finite double; throws InputError for non-numbers, NaN and inf.
  double number(const std::string& option, double fallback) const;
  /// Finite double within [lo, hi].
  double number_in(const std::string& option, double fallback, double lo, double hi) const;
  long long integer(const std::string& option, long long fallback, long long lo, long long hi) const;
  /// All values of an option with arity > 1, as finite doubles.
  std::vector<double> numbers(const std::string& option) const;
  /// All raw values of an option (for arity > 1, or every use of a repeatable one).
  const std::vector<std::string>& raw(const std::string& option) const;

 private:
  std::string command_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
};

/// The 7 values of `name` (x y z qx qy qz qw) as a pose, checked as
/// path-file poses are (datasets::pose_from_values; one rule for both).
/// Throws InputError naming the option.
geometry::Pose pose_option(const Args& args, const std::string& name);

/// The extension of `path` in lower case, with its dot (".png"), or "".
std::string lowercase_extension(const std::string& path);

/// Parses a finite double from `token`; throws InputError naming `what`.
double parse_finite(const std::string& token, const std::string& what);

/// Checks, before any work, that `path` (the value of `option`) can be an
/// output file: not empty, its folder exists, and it is not a folder itself.
/// Throws InputError naming the option and the path, so that a long run
/// never ends in "cannot write" with some outputs already written.
void check_output_file(const std::string& path, const std::string& option);

}  // namespace rrrt::app
