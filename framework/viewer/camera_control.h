#pragma once
// Moving the camera and the lights with the mouse, as a lecturer does in front of the class: the
// orbit camera of the notes (the eye on a sphere around the target: azimuth about the scene's up,
// elevation above the ground plane, distance), pan in the view plane, dolly along the view
// direction, and a light dragged in the view plane (point, spot) or turned (directional). Plain math,
// no window and no ImGui, so the tests drive it headless. The results become a ViewOverride.

#include <cstddef>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/camera.h"
#include "scene/lights.h"
#include "scene/view.h"

namespace gfxlab::viewer {

/// One frame's mouse as the navigation reads it: from ImGui, or from a scripted drag.
struct PointerInput {
  float dx = 0, dy = 0;  ///< movement while a button is down, screen pixels (right, down)
  float wheel = 0;       ///< wheel steps, > 0 away from the user
  bool left = false, right = false, middle = false;  ///< buttons dragging
  bool shift = false, ctrl = false;                  ///< modifiers held
};

/// The eye on a sphere around `target`. Angles in degrees; elevation stays inside (-89, 89) so the
/// view direction never lines up with `up`.
struct OrbitCamera {
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};  ///< unit: the scene camera's up, the sphere's pole
  float distance = 3;              ///< eye to target, > 0
  float azimuth_degrees = 0;       ///< about `up`
  float elevation_degrees = 0;     ///< above the plane through `target` perpendicular to `up`

  /// The orbit that puts the eye where `camera` has it (eye, target and up are the camera's).
  static OrbitCamera around(const Camera& camera);
  /// The eye's position.
  glm::vec3 eye() const;
  /// Turns the eye about the target: azimuth about `up`, elevation towards it.
  void orbit(float azimuth_degrees, float elevation_degrees);
  /// Moves eye and target together in the view plane by a drag of (dx, dy) screen pixels (right, down)
  /// over a view `view_height` pixels tall, so the point at the target follows the mouse.
  void pan(const Camera& camera, float dx, float dy, float view_height);
  /// Moves the eye towards the target (steps > 0) or away: each wheel step 10% of the distance.
  void dolly(float steps);
  /// This orbit's eye and target as camera moves (the other ViewOverride fields untouched).
  void apply(ViewOverride& view) const;
};

/// Degrees of orbit per screen pixel of drag.
constexpr float kOrbitDegreesPerPixel = 0.4f;

/// `light` moved by a drag of (dx, dy) screen pixels (right, down) over a view `view_height` pixels tall
/// seen through `camera`: a point or spot light slides in the plane through it parallel to the view plane
/// (it follows the mouse at its depth); a directional light turns, azimuth about the camera's up and
/// elevation about its right axis (kOrbitDegreesPerPixel). Ambient lights give nullopt.
std::optional<LightMove> drag_light(const Light& light, std::size_t index, const Camera& camera, float dx,
                                    float dy, float view_height);

/// `preferred` when that light can be moved (not ambient), else the first one that can; nullopt when
/// none can.
std::optional<std::size_t> movable_light(const std::vector<Light>& lights, std::size_t preferred);

/// `view` with `move` in place of any earlier move of the same light.
void set_light_move(ViewOverride& view, const LightMove& move);

}  // namespace gfxlab::viewer
