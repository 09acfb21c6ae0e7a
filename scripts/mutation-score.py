#!/usr/bin/env python3
"""Mutation score of the graded checks: do they catch the bugs students really make?

Each mutant below is one realistic student bug, written as a source edit (find -> replace) applied to
a copy of solutions/. For each one this script rebuilds the check runner against the mutated copy
(only the edited file recompiles; a GLSL edit needs no rebuild, GLSL is read at run time), grades the
mutant's module and calls the mutant killed when the module scores below 100. A mutant that keeps
100/100 SURVIVED: no check notices that bug, which is a hole in the checks. An edit that does not
compile counts as killed but is reported ("does not compile"): fix that table entry.

Run from anywhere (Python 3, standard library only; needs cmake, a compiler and the grader's deps):

    python3 scripts/mutation-score.py                        # every mutant, all modules
    python3 scripts/mutation-score.py --modules 05,08        # the mutants of modules 05 and 08
    python3 scripts/mutation-score.py --only 08-slerp-nlerp-not-renormalised
    python3 scripts/mutation-score.py --work /tmp/gfxlab-mutants --jobs 2 --json mutants.json

The copy, its build and every grading run live under --work (default /tmp/gfxlab-mutants, outside
the source tree); a second run reuses that build. The builds are incremental: do not edit framework/
or data/ while it runs, or the results mix versions. Exit status 1 if any mutant survived, else 0.
The full run takes well over 3 minutes (it prints its total wall time at the end), so CI runs it only
on demand, not on every push.
"""

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
SOLUTIONS = REPO / "solutions"
# Built once, and again per C++ mutant: the runner gets the mutated file; the grader (which links no
# student code) is a no-op then, unless the framework changed.
TARGETS = ["gfxlab-grade", "gfxlab-check"]

