#pragma once
// The camera: where the eye is (view matrix) and how the view volume maps to clip space (projection).
//
// GL conventions, right-handed: in eye space the camera sits at the origin looking down -Z with +Y up;
// clip space is GL's, so after the divide by w the view volume is the cube [-1, 1]^3, with the near plane at
// z_ndc = -1 and the far plane at z_ndc = +1.

#include <string>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace gfxlab {

/// A look-at camera with a perspective or orthographic projection.
struct Camera {
  enum class Projection { Perspective, Orthographic };

  glm::vec3 eye{0.0f, 0.0f, 3.0f};     ///< the centre of projection, in world space
  glm::vec3 target{0.0f, 0.0f, 0.0f};  ///< the point the camera looks at; the view direction is target - eye
  glm::vec3 up{0.0f, 1.0f, 0.0f};      ///< the world direction that appears upwards (need not be unit)
  Projection projection = Projection::Perspective;
  float fov_y_degrees = 45.0f;  ///< perspective: the full vertical field of view, in (0, 180) degrees
  float ortho_height = 2.0f;    ///< orthographic: the full height of the view volume, in world units
  float near_plane = 0.1f;      ///< distance from the eye to the near plane along the view direction
  float far_plane = 100.0f;     ///< distance from the eye to the far plane; > near_plane

  /// World to eye space (glm::lookAt): the eye goes to the origin, target onto the -Z axis, up into the
  /// YZ plane with positive Y.
  glm::mat4 view() const;

  /// Eye to clip space for a viewport of width / height = `aspect` (glm::perspective or glm::ortho; the
  /// orthographic volume is ortho_height * aspect wide). Throws InputError when aspect is not positive
  /// and finite. Call validate_camera first for the camera's own values.
  glm::mat4 projection_matrix(float aspect) const;

  /// projection_matrix(aspect) * view(): world to clip space.
  glm::mat4 view_projection(float aspect) const;

  /// Reversed Z (module 04): eye to a zero-to-one clip space with the near plane at depth 1 and the
  /// far plane at 0 (glm::perspectiveRH_ZO / orthoRH_ZO with near and far swapped). Use it with
  /// glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE) and the depth test GL_GREATER: inside the view volume
  /// 0 <= z <= w, so the near plane is (0, 0, -1, 1) and the far plane (0, 0, 1, 0). Float depth then
  /// keeps about the same relative precision at every distance. Throws as projection_matrix does.
  glm::mat4 reversed_projection_matrix(float aspect) const;

  /// reversed_projection_matrix(aspect) * view(): world to reversed-Z clip space.
  glm::mat4 reversed_view_projection(float aspect) const;

  /// view_projection(aspect), or reversed_view_projection(aspect) when `reversed`, computed in double
  /// precision: for ground truths and error measures, which must not inherit float rounding.
  glm::dmat4 exact_view_projection(double aspect, bool reversed = false) const;
};

/// Throws InputError, naming the camera by `name` and the bad value, for non-finite values, eye equal to
/// target, an up vector that is zero or parallel to the view direction, far_plane <= near_plane, and for a
/// perspective camera near_plane <= 0 or fov_y_degrees outside (0, 180), for an orthographic one
/// ortho_height <= 0. (An orthographic near plane may be zero or negative: behind the eye is fine.)
void validate_camera(const Camera& camera, const std::string& name = "camera");

/// Maps world point `p` through `view_projection` and GL's viewport transform for a width x height
/// viewport at (0, 0): window x, y in pixels with the origin at the bottom-left corner, so the NDC cube's
/// edges land on pixel edges and pixel (i, j) has its centre at (i + 0.5, j + 0.5); window z is depth in
/// [0, 1] (near 0, far 1), as with glDepthRange(0, 1). The point must be in front of the eye (clip w > 0);
/// points behind it must be clipped first, as the pipeline does. Throws InputError for width or height < 1.
glm::vec3 project_to_window(const glm::mat4& view_projection, glm::vec3 p, int width, int height);

}  // namespace gfxlab
