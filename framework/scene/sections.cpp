#include "scene/sections.h"

#include <stdexcept>

namespace gfxlab {

namespace {

std::map<std::string, ModuleSection>& table() {
  static std::map<std::string, ModuleSection> sections;  // made on first use: safe at static initialisation
  return sections;
}

}  // namespace

bool declare_module_section(const ModuleSection& section) {
  if (section.key.empty() || !table().emplace(section.key, section).second)
    throw std::logic_error("scene section '" + section.key + "' declared twice (or with no key)");
  return true;
}

const std::map<std::string, ModuleSection>& module_sections() {
  return table();
}

}  // namespace gfxlab