# The mutants: id, module, file (relative to solutions/), the exact text to find (it must occur
# exactly once in that file), its replacement, and the bug in the lecture's words.
MUTANTS = [
    # ---- 01 DDA lines -------------------------------------------------------------------------------
    dict(id="01-dda-last-pixel-missing", module="01", file="01_dda_lines/dda.cpp",
         find="for (long u = u_first; u <= u_last; ++u, v += m)",
         replace="for (long u = u_first; u < u_last; ++u, v += m)",
         bug="DDA: off-by-one in the span, the last pixel of every line is not drawn"),
    dict(id="01-dda-no-steep-symmetry", module="01", file="01_dda_lines/dda.cpp",
         find="const bool steep = std::abs(v1 - v0) > std::abs(u1 - u0);",
         replace="const bool steep = false;",
         bug="DDA: always steps along x, so steep lines (|m| > 1) have gaps"),
    dict(id="01-dda-no-pixel-centre", module="01", file="01_dda_lines/dda.cpp",
         find="double u0 = visible->start.position.x - 0.5, v0 = visible->start.position.y - 0.5;\n"
              "  double u1 = visible->end.position.x - 0.5, v1 = visible->end.position.y - 0.5;",
         replace="double u0 = visible->start.position.x, v0 = visible->start.position.y;\n"
                 "  double u1 = visible->end.position.x, v1 = visible->end.position.y;",
         bug="DDA: forgets that pixel centres sit at +0.5 (window coordinates used as pixel indices)"),
    dict(id="01-bresenham-tie-rule", module="01", file="01_dda_lines/bresenham.cpp",
         find="if (d > 0) {", replace="if (d >= 0) {",
         bug="Bresenham: wrong tie rule, advances y when D = 0 (midpoint exactly on the line)"),
    dict(id="01-bresenham-y-step-always-up", module="01", file="01_dda_lines/bresenham.cpp",
         find="const std::int64_t y_step = y1 >= y0 ? 1 : -1;", replace="const std::int64_t y_step = 1;",
         bug="Bresenham: only the first octant's symmetry, y always steps up (falling lines go wrong)"),
    dict(id="01-diamond-exit-closed-end", module="01", file="01_dda_lines/diamond_exit.cpp",
         find="draw_end = false;  // ends inside its diamond: half-open",
         replace="draw_end = true;  // ends inside its diamond: half-open",
         bug="diamond exit: draws the last pixel although the line ends inside its diamond"),
    dict(id="01-gl-line-strip", module="01", file="01_dda_lines/gl_lines.cpp",
         find="glDrawArrays(GL_LINES,", replace="glDrawArrays(GL_LINE_STRIP,",
         bug="GL version: GL_LINE_STRIP instead of GL_LINES joins the separate lines"),
    # ---- 02 Triangles -------------------------------------------------------------------------------
    dict(id="02-tie-rule-right-edges", module="02", file="02_triangles/edges.cpp",
         find="const bool left_edge = b.y < a.y;", replace="const bool left_edge = b.y > a.y;",
         bug="top-left rule: right edges own their ties instead of left edges"),
    dict(id="02-tie-rule-top-edge", module="02", file="02_triangles/edges.cpp",
         find="b.y == a.y && b.x > a.x;", replace="b.y == a.y && b.x < a.x;",
         bug="tie rule: the horizontal edge that owns ties is the top one, not the bottom one"),
    dict(id="02-no-tie-rule-in-setup", module="02", file="02_triangles/traversal.cpp",
         find="setup.inside_from[i] = edge_owns_ties(a, b) ? 0 : 1;", replace="setup.inside_from[i] = 0;",
         bug="traversal: E >= 0 on every edge, pixels on shared edges are drawn by both triangles"),
    dict(id="02-box-misses-last-column", module="02", file="02_triangles/traversal.cpp",
         find="box.x1 = clamp_to(pixel_of(max_x), -1, width - 1);",
         replace="box.x1 = clamp_to(pixel_of(max_x) - 1, -1, width - 1);",
         bug="bounding box: off-by-one, the rightmost pixel column is never visited"),
    dict(id="02-resolve-drops-a-sample", module="02", file="02_triangles/supersampling.cpp",
         find="for (int s = 0; s < samples.samples(); ++s)",
         replace="for (int s = 0; s < samples.samples() - 1; ++s)",
         bug="box resolve: off-by-one, the last sample of every pixel is left out of the average"),
    dict(id="02-gl-count-is-triangles", module="02", file="02_triangles/gl_triangles.cpp",
         find="glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()),",
         replace="glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size() / 3),",
         bug="GL version: glDrawElements given the triangle count instead of the index count"),
    # ---- 03 Barycentrics ----------------------------------------------------------------------------
    dict(id="03-perspective-weights-by-w", module="03", file="03_barycentrics/barycentric.cpp",
         find="const glm::dvec3 q = lambda * inv_w;", replace="const glm::dvec3 q = lambda / inv_w;",
         bug="perspective-correct interpolation weighs the corners by w instead of 1/w"),
    dict(id="03-perspective-not-normalised", module="03", file="03_barycentrics/barycentric.cpp",
         find="return q / sum;", replace="return q;",
         bug="perspective-correct weights l_i / w_i not normalised by their sum"),
    dict(id="03-clockwise-corners-not-swapped", module="03", file="03_barycentrics/interpolated_triangle.cpp",
         find="  if (setup.was_clockwise) std::swap(corner[1], corner[2]);\n", replace="",
         bug="a clockwise triangle's weights go to the wrong corners (the setup's swap forgotten)"),
    dict(id="03-clip-crossing-wrong-sign", module="03", file="03_barycentrics/clipping.cpp",
         find="lerp(a, b, da / (da - db))", replace="lerp(a, b, da / (db - da))",
         bug="clipping: wrong sign in the intersection parameter t = d_a / (d_a - d_b)"),
    dict(id="03-clip-colour-not-interpolated", module="03", file="03_barycentrics/clipping.cpp",
         find="v.color = from.color + t * (to.color - from.color);", replace="v.color = from.color;",
         bug="clipping: the new vertex copies the inside corner's colour instead of interpolating it"),
    dict(id="03-gl-colour-attribute-offset", module="03", file="03_barycentrics/gl_interpolation.cpp",
         find="offsetof(ClipVertex, color)", replace="offsetof(ClipVertex, position)",
         bug="GL version: the colour attribute points at the position member (wrong offset)"),
    # ---- 04 Z-buffer --------------------------------------------------------------------------------
    dict(id="04-less-is-less-equal", module="04", file="04_zbuffer/depth.cpp",
         find="      return incoming < stored;", replace="      return incoming <= stored;",
         bug="depth test: GL_LESS implemented as <=, equal depths pass (wrong depth compare)"),
    dict(id="04-depth-truncated", module="04", file="04_zbuffer/depth.cpp",
         find="std::floor(static_cast<double>(clamped) * steps + 0.5)",
         replace="std::floor(static_cast<double>(clamped) * steps)",
         bug="fixed-point depth truncated instead of rounded to the nearest step"),
    dict(id="04-depth-not-clamped", module="04", file="04_zbuffer/depth.cpp",
         find="const float clamped = std::clamp(z, 0.0f, 1.0f);", replace="const float clamped = z;",
         bug="depth not clamped to [0, 1] before it is stored"),
    dict(id="04-unorm-2-to-the-n-steps", module="04", file="04_zbuffer/depth.cpp",
         find="? 65535.0 : 16777215.0;", replace="? 65536.0 : 16777216.0;",
         bug="n-bit fixed-point depth quantized to 2^n steps instead of 2^n - 1 (off-by-one)"),
    dict(id="04-painter-front-to-back", module="04", file="04_zbuffer/painter.cpp",
         find="return reversed ? mean_depth[a] < mean_depth[b] : mean_depth[a] > mean_depth[b];",
         replace="return reversed ? mean_depth[a] > mean_depth[b] : mean_depth[a] < mean_depth[b];",
         bug="painter's algorithm sorted front to back: near triangles are painted over"),
    dict(id="04-depth-mask-ignored", module="04", file="04_zbuffer/zbuffer_triangle.cpp",
         find="if (state.write) stored = incoming;", replace="stored = incoming;",
         bug="z-buffer: depth written even with the depth mask off"),
    dict(id="04-gl-depth-mask-ignored", module="04", file="04_zbuffer/gl_depth.cpp",
         find="glDepthMask(state.write ? GL_TRUE : GL_FALSE);", replace="glDepthMask(GL_TRUE);",
         bug="GL version: glDepthMask left on, depth writes cannot be switched off"),
    dict(id="04-gl-reversed-z-cleared-to-1", module="04", file="04_zbuffer/gl_depth.cpp",
         find="glClearDepth(reversed ? 0.0 : 1.0);", replace="glClearDepth(1.0);",
         bug="GL version, reversed Z: the depth buffer is cleared to 1 (near) instead of 0 (far)"),
    # ---- 05 Shading ---------------------------------------------------------------------------------
    dict(id="05-phong-no-nl-guard", module="05", file="05_shading/reflection.cpp",
         find="  if (!(n_dot_l > 0.0f)) return glm::vec3(0.0f);\n  const glm::vec3 r",
         replace="  const glm::vec3 r",
         bug="Phong specular computed even when N.L < 0 (the light is behind the surface)"),
    dict(id="05-blinn-no-nl-guard", module="05", file="05_shading/reflection.cpp",
         find="  if (!(glm::dot(n, l) > 0.0f)) return glm::vec3(0.0f);\n", replace="",
         bug="Blinn-Phong specular computed even when N.L < 0 (missing N.L guard)"),
    dict(id="05-diffuse-not-clamped", module="05", file="05_shading/reflection.cpp",
         find="  if (!(n_dot_l > 0.0f)) return glm::vec3(0.0f);\n  return kd", replace="  return kd",
         bug="Lambert: N.L not clamped at 0, a light behind the surface darkens it"),
    dict(id="05-reflect-wrong-sign", module="05", file="05_shading/reflection.cpp",
         find="const glm::vec3 r = 2.0f * n_dot_l * n - l;",
         replace="const glm::vec3 r = l - 2.0f * n_dot_l * n;",
         bug="Phong: wrong sign in the reflection, R = L - 2(N.L)N points away from the mirror direction"),
    dict(id="05-half-vector-not-normalised", module="05", file="05_shading/reflection.cpp",
         find="const glm::vec3 h = safe_normalize(l + v);", replace="const glm::vec3 h = l + v;",
         bug="Blinn-Phong: forgetting to normalise the half vector L + V"),
    dict(id="05-normal-not-renormalised", module="05", file="05_shading/reflection.cpp",
         find="const glm::vec3 n = safe_normalize(surface.normal);",
         replace="const glm::vec3 n = surface.normal;",
         bug="shade_point: the (interpolated) normal is not renormalised"),
    dict(id="05-output-not-clamped", module="05", file="05_shading/reflection.cpp",
         find="return c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f;", replace="return c > 0.0f ? c : 0.0f;",
         bug="shade_point: missing clamp, the sum over the lights may exceed 1"),
    dict(id="05-point-light-1-over-d", module="05", file="05_shading/light_types.cpp",
         find="emitted / std::max(d2, kMinDistanceSquared);",
         replace="emitted / std::max(std::sqrt(d2), kMinDistanceSquared);",
         bug="point light falls off as 1/d instead of 1/d^2"),
    dict(id="05-spot-cones-swapped", module="05", file="05_shading/light_types.cpp",
         find="std::clamp((c - c_out) / (c_in - c_out), 0.0f, 1.0f);",
         replace="std::clamp((c - c_in) / (c_out - c_in), 0.0f, 1.0f);",
         bug="spot light: inner and outer cone swapped in the smooth edge (bright outside, dark inside)"),
    dict(id="05-directional-wrong-sign", module="05", file="05_shading/light_types.cpp",
         find="arrival.to_light = -light.direction;", replace="arrival.to_light = light.direction;",
         bug="directional light: L is the way the light travels, not the way towards it (wrong sign)"),
    dict(id="05-normal-matrix-is-model", module="05", file="05_shading/normals.cpp",
         find="return glm::transpose(glm::inverse(upper));", replace="return upper;",
         bug="normals transformed by the model matrix instead of its inverse transpose"),
    dict(id="05-glsl-phong-no-nl-guard", module="05", file="05_shading/lighting.glsl",
         find="  if (!(n_dot_l > 0.0)) return vec3(0.0);\n  vec3 r", replace="  vec3 r",
         bug="GLSL (lighting.glsl): Phong specular computed even when N.L < 0"),
    dict(id="05-glsl-point-light-1-over-d", module="05", file="05_shading/lighting.glsl",
         find="radiance = emitted / max(d2, kMinDistanceSquared);",
         replace="radiance = emitted / max(sqrt(d2), kMinDistanceSquared);",
         bug="GLSL (lighting.glsl): point light falls off as 1/d instead of 1/d^2"),
    dict(id="05-glsl-gouraud-normal-matrix", module="05", file="05_shading/shading.vert",
         find="return transpose(inverse(upper));", replace="return upper;",
         bug="GLSL vertex shader: normals transformed by the model matrix, not the inverse transpose"),
    # ---- 06 Texturing -------------------------------------------------------------------------------
    dict(id="06-repeat-negative-uv", module="06", file="06_texturing/texture_sampling.cpp",
         find="return r < 0 ? r + b : r;", replace="return r;",
         bug="repeat wrap: missing wrap for negative uv (fmod keeps the sign)"),
    dict(id="06-bilinear-no-half-texel", module="06", file="06_texturing/texture_sampling.cpp",
         find="const double u = finite_or_zero(uv.x) * w - 0.5, v = finite_or_zero(uv.y) * h - 0.5;",
         replace="const double u = finite_or_zero(uv.x) * w, v = finite_or_zero(uv.y) * h;",
         bug="bilinear: texel centres at integers, the half-texel offset forgotten"),
    dict(id="06-lod-top-off-by-one", module="06", file="06_texturing/mipmap_level.cpp",
         find="const double top = std::max(levels - 1, 0);",
         replace="const double top = std::max(levels, 0);",
         bug="level of detail: off-by-one in the clamp, lambda may name a level past the smallest"),
    dict(id="06-trilinear-no-level-clamp", module="06", file="06_texturing/mipmap_level.cpp",
         find="  const auto top = static_cast<float>(pyramid.size() - 1);\n"
              "  const float d = std::isnan(lambda) ? 0.0f : std::clamp(lambda, 0.0f, top);",
         replace="  const float d = std::isnan(lambda) ? 0.0f : std::max(lambda, 0.0f);",
         bug="trilinear: forgetting the mip level clamp, lambda past the smallest level"),
    dict(id="06-lod-no-base-clamp", module="06", file="06_texturing/mipmap_level.cpp",
         find="std::clamp(lambda, 0.0, top)", replace="std::min(lambda, top)",
         bug="level of detail: missing clamp at 0, magnification gives a negative level"),
    dict(id="06-lod-min-not-max", module="06", file="06_texturing/mipmap_level.cpp",
         find="const double rho = std::max(along_x, along_y);",
         replace="const double rho = std::min(along_x, along_y);",
         bug="level of detail: rho is the smaller footprint, not the larger (aliasing at grazing angles)"),
    dict(id="06-trilinear-weights-swapped", module="06", file="06_texturing/mipmap_level.cpp",
         find="return (1 - f) * a + f * sample_bilinear(pyramid[upper], uv, wrap);",
         replace="return f * a + (1 - f) * sample_bilinear(pyramid[upper], uv, wrap);",
         bug="trilinear: the two levels' weights swapped (swapped arguments of the lerp)"),
    dict(id="06-odd-taps-mirrored", module="06", file="06_texturing/mipmap_pyramid.cpp",
         find="t.weight[0] = static_cast<float>(m - i) / total;",
         replace="t.weight[0] = static_cast<float>(i + 1) / total;",
         bug="pyramid, odd sizes: the 3-tap box's first weight is the last one's (weights mirrored)"),
    dict(id="06-spherical-v-over-2pi", module="06", file="06_texturing/uv_projections.cpp",
         find="static_cast<float>(latitude / kPi + 0.5)",
         replace="static_cast<float>(latitude / kTwoPi + 0.5)",
         bug="spherical projection: latitude divided by 2 pi, v covers only half the texture"),
    dict(id="06-uv-modes-swapped", module="06", file="06_texturing/uv_interpolation.cpp",
         find="interpolation == barycentrics::Interpolation::Perspective",
         replace="interpolation != barycentrics::Interpolation::Perspective",
         bug="uv: perspective-correct and screen-space interpolation swapped (the mode test inverted)"),
    dict(id="06-reflect-wrong-sign", module="06", file="06_texturing/environment_map.cpp",
         find="return incident - 2.0f * glm::dot(n, incident) * n;",
         replace="return incident + 2.0f * glm::dot(n, incident) * n;",
         bug="environment map: wrong sign in the reflection vector"),
    dict(id="06-cube-x-faces-swapped", module="06", file="06_texturing/environment_map.cpp",
         find="c.face = r.x >= 0 ? 0 : 1;", replace="c.face = r.x >= 0 ? 1 : 0;",
         bug="cube map: +x and -x faces swapped"),
    dict(id="06-glsl-spherical-v-over-2pi", module="06", file="06_texturing/texturing.frag",
         find="asin(clamp(p.y / r, -1.0, 1.0)) / PI + 0.5",
         replace="asin(clamp(p.y / r, -1.0, 1.0)) / (2.0 * PI) + 0.5",
         bug="GLSL: spherical projection's latitude divided by 2 pi"),
    dict(id="06-glsl-always-perspective-uv", module="06", file="06_texturing/texturing.frag",
         find="vec2 mesh_uv = u_screen_space ? v_uv_screen : v_uv;", replace="vec2 mesh_uv = v_uv;",
         bug="GLSL: the noperspective (screen-space) uv is never used"),
    dict(id="06-glsl-reflect-incident-sign", module="06", file="06_texturing/texturing.frag",
         find="reflect(incident, v_normal / n)", replace="reflect(-incident, v_normal / n)",
         bug="GLSL environment map: reflects the direction towards the eye (wrong sign)"),
    # ---- 07 Shadow maps -----------------------------------------------------------------------------
    dict(id="07-bias-wrong-sign", module="07", file="07_shadow_maps/light_space.cpp",
         find="return depth - bias <= stored_depth(map, x, y);",
         replace="return depth + bias <= stored_depth(map, x, y);",
         bug="shadow test: bias added to the depth instead of subtracted (acne gets worse)"),
    dict(id="07-shadow-test-strict", module="07", file="07_shadow_maps/light_space.cpp",
         find="return depth - bias <= stored_depth(map, x, y);",
         replace="return depth - bias < stored_depth(map, x, y);",
         bug="shadow test: wrong depth compare, < instead of <= (a surface shadows itself)"),
    dict(id="07-no-perspective-divide", module="07", file="07_shadow_maps/light_space.cpp",
         find="const glm::vec3 ndc = glm::vec3(clip) / clip.w;",
         replace="const glm::vec3 ndc = glm::vec3(clip);",
         bug="light space: missing perspective divide (wrong for spot lights)"),
    dict(id="07-spot-fov-is-half-angle", module="07", file="07_shadow_maps/light_space.cpp",
         find="glm::perspective(2.0f * spot_half_angle(light),",
         replace="glm::perspective(spot_half_angle(light),",
         bug="spot light's frustum: the cone's half angle used as the field of view"),
    dict(id="07-pcf-kernel-off-by-one", module="07", file="07_shadow_maps/pcf.cpp",
         find="for (int dx = -r; dx <= r; ++dx)", replace="for (int dx = -r; dx < r; ++dx)",
         bug="PCF: off-by-one in the kernel, the right column of taps is never read"),
    dict(id="07-border-in-shadow", module="07", file="07_shadow_maps/pcf.cpp",
         find="if (x < 0 || y < 0 || x >= map.size || y >= map.size) return 1.0f;",
         replace="if (x < 0 || y < 0 || x >= map.size || y >= map.size) return 0.0f;",
         bug="border rule: texels outside the map read as depth 0 (everything outside is shadowed)"),
    dict(id="07-slope-bias-no-lower-clamp", module="07", file="07_shadow_maps/shadow_bias.cpp",
         find="return amount * std::clamp(tan_theta, 1.0f, kMaxSlopeScale);",
         replace="return amount * std::min(tan_theta, kMaxSlopeScale);",
         bug="slope-scaled bias: missing clamp, faces towards the light get almost no bias"),
    dict(id="07-normal-offset-wrong-sign", module="07", file="07_shadow_maps/shadow_bias.cpp",
         find="return p + n * (texels * texel_size);", replace="return p - n * (texels * texel_size);",
         bug="normal offset: the point moved into the surface (wrong sign)"),
    dict(id="07-glsl-bias-ignored", module="07", file="07_shadow_maps/shadow_maps.frag",
         find="if (s.z - bias <= stored_depth(map, centre + ivec2(dx, dy))) ++lit;",
         replace="if (s.z <= stored_depth(map, centre + ivec2(dx, dy))) ++lit;",
         bug="GLSL: the shadow test ignores the bias"),
    dict(id="07-glsl-no-perspective-divide", module="07", file="07_shadow_maps/shadow_maps.frag",
         find="vec3 s = (clip.xyz / clip.w) * 0.5 + 0.5;", replace="vec3 s = clip.xyz * 0.5 + 0.5;",
         bug="GLSL: missing perspective divide in light space"),
    dict(id="07-glsl-border-in-shadow", module="07", file="07_shadow_maps/shadow_maps.frag",
         find="t.y >= u_shadow_size) return 1.0;", replace="t.y >= u_shadow_size) return 0.0;",
         bug="GLSL border rule: texels outside the map shadow the point"),
    # ---- 08 Keyframing ------------------------------------------------------------------------------
    dict(id="08-slerp-no-shortest-path", module="08", file="08_keyframing/rotation.cpp",
         find="  if (cos_theta < 0.0f) {  // q and -q are one rotation: take the shorter way\n"
              "    b = -b;\n    cos_theta = -cos_theta;\n  }\n",
         replace="",
         bug="slerp without the shortest-path flip (dot < 0 goes the long way round)"),
    dict(id="08-slerp-nlerp-not-renormalised", module="08", file="08_keyframing/rotation.cpp",
         find="return normalize_quaternion((1.0f - u) * a + u * b);",
         replace="return (1.0f - u) * a + u * b;",
         bug="slerp's near-parallel branch (plain lerp) not renormalised"),
    dict(id="08-slerp-weights-swapped", module="08", file="08_keyframing/rotation.cpp",
         find="(std::sin((1.0f - u) * theta) * a + std::sin(u * theta) * b)",
         replace="(std::sin(u * theta) * a + std::sin((1.0f - u) * theta) * b)",
         bug="slerp: sin((1 - u) theta) and sin(u theta) swapped (swapped arguments)"),
    dict(id="08-key-search-tie", module="08", file="08_keyframing/key_interval.cpp",
         find="if (times[mid] <= t)", replace="if (times[mid] < t)",
         bug="key interval: wrong tie rule, t exactly on a key lands in the interval before it"),
    dict(id="08-step-rounds", module="08", file="08_keyframing/interpolation.cpp",
         find="return u < 1.0f ? a : b;", replace="return u < 0.5f ? a : b;",
         bug="step interpolation jumps half-way through the interval instead of at its end"),
    dict(id="08-cubic-tangents-divided-by-dt", module="08", file="08_keyframing/interpolation.cpp",
         find="return hermite(p0, dt * out_tangent0, p1, dt * in_tangent1, u);",
         replace="return hermite(p0, out_tangent0 / dt, p1, in_tangent1 / dt, u);",
         bug="glTF cubic spline: tangents divided by the key interval's length instead of multiplied"),
    dict(id="08-ease-not-clamped", module="08", file="08_keyframing/interpolation.cpp",
         find="const float x = std::clamp(u, 0.0f, 1.0f);", replace="const float x = u;",
         bug="ease-in/out: missing clamp of u to [0, 1]"),
    dict(id="08-world-wrong-order", module="08", file="08_keyframing/scene_graph.cpp",
         find="pose.nodes[static_cast<std::size_t>(parent)].world * p.local;",
         replace="p.local * pose.nodes[static_cast<std::size_t>(parent)].world;",
         bug="scene graph: world = local * parent instead of parent * local"),
    dict(id="08-glsl-slerp-no-shortest-path", module="08", file="08_keyframing/keyframing.vert",
         find="  if (c < 0.0) {\n    b = -b;\n    c = -c;\n  }\n", replace="",
         bug="GLSL slerp without the shortest-path flip"),
    dict(id="08-glsl-world-wrong-order", module="08", file="08_keyframing/keyframing.vert",
         find="world = node_local(n, t) * world;", replace="world = world * node_local(n, t);",
         bug="GLSL scene graph: the chain of locals multiplied in the wrong order"),
    dict(id="08-glsl-step-rounds", module="08", file="08_keyframing/keyframing.vert",
         find="value = u < 1.0 ? a : b;", replace="value = u < 0.5 ? a : b;",
         bug="GLSL step interpolation jumps half-way through the interval"),
]


