#pragma once
// Module parameters: declared once in ModuleInfo, set from the command line (`--set name=value`),
// the viewer's widgets, or a sweep.

#include <map>
#include <string>
#include <vector>

namespace gfxlab {

/// A declared parameter: its name, type, range or choices, and default.
struct Parameter {
  enum class Type { Choice, Int, Float, Bool };
  std::string name;
  Type type = Type::Choice;
  std::string default_value;
  std::vector<std::string> choices;  ///< Choice only
  double min = 0, max = 0;           ///< Int and Float only (inclusive)
  std::string description;
};

/// A Choice parameter: `name`, its `choices`, the default (one of them) and a one-line description.
Parameter choice_parameter(const std::string& name, std::vector<std::string> choices,
                           const std::string& default_value, const std::string& description);

/// An Int or Float parameter: `name`, its inclusive range, the default and a one-line description.
Parameter number_parameter(const std::string& name, Parameter::Type type, double min, double max,
                           const std::string& default_value, const std::string& description);

/// A Bool parameter: `name`, the default ("true" or "false") and a one-line description.
Parameter bool_parameter(const std::string& name, const std::string& default_value,
                         const std::string& description);

/// "choice", "int", "float" or "bool".
std::string type_name(Parameter::Type type);

/// The values of a module's parameters; every declared parameter has one.
class ParameterValues {
 public:
  /// Every parameter at its default.
  explicit ParameterValues(const std::vector<Parameter>& declared);

  /// Sets `name` to `value` after checking both against the declaration; throws UsageError naming
  /// the parameter (unknown name, value not a number, outside the range, not one of the choices).
  void set(const std::string& name, const std::string& value);
  /// Parses and applies "name=value".
  void set_assignment(const std::string& assignment);

  const std::string& text(const std::string& name) const;
  int integer(const std::string& name) const;
  double number(const std::string& name) const;
  bool flag(const std::string& name) const;
  /// "name=value, ..." in declaration order, for logs and reports.
  std::string summary() const;
  const std::vector<Parameter>& declared() const { return declared_; }

 private:
  const Parameter& find(const std::string& name) const;
  std::vector<Parameter> declared_;
  std::map<std::string, std::string> values_;
};

}  // namespace gfxlab
