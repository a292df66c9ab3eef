#include "planning/base/parameter_set.h"

#include "geometry/input_error.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace rrrt::planning {

std::string format_number(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (std::isnan(value)) return "nan";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, r.ptr);
}

namespace {

std::string range_text(const ParameterSpec& s) {
  return "[" + format_number(s.min) + ", " + format_number(s.max) + "]";
}

double parse_number(const ParameterSpec& spec, const std::string& text) {
  if (text == "inf" || text == "+inf" || text == "infinity") return std::numeric_limits<double>::infinity();
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || std::isnan(v) || std::isinf(v))
    throw InputError("parameter " + spec.name + ": '" + text + "' is not a finite number (expected a value in " +
                     range_text(spec) + (spec.unit.empty() ? "" : ", " + spec.unit) + ")");
  return v;
}

}  // namespace

void ParameterSet::declare(ParameterSpec spec, Value value) {
  if (has(spec.name)) throw std::logic_error("parameter declared twice: " + spec.name);
  specs_.push_back(std::move(spec));
  values_.push_back(std::move(value));
}

void ParameterSet::declare_real(const std::string& name, const std::string& unit, const std::string& help, double value,
                                double min, double max) {
  ParameterSpec s;
  s.name = name;
  s.type = ParameterType::Real;
  s.unit = unit;
  s.help = help;
  s.default_text = format_number(value);
  s.min = min;
  s.max = max;
  Value v;
  v.number = value;
  declare(std::move(s), v);
}

void ParameterSet::declare_auto_real(const std::string& name, const std::string& unit, const std::string& help,
                                     const std::string& auto_rule, double min, double max) {
  ParameterSpec s;
  s.name = name;
  s.type = ParameterType::Real;
  s.unit = unit;
  s.help = help;
  s.default_text = "auto";
  s.min = min;
  s.max = max;
  s.allows_auto = true;
  s.auto_rule = auto_rule;
  Value v;
  v.is_auto = true;
  declare(std::move(s), v);
}

void ParameterSet::declare_integer(const std::string& name, const std::string& unit, const std::string& help,
                                   long long value, long long min, long long max) {
  ParameterSpec s;
  s.name = name;
  s.type = ParameterType::Integer;
  s.unit = unit;
  s.help = help;
  s.default_text = std::to_string(value);
  s.min = static_cast<double>(min);
  s.max = static_cast<double>(max);
  Value v;
  v.number = static_cast<double>(value);
  declare(std::move(s), v);
}

void ParameterSet::declare_bool(const std::string& name, const std::string& help, bool value) {
  ParameterSpec s;
  s.name = name;
  s.type = ParameterType::Bool;
  s.help = help;
  s.default_text = value ? "true" : "false";
  s.min = 0;
  s.max = 1;
  Value v;
  v.number = value ? 1 : 0;
  declare(std::move(s), v);
}

void ParameterSet::declare_choice(const std::string& name, const std::string& help, const std::string& value,
                                  const std::vector<std::string>& choices) {
  ParameterSpec s;
  s.name = name;
  s.type = ParameterType::Choice;
  s.help = help;
  s.default_text = value;
  s.choices = choices;
  Value v;
  v.choice = value;
  declare(std::move(s), v);
}

void ParameterSet::allow_auto(const std::string& name, const std::string& auto_rule) {
  const std::size_t i = index(name);
  ParameterSpec& s = specs_[i];
  if (s.type != ParameterType::Real && s.type != ParameterType::Integer)
    throw std::logic_error("parameter " + name + " is not numeric");
  s.allows_auto = true;
  s.auto_rule = auto_rule;
  s.default_text = "auto";
  values_[i].is_auto = true;
  values_[i].resolved = false;
}

bool ParameterSet::has(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return true;
  return false;
}

std::size_t ParameterSet::index(const std::string& name) const {
  for (std::size_t i = 0; i < specs_.size(); ++i)
    if (specs_[i].name == name) return i;
  std::string known;
  for (const auto& s : specs_) known += (known.empty() ? "" : ", ") + s.name;
  throw InputError("unknown parameter '" + name + "' (known: " + known + ")");
}

bool ParameterSet::is_default(const std::string& name) const { return text(name) == specs_[index(name)].default_text; }

void ParameterSet::set_default(const std::string& name, const std::string& text) {
  set(name, text);
  specs_[index(name)].default_text = this->text(name);
}

