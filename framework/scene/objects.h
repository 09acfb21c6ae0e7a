#pragma once
// The 3D sections of a scene: `objects` (meshes with a model transform and vertex colours) and
// `camera`, parsed for the modules that draw them (format: data/scenes/README.md).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "image/image.h"
#include "scene/camera.h"
#include "scene/lights.h"
#include "scene/mesh.h"
#include "scene/scene.h"

namespace gfxlab {

/// An axis-aligned box in world space.
struct WorldBounds {
  glm::vec3 lo{0.0f}, hi{0.0f};
};

/// One object of a scene: a mesh in object space, one colour per vertex, and its model matrix. An
/// OBJ whose faces use several materials (usemtl) gives one object per material, named
/// "NAME/MATERIAL", each with Kd as its colour and Ks, Ns and map_Kd in its material unless the
/// scene's own keys (`color`, `color_by`, `material`) say otherwise.
struct SceneObject {
  std::string name;              ///< from the file, or "objects[i]"
  Mesh mesh;                     ///< validated
  std::vector<Color> colors;     ///< one per mesh vertex
  glm::mat4 model{1.0f};         ///< object -> world: translate * rotate (X, then Y, then Z) * scale
  Material material;             ///< `material` (modules 05-07); defaults when absent
  std::string normals_computed;  ///< empty: the mesh's own normals (or none); else what was computed
  std::string file_material;     ///< the mesh file's material its faces use ("skin (head.obj:12)"), or empty
  /// What its mesh file holds that gfxlab does not use (MeshFilePart::notes): every render says
  /// them as warnings.
  std::vector<std::string> notes;
  /// The world-space box around its vertices (the model matrix applied), made once with the object
  /// (--verbose, --view fit, the nothing-in-view warning); none for no vertex.
  std::optional<WorldBounds> bounds;
};

/// Parses the scene's `objects`. Throws InputError naming the scene file, the JSON path and the bad
/// value (an unknown shape, a missing OBJ file, a bad index, a colour count that differs from the
/// vertex count, ...).
std::vector<SceneObject> scene_objects(const Scene& scene);

/// scene_objects(scene), remembered for the last few scenes (keyed by the file name and the
/// `objects` JSON), so renders that repeat (the viewer's frames, benchmarks, sweeps) do not rebuild a
/// million-triangle mesh each time. Safe to call from several threads.
std::shared_ptr<const std::vector<SceneObject>> cached_scene_objects(const Scene& scene);

/// The box around every object's (SceneObject::bounds), or none when there is no vertex.
std::optional<WorldBounds> objects_bounds(const std::vector<SceneObject>& objects);

/// "(x0, y0, z0) .. (x1, y1, z1)", for messages.
std::string bounds_text(const WorldBounds& bounds);

/// Parses the scene's `camera` (defaults: Camera{}'s, aimed at the origin); validated with
/// validate_camera. Throws InputError naming the scene file and the JSON path.
Camera scene_camera(const Scene& scene);

}  // namespace gfxlab
