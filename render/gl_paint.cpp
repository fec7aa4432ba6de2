#include "render/gl_paint.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "render/context.h"
#include "render/font.h"

namespace dyadsim::render {

namespace {

std::string gl_string(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s != nullptr ? reinterpret_cast<const char*>(s) : "";
}

void colour(const Rgb& c) { glColor3ub(c.r, c.g, c.b); }

void rect(float x, float y, float w, float h) {
  glVertex2f(x, y);
  glVertex2f(x + w, y);
  glVertex2f(x + w, y + h);
  glVertex2f(x, y + h);
}

void paint_one(const DisplayList& list, const Rgb& cleared) {
  const Panel& c = list.clip;
  glScissor(c.x, c.y, c.width, c.height);
  // The frame was cleared to the first panel's background; a scissored glClear costs
  // about as much as a whole frame's drawing in llvmpipe, so other colours are filled.
  if (list.background != cleared) {
    colour(list.background);
    glBegin(GL_QUADS);
    rect(static_cast<float>(c.x), static_cast<float>(c.y), static_cast<float>(c.width), static_cast<float>(c.height));
    glEnd();
  }

  for (const Polyline& line : list.lines) {
    // Aliased wide lines: a mostly vertical segment is widened horizontally, so the
    // segments of the path stack without gaps.
    glLineWidth(line.width);
    colour(line.colour);
    glBegin(GL_LINE_STRIP);
    for (std::size_t i = 0; i + 1 < line.xy.size(); i += 2) glVertex2f(line.xy[i], line.xy[i + 1]);
    glEnd();
  }
  glBegin(GL_QUADS);
  for (const Rect& r : list.rects) {
    colour(r.colour);
    rect(r.x, r.y, r.width, r.height);
  }
  glEnd();
  for (const Disc& d : list.discs) {
    colour(d.colour);
    const int n = std::max(16, static_cast<int>(d.radius * 2.0f));
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(d.x, d.y);
    for (int k = 0; k <= n; ++k) {
      const double a = 2.0 * std::numbers::pi * k / n;
      glVertex2f(d.x + d.radius * static_cast<float>(std::cos(a)), d.y + d.radius * static_cast<float>(std::sin(a)));
    }
    glEnd();
  }
  // Text: one quad per horizontal run of lit font pixels.
  glBegin(GL_QUADS);
  for (const Text& t : list.texts) {
    colour(t.colour);
    const float s = static_cast<float>(t.scale);
    float x = t.x;
    for (char ch : t.text) {
      const font::Glyph& g = font::glyph(ch);
      for (int row = 0; row < font::kRows; ++row) {
        for (int col = 0; col < font::kColumns;) {
          const auto lit = [&](int k) { return k < font::kColumns && ((g[row] >> (font::kColumns - 1 - k)) & 1); };
          if (!lit(col)) {
            ++col;
            continue;
          }
          int end = col;
          while (lit(end)) ++end;
          rect(x + col * s, t.y - (row + 1) * s, (end - col) * s, s);
          col = end;
        }
      }
      x += font::kAdvance * s;
    }
  }
  glEnd();
}

}  // namespace

GlInfo OffscreenContext::info() const {
  return {gl_string(GL_RENDERER), gl_string(GL_VERSION), gl_string(GL_VENDOR)};
}

void paint(const std::vector<DisplayList>& panels, int width, int height) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, width, 0.0, height, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LINE_SMOOTH);
  glDisable(GL_MULTISAMPLE);

  glDisable(GL_SCISSOR_TEST);
  const Rgb cleared = panels.empty() ? Rgb{} : panels.front().background;
  glClearColor(cleared.r / 255.0f, cleared.g / 255.0f, cleared.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  for (const DisplayList& list : panels) paint_one(list, cleared);
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace dyadsim::render
