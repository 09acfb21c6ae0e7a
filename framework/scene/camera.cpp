#include "scene/camera.h"

#include <cmath>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include "core/errors.h"

namespace gfxlab {
namespace {

bool is_finite(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string describe(glm::vec3 v) {
  std::ostringstream out;
  out << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return out.str();
}

std::string describe(float f) {
  std::ostringstream out;
  out << f;
  return out.str();
}

void require_finite(glm::vec3 v, const std::string& name, const char* what) {
  if (!is_finite(v)) throw InputError(name + ": " + what + " " + describe(v) + " is not finite");
}

void require_finite(float f, const std::string& name, const char* what) {
  if (!std::isfinite(f)) throw InputError(name + ": " + what + " " + describe(f) + " is not finite");
}

}  // namespace

// The RH_NO variants spell out the conventions (right-handed, clip z in [-1, 1]) whatever GLM_FORCE_*
// macros say.
glm::mat4 Camera::view() const {
  return glm::lookAtRH(eye, target, up);
}

glm::mat4 Camera::projection_matrix(float aspect) const {
  if (!(aspect > 0.0f) || !std::isfinite(aspect)) {
    throw InputError("camera: aspect ratio " + describe(aspect) + " must be positive and finite");
  }
  if (projection == Projection::Perspective) {
    return glm::perspectiveRH_NO(glm::radians(fov_y_degrees), aspect, near_plane, far_plane);
  }
  const float half_height = 0.5f * ortho_height;
  const float half_width = half_height * aspect;
  return glm::orthoRH_NO(-half_width, half_width, -half_height, half_height, near_plane, far_plane);
}

glm::mat4 Camera::view_projection(float aspect) const {
  return projection_matrix(aspect) * view();
}

glm::mat4 Camera::reversed_projection_matrix(float aspect) const {
  if (!(aspect > 0.0f) || !std::isfinite(aspect)) {
    throw InputError("camera: aspect ratio " + describe(aspect) + " must be positive and finite");
  }
  // The ZO variants map their "near" argument to clip z = 0 and "far" to z = w; swapping the two
  // puts the near plane at depth 1 and the far plane at 0.
  if (projection == Projection::Perspective) {
    return glm::perspectiveRH_ZO(glm::radians(fov_y_degrees), aspect, far_plane, near_plane);
  }
  const float half_height = 0.5f * ortho_height;
  const float half_width = half_height * aspect;
  return glm::orthoRH_ZO(-half_width, half_width, -half_height, half_height, far_plane, near_plane);
}

glm::mat4 Camera::reversed_view_projection(float aspect) const {
  return reversed_projection_matrix(aspect) * view();
}

void validate_camera(const Camera& camera, const std::string& name) {
  require_finite(camera.eye, name, "eye");
  require_finite(camera.target, name, "target");
  require_finite(camera.up, name, "up");
  require_finite(camera.fov_y_degrees, name, "fov_y_degrees");
  require_finite(camera.ortho_height, name, "ortho_height");
  require_finite(camera.near_plane, name, "near_plane");
  require_finite(camera.far_plane, name, "far_plane");

  const glm::vec3 forward = camera.target - camera.eye;
  if (!(glm::length(forward) > 0.0f)) {
    throw InputError(name + ": eye and target are the same point " + describe(camera.eye) +
                     ", so there is no view direction");
  }
  // up must have a part perpendicular to the view direction; compare the sine of the angle between them.
  const float up_length = glm::length(camera.up);
  const float sine =
      up_length > 0.0f ? glm::length(glm::cross(glm::normalize(forward), camera.up / up_length)) : 0.0f;
  if (!(sine > 1e-6f)) {
    throw InputError(name + ": up " + describe(camera.up) + " is zero or parallel to the view direction " +
                     describe(forward));
  }
  if (!(camera.far_plane > camera.near_plane)) {
    throw InputError(name + ": far_plane " + describe(camera.far_plane) +
                     " must be greater than near_plane " + describe(camera.near_plane));
  }
  if (camera.projection == Camera::Projection::Perspective) {
    if (!(camera.near_plane > 0.0f)) {
      throw InputError(name + ": near_plane " + describe(camera.near_plane) +
                       " must be positive for a perspective camera");
    }
    if (!(camera.fov_y_degrees > 0.0f && camera.fov_y_degrees < 180.0f)) {
      throw InputError(name + ": fov_y_degrees " + describe(camera.fov_y_degrees) + " must be in (0, 180)");
    }
  } else if (!(camera.ortho_height > 0.0f)) {
    throw InputError(name + ": ortho_height " + describe(camera.ortho_height) + " must be positive");
  }
}

glm::vec3 project_to_window(const glm::mat4& view_projection, glm::vec3 p, int width, int height) {
  if (width < 1 || height < 1) {
    throw InputError("project_to_window: viewport " + std::to_string(width) + " x " + std::to_string(height) +
                     " must be at least 1 x 1");
  }
  const glm::vec4 clip = view_projection * glm::vec4(p, 1.0f);
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;  // the perspective divide
  // The viewport transform: [-1, 1] onto [0, width] x [0, height], and depth onto [0, 1].
  return glm::vec3((ndc.x + 1.0f) * 0.5f * static_cast<float>(width),
                   (ndc.y + 1.0f) * 0.5f * static_cast<float>(height), (ndc.z + 1.0f) * 0.5f);
}

glm::dmat4 Camera::exact_view_projection(double aspect, bool reversed) const {
  const glm::dmat4 view_matrix = glm::lookAtRH(glm::dvec3(eye), glm::dvec3(target), glm::dvec3(up));
  const double n = near_plane, f = far_plane;
  glm::dmat4 clip_from_eye;
  if (projection == Projection::Perspective) {
    const double fov = glm::radians(static_cast<double>(fov_y_degrees));
    clip_from_eye =
        reversed ? glm::perspectiveRH_ZO(fov, aspect, f, n) : glm::perspectiveRH_NO(fov, aspect, n, f);
  } else {
    const double h = 0.5 * static_cast<double>(ortho_height), w = h * aspect;
    clip_from_eye = reversed ? glm::orthoRH_ZO(-w, w, -h, h, f, n) : glm::orthoRH_NO(-w, w, -h, h, n, f);
  }
  return clip_from_eye * view_matrix;
}

}  // namespace gfxlab