void ParameterSet::set(const std::string& name, const std::string& text) {
  const std::size_t i = index(name);
  const ParameterSpec& s = specs_[i];
  Value& v = values_[i];
  if (text == "auto" && (s.type == ParameterType::Real || s.type == ParameterType::Integer)) {
    if (!s.allows_auto)
      throw InputError("parameter " + name + ": 'auto' is not accepted (expected a number in " + range_text(s) + ")");
    v.is_auto = true;
    v.resolved = false;
    return;
  }
  switch (s.type) {
    case ParameterType::Real: set_real(name, parse_number(s, text)); return;
    case ParameterType::Integer: {
      const double x = parse_number(s, text);
      if (x != std::floor(x))
        throw InputError("parameter " + name + ": '" + text + "' is not an integer (expected an integer in " +
                         range_text(s) + ")");
      if (x < s.min || x > s.max)
        throw InputError("parameter " + name + ": " + text + " is out of range (expected an integer in " +
                         range_text(s) + ")");
      v.number = x;
      v.is_auto = false;
      return;
    }
    case ParameterType::Bool: {
      if (text == "true" || text == "1" || text == "on" || text == "yes")
        v.number = 1;
      else if (text == "false" || text == "0" || text == "off" || text == "no")
        v.number = 0;
      else
        throw InputError("parameter " + name + ": '" + text + "' is not a boolean (expected true or false)");
      return;
    }
    case ParameterType::Choice: {
      for (const auto& c : s.choices)
        if (c == text) {
          v.choice = text;
          return;
        }
      std::string list;
      for (const auto& c : s.choices) list += (list.empty() ? "" : ", ") + c;
      throw InputError("parameter " + name + ": unknown value '" + text + "' (expected one of: " + list + ")");
    }
  }
}

void ParameterSet::set_real(const std::string& name, double value) {
  const std::size_t i = index(name);
  const ParameterSpec& s = specs_[i];
  if (s.type != ParameterType::Real && s.type != ParameterType::Integer)
    throw std::logic_error("parameter " + name + " is not numeric");
  if (std::isnan(value) || value < s.min || value > s.max)
    throw InputError("parameter " + name + ": " + format_number(value) + " is out of range (expected a value in " +
                     range_text(s) + (s.unit.empty() ? "" : ", " + s.unit) + ")");
  values_[i].number = value;
  values_[i].is_auto = false;
  values_[i].resolved = false;
}

bool ParameterSet::is_auto(const std::string& name) const { return values_[index(name)].is_auto; }

void ParameterSet::resolve_auto(const std::string& name, double value) {
  Value& v = values_[index(name)];
  if (!v.is_auto) throw std::logic_error("parameter " + name + " is not auto");
  v.number = value;
  v.resolved = true;
}

double ParameterSet::real(const std::string& name) const {
  const Value& v = values_[index(name)];
  if (v.is_auto && !v.resolved) throw std::logic_error("parameter " + name + " is auto and not resolved yet");
  return v.number;
}

long long ParameterSet::integer(const std::string& name) const { return static_cast<long long>(real(name)); }

bool ParameterSet::flag(const std::string& name) const { return values_[index(name)].number != 0; }

const std::string& ParameterSet::choice(const std::string& name) const { return values_[index(name)].choice; }

std::string ParameterSet::text(const std::string& name) const {
  const std::size_t i = index(name);
  const ParameterSpec& s = specs_[i];
  const Value& v = values_[i];
  switch (s.type) {
    case ParameterType::Real: return v.is_auto && !v.resolved ? "auto" : format_number(v.number);
    case ParameterType::Integer:
      return v.is_auto && !v.resolved ? "auto" : std::to_string(static_cast<long long>(v.number));
    case ParameterType::Bool: return v.number != 0 ? "true" : "false";
    case ParameterType::Choice: return v.choice;
  }
  return {};
}

std::vector<Setting> ParameterSet::snapshot() const {
  std::vector<Setting> out;
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    Setting s;
    s.name = specs_[i].name;
    s.value = text(s.name);
    s.unit = specs_[i].unit;
    if (values_[i].is_auto) s.note = "auto: " + specs_[i].auto_rule;
    out.push_back(std::move(s));
  }
  return out;
}

std::string ParameterSet::summary() const {
  std::string out;
  for (const auto& s : snapshot()) out += (out.empty() ? "" : " ") + s.name + "=" + s.value;
  return out;
}

}  // namespace rrrt::planning