def parse_args():
    p = argparse.ArgumentParser(description="Mutation score of gfxlab's graded checks (see the header).")
    p.add_argument("--modules", help="comma-separated modules, e.g. 05,08 (default: all)")
    p.add_argument("--only", help="run only the mutant with this id (or these, comma-separated)")
    p.add_argument("--work", default="/tmp/gfxlab-mutants", help="work directory (default: %(default)s)")
    p.add_argument("--jobs", type=int, default=2, help="build jobs and grader jobs (default: %(default)s)")
    p.add_argument("--json", help="write a JSON summary to this file")
    return p.parse_args()


def select_mutants(args):
    mutants = MUTANTS
    if args.modules:
        wanted = {m.strip().zfill(2) for m in args.modules.split(",") if m.strip()}
        mutants = [m for m in mutants if m["module"] in wanted]
    if args.only:
        mutants = [m for m in mutants if m["id"] in args.only.split(",")]
    if not mutants:
        sys.exit("mutation-score: no mutant matches the selection")
    return mutants


def check_table(mutants):
    """Every id unique, every file there, every find text in it exactly once."""
    ids = [m["id"] for m in MUTANTS]
    duplicates = {i for i in ids if ids.count(i) > 1}
    if duplicates:
        sys.exit(f"mutation-score: duplicate mutant ids: {', '.join(sorted(duplicates))}")
    for m in mutants:
        path = SOLUTIONS / m["file"]
        if not path.is_file():
            sys.exit(f"mutation-score: {m['id']}: no file solutions/{m['file']}")
        count = path.read_text().count(m["find"])
        if count != 1:
            sys.exit(f"mutation-score: {m['id']}: the text to find occurs {count} times in "
                     f"solutions/{m['file']} (must be exactly once):\n{m['find']}")


