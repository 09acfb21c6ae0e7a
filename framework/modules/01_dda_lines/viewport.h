#pragma once
// Module 01's GL set-up: a viewport in which GL draws lines from exactly the endpoints the CPU sees.
//
// Two things would otherwise move GL's endpoints away from the CPU's:
//  - the round trip window -> NDC -> window rounds, unless the viewport size is a power of two
//    (then, for positions on the 1/256-pixel grid, every step is exact);
//  - llvmpipe clips lines at the viewport's edges in clip space, moving clipped endpoints by a
//    float rounding error, which flips near-ties along the line. A viewport reaching well past the
//    framebuffer (covering the guard band, see geometry/clip.h) leaves lines uncut; the framebuffer
//    itself still limits what is drawn.

namespace gfxlab {

/// The viewport for module 01's GL version and the matching shader constants.
struct LineViewport {
  int x = 0, y = 0;           ///< origin (negative: it starts left of / below the framebuffer)
  int width = 0, height = 0;  ///< powers of two
  float scale[2] = {0, 0};    ///< 2 / size: window -> NDC scale
  float offset[2] = {0, 0};   ///< -2 * origin / size - 1: window -> NDC offset
};

/// The viewport covering [-w, 2w] x [-h, 2h] for a w x h framebuffer: powers of two of at least
/// 4w and 4h, starting a quarter of their size left of and below the framebuffer. Sizes are capped at
/// `max_size` (GL_MAX_VIEWPORT_DIMS); for framebuffers above max_size / 4 lines reaching past the
/// viewport are clipped by GL and may differ from the CPU by a pixel near the cut.
LineViewport line_viewport(int width, int height, int max_size = 16384);

}  // namespace gfxlab
