#include "module_api/parameters.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "core/errors.h"

namespace gfxlab {

namespace {

bool parse_double(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(out);
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : "|") + item;
  return out;
}

}  // namespace

Parameter choice_parameter(const std::string& name, std::vector<std::string> choices,
                           const std::string& default_value, const std::string& description) {
  Parameter p;
  p.name = name;
  p.type = Parameter::Type::Choice;
  p.choices = std::move(choices);
  p.default_value = default_value;
  p.description = description;
  return p;
}

Parameter number_parameter(const std::string& name, Parameter::Type type, double min, double max,
                           const std::string& default_value, const std::string& description) {
  Parameter p;
  p.name = name;
  p.type = type;
  p.min = min;
  p.max = max;
  p.default_value = default_value;
  p.description = description;
  return p;
}

Parameter bool_parameter(const std::string& name, const std::string& default_value,
                         const std::string& description) {
  Parameter p;
  p.name = name;
  p.type = Parameter::Type::Bool;
  p.default_value = default_value;
  p.description = description;
  return p;
}

std::string type_name(Parameter::Type type) {
  switch (type) {
    case Parameter::Type::Choice:
      return "choice";
    case Parameter::Type::Int:
      return "int";
    case Parameter::Type::Float:
      return "float";
    case Parameter::Type::Bool:
      return "bool";
  }
  return "?";
}

ParameterValues::ParameterValues(const std::vector<Parameter>& declared) : declared_(declared) {
  for (const Parameter& p : declared_) values_[p.name] = p.default_value;
}

const Parameter& ParameterValues::find(const std::string& name) const {
  for (const Parameter& p : declared_)
    if (p.name == name) return p;
  std::string known;
  for (const Parameter& p : declared_) known += (known.empty() ? "" : ", ") + p.name;
  throw UsageError("unknown parameter '" + name + "' (this module has: " + (known.empty() ? "none" : known) +
                   ")");
}

void ParameterValues::set(const std::string& name, const std::string& value) {
  const Parameter& p = find(name);
  const std::string where = "parameter '" + name + "': ";
  switch (p.type) {
    case Parameter::Type::Choice:
      if (std::find(p.choices.begin(), p.choices.end(), value) == p.choices.end())
        throw UsageError(where + "'" + value + "' is not one of " + join(p.choices));
      break;
    case Parameter::Type::Int:
    case Parameter::Type::Float: {
      double v = 0;
      if (!parse_double(value, v)) throw UsageError(where + "'" + value + "' is not a number");
      if (p.type == Parameter::Type::Int && v != std::floor(v))
        throw UsageError(where + "'" + value + "' is not an integer");
      if (v < p.min || v > p.max)
        throw UsageError(where + value + " is outside [" + std::to_string(p.min) + ", " +
                         std::to_string(p.max) + "]");
      break;
    }
    case Parameter::Type::Bool:
      if (value != "true" && value != "false" && value != "0" && value != "1")
        throw UsageError(where + "'" + value + "' is not true/false");
      break;
  }
  values_[name] = value;
}

void ParameterValues::set_assignment(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw UsageError("--set expects name=value, got '" + assignment + "'");
  set(assignment.substr(0, eq), assignment.substr(eq + 1));
}

const std::string& ParameterValues::text(const std::string& name) const {
  find(name);
  return values_.at(name);
}

int ParameterValues::integer(const std::string& name) const {
  return static_cast<int>(number(name));
}

double ParameterValues::number(const std::string& name) const {
  return std::strtod(text(name).c_str(), nullptr);
}

bool ParameterValues::flag(const std::string& name) const {
  const std::string& v = text(name);
  return v == "true" || v == "1";
}

std::string ParameterValues::summary() const {
  std::string out;
  for (const Parameter& p : declared_) out += (out.empty() ? "" : ", ") + p.name + "=" + values_.at(p.name);
  return out;
}

}  // namespace gfxlab