def sync_copy(student):
    """student/ = solutions/, rewriting (and so touching) only files that differ: make rebuilds those."""
    for src in SOLUTIONS.rglob("*"):
        dst = student / src.relative_to(SOLUTIONS)
        if src.is_dir():
            dst.mkdir(parents=True, exist_ok=True)
        elif not dst.is_file() or dst.read_bytes() != src.read_bytes():
            write_touched(dst, src.read_bytes())


def write_touched(path, data):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(data)
    os.utime(path)  # a fresh mtime, so that make notices the change


def run_logged(cmd, log):
    with open(log, "w") as out:
        return subprocess.run(cmd, stdout=out, stderr=subprocess.STDOUT).returncode


def configure(work, jobs):
    build = work / "build"
    (work / "logs").mkdir(parents=True, exist_ok=True)
    cmd = ["cmake", "-S", str(REPO), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
           f"-DGFXLAB_IMPL={work / 'student'}", "-DGFXLAB_BUILD_TESTS=OFF", "-DGFXLAB_BUILD_BENCHMARKS=OFF"]
    if run_logged(cmd, work / "logs" / "configure.log") != 0:
        sys.exit(f"mutation-score: cmake configure failed, see {work / 'logs' / 'configure.log'}")
    print(f"building gfxlab-grade and gfxlab-check in {build} ...", flush=True)
    if not build_targets(work, jobs, TARGETS, work / "logs" / "build.log"):
        sys.exit(f"mutation-score: the unmutated build failed, see {work / 'logs' / 'build.log'}")


