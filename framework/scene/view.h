#pragma once
// Moving a loaded scene's camera and lights without editing its file: the scene's named views
// (`views`), the command line's `--view`, `--eye` and `--target`, and the viewer's orbit camera and
// light handles all become one ViewOverride. The framework applies it to the scene before anything
// renders it (staged_scene), so the CPU and GL versions, the ground truth, the metrics and the
// grader all see the same camera and the same lights.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace gfxlab {

/// A light of the scene put somewhere else: its `position` (point and spot lights) and its
/// `direction` (directional and spot lights: the way the light travels, need not be unit).
struct LightMove {
  std::size_t index = 0;               ///< which light, in the order of the scene's `lights`
  std::optional<glm::vec3> position;   ///< world space
  std::optional<glm::vec3> direction;  ///< world space, non-zero
};

/// Where a render puts the camera and the lights, when not where the scene file does. Applied in
/// this order: the named view's camera keys over the file's camera, then `eye` and `target`, then
/// the light moves. Empty: the scene as loaded.
struct ViewOverride {
  std::string view;                 ///< a name from the scene's `views`; empty: the file's camera
  std::optional<glm::vec3> eye;     ///< the eye, in world space
  std::optional<glm::vec3> target;  ///< the point looked at, in world space
  std::vector<LightMove> lights;    ///< lights moved, at most one entry per light

  /// True when nothing is overridden.
  bool empty() const;
  /// One line for --verbose, e.g. "view \"top\", eye (1, 2, 3), light 0 at (0, 4, 0)".
  std::string describe() const;
};

/// The view every 3D scene has without naming it (unless its `views` names one so): the camera
/// moved back along its view direction to frame every object (--view fit, the viewer's F key).
inline constexpr const char* kFitView = "fit";

/// The names of the scene's `views`, in file order (empty when it has none).
std::vector<std::string> view_names(const Scene& scene);

/// The scene with `view` applied to its `camera` and `lights` sections, and `staging` set to
/// view.describe(). Throws InputError naming the scene file when the result is not a valid camera (the
/// eye on the target, up along the view direction) or light (a zero direction), and UsageError for a
/// view the scene does not name (listing those it does), a camera override on a scene without 3D
/// objects, a light index out of range, and a position or direction the light's type does not have.
Scene staged_scene(const Scene& scene, const ViewOverride& view);

}  // namespace gfxlab
