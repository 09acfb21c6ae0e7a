#include "viewer/gizmos.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec4.hpp>

#include "scene/objects.h"

namespace gfxlab::viewer {

namespace {

constexpr float kArrowWorldLength = 0.5f;  // a direction is drawn as this long a segment in world space
constexpr float kDirectionalScreenLength = 60;

/// The screen point of world point `p`, or nullopt when it is behind the eye.
std::optional<ImVec2> to_screen(const glm::mat4& view_projection, glm::vec3 p,
                                const ImagePlacement& placement, int width, int height) {
  const glm::vec4 clip = view_projection * glm::vec4(p, 1.0f);
  if (!(clip.w > 1e-6f)) return std::nullopt;
  const glm::vec3 window = project_to_window(view_projection, p, width, height);
  const auto [sx, sy] = image_to_screen(placement, height, window.x, window.y);
  return ImVec2(sx, sy);
}

void arrow(ImDrawList& list, ImVec2 from, ImVec2 to, ImU32 colour) {
  list.AddLine(from, to, colour, 2.0f);
  const float dx = to.x - from.x, dy = to.y - from.y;
  const float length = std::max(1.0f, std::sqrt(dx * dx + dy * dy));
  const float ux = dx / length, uy = dy / length;
  list.AddTriangleFilled(to, ImVec2(to.x - 10 * ux + 5 * uy, to.y - 10 * uy - 5 * ux),
                         ImVec2(to.x - 10 * ux - 5 * uy, to.y - 10 * uy + 5 * ux), colour);
}

}  // namespace

void draw_light_gizmos(ImDrawList& list, const ImagePlacement& placement, int width, int height,
                       const ViewerSession& session, std::size_t selected) {
  const Scene& scene = session.scene();
  if (!scene.needs().depth || !scene.needs().lights) return;
  std::vector<Light> lights;
  Camera camera;
  try {
    lights = scene_lights(scene);
    camera = scene_camera(scene);
  } catch (const std::exception&) {
    return;  // the render reports the error
  }
  const glm::mat4 vp = camera.view_projection(static_cast<float>(width) / static_cast<float>(height));
  const ScreenRect& pane = placement.pane;
  list.PushClipRect(ImVec2(pane.x, pane.y), ImVec2(pane.x + pane.width, pane.y + pane.height), true);
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const Light& light = lights[i];
    const bool chosen = i == selected;
    const ImU32 colour = chosen ? IM_COL32(255, 220, 60, 255) : IM_COL32(230, 230, 230, 200);
    const std::string label = light.name + (chosen ? " (Shift-drag)" : "");
    if (light.type == LightType::Point || light.type == LightType::Spot) {
      const auto at = to_screen(vp, light.position, placement, width, height);
      if (!at) continue;
      list.AddCircleFilled(*at, chosen ? 8.0f : 6.0f, colour);
      list.AddCircle(*at, chosen ? 11.0f : 9.0f, IM_COL32(0, 0, 0, 255), 0, 2.0f);
      list.AddText(ImVec2(at->x + 12, at->y - 8), colour, label.c_str());
      if (light.type == LightType::Spot)
        if (const auto tip =
                to_screen(vp, light.position + kArrowWorldLength * light.direction, placement, width, height))
          arrow(list, *at, *tip, colour);
    } else if (light.type == LightType::Directional) {
      // From the image's top-right corner, the light's travel projected onto the screen.
      const glm::vec3 eye_direction = glm::mat3(camera.view()) * light.direction;
      const glm::vec2 flat(eye_direction.x, -eye_direction.y);
      const float length = glm::length(flat);
      const glm::vec2 on_screen = length > 1e-4f ? flat / length : glm::vec2(0, 1);
      const ImVec2 from(std::min(placement.image.x + placement.image.width, pane.x + pane.width) - 90,
                        std::max(placement.image.y, pane.y) + 30);
      const ImVec2 to(from.x + kDirectionalScreenLength * on_screen.x * std::max(0.2f, length),
                      from.y + kDirectionalScreenLength * on_screen.y * std::max(0.2f, length));
      arrow(list, from, to, colour);
      list.AddText(ImVec2(from.x - 20, from.y - 22), colour, label.c_str());
    }
  }
  list.PopClipRect();
}

}  // namespace gfxlab::viewer