def build_targets(work, jobs, targets, log):
    cmd = ["cmake", "--build", str(work / "build"), "-j", str(jobs), "--target", *targets]
    return run_logged(cmd, log) == 0


def grade(work, modules, out, jobs):
    """Grades `modules`; returns {module: score} and the names of the checks that lost points."""
    build = work / "build"
    out.mkdir(parents=True, exist_ok=True)
    cmd = [str(build / "gfxlab-grade"), "--runner", str(build / "gfxlab-check"), "--student-dir",
           str(work / "student"), "--modules", ",".join(modules), "--jobs", str(jobs), "--out", str(out)]
    if run_logged(cmd, out / "grade.log") != 0:
        sys.exit(f"mutation-score: the grader failed, see {out / 'grade.log'}")
    results = json.loads((out / "results.json").read_text())
    scores = {m: 0.0 for m in modules}
    failed = []
    for test in results.get("tests", []):
        module = test["number"].split(".")[0]
        scores[module] = scores.get(module, 0.0) + test["score"]
        if test["score"] < test["max_score"]:
            failed.append(test["name"])
    if len(modules) == 1:
        scores[modules[0]] = results["score"]
    return scores, failed


def grade_baseline(work, modules, jobs):
    scores, failed = grade(work, modules, work / "out" / "unmutated", jobs)
    bad = {m: s for m, s in scores.items() if s < 100}
    if bad:
        sys.exit("mutation-score: the unmutated solutions do not score 100: "
                 + ", ".join(f"module {m}: {s:g}" for m, s in sorted(bad.items()))
                 + "\n  failing: " + "; ".join(failed))
    print("unmutated solutions: " + ", ".join(f"{m} {s:g}/100" for m, s in sorted(scores.items())),
          flush=True)


