#include "module_api/module_list.h"

#include <sstream>

#include "core/errors.h"

namespace gfxlab {

const ModuleEntry& find_entry(const ModuleList& modules, const std::string& name) {
  std::string known;
  for (const ModuleEntry& m : modules) {
    const bool by_number = !name.empty() && name.size() <= 3 &&
                           name.find_first_not_of("0123456789") == std::string::npos &&
                           std::stoi(name) == std::stoi(m.number);
    if (by_number || name == m.folder || name == m.slug()) return m;
    known += (known.empty() ? "" : ", ") + m.number + " (" + m.slug() + ")";
  }
  throw UsageError("unknown module '" + name + "' (known: " + known + ")");
}

std::vector<std::string> module_numbers(const ModuleList& modules, const std::string& comma_list) {
  std::vector<std::string> numbers;
  std::stringstream list(comma_list);
  for (std::string item; std::getline(list, item, ',');)
    if (!item.empty()) numbers.push_back(find_entry(modules, item).number);
  return numbers;
}

std::unique_ptr<Module> ModuleEntry::make() const {
  if (!factory)
    throw UsageError("module " + number + " cannot be made here (the grader links no student code)");
  return factory(name());
}

std::vector<Check> ModuleEntry::checks() const {
  if (!make_checks)
    throw UsageError("module " + number +
                     "'s checks are not built in this program (the handout's grader "
                     "reads them from data/expected/)");
  std::vector<Check> list = make_checks(name());
  for (Check& check : list) check.folder = folder;
  return list;
}

}  // namespace gfxlab
