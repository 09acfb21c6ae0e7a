#pragma once
// The sections of a scene file that one module reads (module 09's `ray_tracing`, module 10's
// `simulation`, ...). The module that reads a section declares it; the scene layer, which names no
// module, then accepts the key, keeps its value for that module (Scene::section) and says in
// --verbose what it makes the scene need. A new module's section needs no edit here.

#include <map>
#include <string>

namespace gfxlab {

/// A section a module reads: its key in the file, and what it makes the scene need.
struct ModuleSection {
  std::string key;        ///< "ray_tracing"
  std::string need;       ///< as SceneNeeds::describe names it: "ray tracing primitives"
  bool draws_3d = false;  ///< it makes 3D objects to draw: a depth buffer and test (SceneNeeds::depth)
};

/// Declares `section` and returns true, so that the module's scene.cpp declares its own at static
/// initialisation (`[[maybe_unused]] const bool kDeclared = declare_module_section({...});`). Throws
/// std::logic_error when a module declared the key already, or it is one of the scene's own keys.
bool declare_module_section(const ModuleSection& section);

/// Every declared section, by key.
const std::map<std::string, ModuleSection>& module_sections();

}  // namespace gfxlab