def run_mutant(work, m, jobs):
    """Applies the mutant, rebuilds what it needs, grades its module and restores the file."""
    path = work / "student" / m["file"]
    original = path.read_bytes()
    out = work / "out" / m["id"]
    out.mkdir(parents=True, exist_ok=True)
    is_glsl = path.suffix in (".frag", ".vert")  # read at run time: no rebuild
    start = time.monotonic()
    result = dict(id=m["id"], module=m["module"], file=m["file"], bug=m["bug"], score=None, failed=[])
    try:
        write_touched(path, original.replace(m["find"].encode(), m["replace"].encode(), 1))
        if not is_glsl and not build_targets(work, jobs, TARGETS, out / "build.log"):
            result["status"] = "does not compile"
        else:
            scores, result["failed"] = grade(work, [m["module"]], out, jobs)
            result["score"] = scores[m["module"]]
            result["status"] = "killed" if result["score"] < 100 else "SURVIVED"
    finally:
        write_touched(path, original)
    # Rebuild the restored file now, so that the runner is unmutated for the next (maybe GLSL) mutant.
    if not is_glsl and not build_targets(work, jobs, TARGETS, out / "restore.log"):
        sys.exit(f"mutation-score: rebuilding the restored {m['file']} failed, see {out / 'restore.log'}")
    result["killed"] = result["status"] != "SURVIVED"
    result["seconds"] = round(time.monotonic() - start, 1)
    return result


