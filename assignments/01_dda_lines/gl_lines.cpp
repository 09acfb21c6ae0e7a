// 01.4 — The GL version. Your code goes here; see framework/contracts/dda_lines.h for the contract.
#include <glad/gl.h>

#include <cmath>

#include "contracts/dda_lines.h"

namespace gfxlab::dda_lines {

void draw_lines_gl(const std::vector<Line>& lines) {
  // TODO(01.4): the lines from a vertex buffer with GL_LINES; placeholder: a 1x1 clear per endpoint.
  glEnable(GL_SCISSOR_TEST);
  for (const Line& line : lines) {
    for (const LineVertex& v : {line.start, line.end}) {
      glScissor(static_cast<GLint>(std::floor(v.position.x)), static_cast<GLint>(std::floor(v.position.y)), 1,
                1);
      glClearColor(v.color.r, v.color.g, v.color.b, v.color.a);
      glClear(GL_COLOR_BUFFER_BIT);
    }
  }
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace gfxlab::dda_lines
