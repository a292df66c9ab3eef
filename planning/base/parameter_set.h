#pragma once
// Planner parameters, declared once with name, unit, default and range, so
// `--help`, settings snapshots and benchmark rows all print the same thing.
#include <string>
#include <vector>

namespace rrrt::planning {

enum class ParameterType { Real, Integer, Bool, Choice };

/// One declared parameter.
struct ParameterSpec {
  std::string name;  ///< snake_case, e.g. "goal_bias"
  ParameterType type = ParameterType::Real;
  std::string unit;          ///< e.g. "DISP (scene units)", "probability", "" for none
  std::string help;          ///< one line
  std::string default_text;  ///< as printed: "0.05", "inf", "true", "auto", "standard"
  double min = 0;            ///< Real/Integer: inclusive range
  double max = 0;
  std::vector<std::string> choices;  ///< Choice: the accepted values
  /// Real (or Integer after allow_auto): "auto" is accepted and means "the planner chooses in setup()";
  /// auto_rule says how (e.g. "1% of the position bounds' largest extent").
  bool allows_auto = false;
  std::string auto_rule;
};

/// A parameter value as recorded with a result: the value actually used.
struct Setting {
  std::string name;
  std::string value;  ///< parseable: a number ("inf" allowed), true/false, or a choice
  std::string unit;
  std::string note;  ///< e.g. "auto: 1% of the position bounds' largest extent"
};

/// Declared parameters and their current values.
///
/// Setting an undeclared name, a malformed or non-finite number (except "inf"
/// where the range allows it), a value out of range or an unknown choice
/// throws InputError naming the parameter, the value and what was expected.
class ParameterSet {
 public:
  void declare_real(const std::string& name, const std::string& unit, const std::string& help, double value, double min,
                    double max);
  /// A Real whose default is "auto" (resolved by the planner in setup()).
  void declare_auto_real(const std::string& name, const std::string& unit, const std::string& help,
                         const std::string& auto_rule, double min, double max);
  void declare_integer(const std::string& name, const std::string& unit, const std::string& help, long long value,
                       long long min, long long max);
  void declare_bool(const std::string& name, const std::string& help, bool value);
  void declare_choice(const std::string& name, const std::string& help, const std::string& value,
                      const std::vector<std::string>& choices);
  /// Makes a declared Real or Integer default to "auto" under `auto_rule`
  /// (a planner that wraps others: "auto" lets each keep its own value).
  void allow_auto(const std::string& name, const std::string& auto_rule);

  bool has(const std::string& name) const;
  /// Parses `text` by the parameter's type ("auto" where allows_auto).
  void set(const std::string& name, const std::string& text);
  void set_real(const std::string& name, double value);
  /// Sets the value (as set()) and makes it the parameter's default: for a
  /// planner that is another one with other defaults.
  void set_default(const std::string& name, const std::string& text);

  /// True when the parameter is "auto" (whether or not resolve_auto gave it
  /// a value since): the planner must (re)compute it in setup().
  bool is_auto(const std::string& name) const;
  /// True when the value is the parameter's default (as text: what the user
  /// has not changed, or set to the default again).
  bool is_default(const std::string& name) const;
  /// Records the value an auto real resolved to (the snapshot writes that
  /// value with the note "auto: RULE").
  void resolve_auto(const std::string& name, double value);

  double real(const std::string& name) const;        ///< throws std::logic_error for an unresolved auto
  long long integer(const std::string& name) const;  ///< throws std::logic_error for an unresolved auto
  bool flag(const std::string& name) const;
  const std::string& choice(const std::string& name) const;
  /// The current value as text (what snapshot() writes).
  std::string text(const std::string& name) const;

  const std::vector<ParameterSpec>& specs() const { return specs_; }
  /// Every parameter with its current value, in declaration order.
  std::vector<Setting> snapshot() const;
  /// "name=value name=value ..." (for one-line logs).
  std::string summary() const;

 private:
  struct Value {
    double number = 0;
    std::string choice;
    bool is_auto = false;
    bool resolved = false;
  };
  std::size_t index(const std::string& name) const;
  void declare(ParameterSpec spec, Value value);
  std::vector<ParameterSpec> specs_;
  std::vector<Value> values_;
};

/// Shortest text that reads back as the same double ("inf" for infinity).
std::string format_number(double value);

}  // namespace rrrt::planning