def print_result(r):
    score = "-" if r["score"] is None else f"{r['score']:g}"
    print(f"{r['id']:<36} {r['module']}  {score:>6}  {r['status']:<16} {r['seconds']:6.1f}s  {r['bug']}",
          flush=True)


def summarise(results):
    modules = {}
    for r in results:
        s = modules.setdefault(r["module"], dict(mutants=0, killed=0))
        s["mutants"] += 1
        s["killed"] += r["killed"]
    total = dict(mutants=len(results), killed=sum(r["killed"] for r in results))
    for s in [*modules.values(), total]:
        s["score_percent"] = round(100.0 * s["killed"] / s["mutants"], 1)
    return modules, total


def print_table(modules, total, seconds):
    print(f"\n{'module':<8}{'mutants':>8}{'killed':>8}{'score':>9}")
    for number, s in sorted(modules.items()):
        print(f"{number:<8}{s['mutants']:>8}{s['killed']:>8}{s['score_percent']:>8.1f}%")
    print(f"{'total':<8}{total['mutants']:>8}{total['killed']:>8}{total['score_percent']:>8.1f}%")
    print(f"\ntotal wall time: {seconds:.0f} s ({seconds / 60:.1f} min)")


def main():
    args = parse_args()
    mutants = select_mutants(args)
    check_table(mutants)
    started = time.monotonic()
    work = Path(args.work).resolve()
    sync_copy(work / "student")
    configure(work, args.jobs)
    grade_baseline(work, sorted({m["module"] for m in mutants}), args.jobs)
    print(f"\n{'mutant':<36} mod  {'score':>6}  {'status':<16} {'time':>7}  bug", flush=True)
    results = []
    for m in mutants:
        results.append(run_mutant(work, m, args.jobs))
        print_result(results[-1])
    seconds = time.monotonic() - started
    modules, total = summarise(results)
    print_table(modules, total, seconds)
    survivors = [r["id"] for r in results if not r["killed"]]
    if survivors:
        print("survived: " + ", ".join(survivors))
    broken = [r["id"] for r in results if r["status"] == "does not compile"]
    if broken:
        print("does not compile (fix these table entries): " + ", ".join(broken))
    if args.json:
        summary = dict(seconds=round(seconds, 1), modules=modules, total=total, mutants=results)
        Path(args.json).write_text(json.dumps(summary, indent=2) + "\n")
    return 1 if survivors else 0


if __name__ == "__main__":
    sys.exit(main())
