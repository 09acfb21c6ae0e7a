// Module 12's prelude to the student's bezier_patch.vert (12.5), put after its #version line: the
// patches' control points and the camera. Every patch is bicubic (4 x 4 control points).

uniform samplerBuffer u_patches;  // 16 texels a patch, P_ij at texel 16 patch + 4 i + j (xyz)
uniform mat4 u_clip_from_world;   // the camera (drawing); unused when the output is captured

/// Control point P_ij of the patch in slot `slot`.
vec3 control_point(int slot, int i, int j) {
  return texelFetch(u_patches, 16 * slot + 4 * i + j).xyz;
}
