// The display model: what one subject's monitor shows at one instant, as a list of 2-D
// draw commands in pixels (paper, "Material" and Figures 1-2).
//
//   black background; the path as a white line scrolling down at the task's scroll speed,
//   split into two branches at a fork; the branch highlighted for that subject drawn over
//   it in the highlight colour; the cursor, a disc at a fixed row, at the horizontal
//   position of the subject's cursor, coloured green / orange / red by Task::colour_for.
//
// Geometry of a panel (pixels, origin at the panel's bottom-left corner, y up as in GL):
//   column(x) = width / 2 + x · px_per_m                    x in m, 0 = screen centre
//   cursor row y_c = cursor_row · height
//   row y shows the path at row_time(y) = t + (y − y_c) / px_per_m / scroll_speed
// so a feature of the path moves down by scroll_speed · px_per_m px/s (112 px/s with
// the defaults) and reaches the cursor row at the time it is under the cursor.
//
// Everything here is a pure function of its inputs: no GL, no state. gl_paint.h draws a
// DisplayList; tests can check the model without a GL context.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "controllers/condition.h"
#include "scenarios/task.h"
#include "scenarios/trial.h"

namespace dyadsim::render {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

// Everything the rendering of a trial can be asked to change. Defaults: a 640×480 frame at
// 30 fps and the paper's scale, 80 px ≈ 25 mm.
struct RenderParams {
  int width = 640;                    // px, [16, 8192]: the whole frame (all panels)
  int height = 480;                   // px, [16, 8192]
  double fps = 30.0;                  // frames per second of trial time, (0, 1000]
  double px_per_m = 80.0 / 0.025;     // px/m, > 0 (paper: 80 px ≈ 25 mm)
  double cursor_row = 0.1;            // [0, 1): cursor height as a fraction of the panel height
  double cursor_radius_px = 8.0;      // px, > 0
  double path_width_px = 3.0;         // px, [1, 64]: line width of the path
  double highlight_width_px = 5.0;    // px, [1, 64]: line width of the highlighted branch
  double path_step_px = 2.0;          // px, (0, 64]: vertical spacing of the path's vertices
  int text_scale = 0;                 // [0, 8]: font pixel size; 0 = 2 on panels ≥ 300 px wide, else 1
  bool overlay = true;                // time, decision type and a robot's mode in the corner
  Rgb background{0, 0, 0};
  Rgb path{255, 255, 255};
  Rgb highlight{60, 150, 255};
  Rgb green{0, 220, 0};
  Rgb orange{255, 150, 0};
  Rgb red{235, 0, 0};
  Rgb text{200, 200, 200};
  Rgb divider{90, 90, 90};            // line between side-by-side panels

  // Throws std::invalid_argument naming "render.<field>" and the bad value.
  void validate() const;
  Rgb colour(scenarios::CursorColour c) const;
};

// A rectangle of the frame holding one subject's display (px; GL orientation, y up).
struct Panel {
  int x = 0, y = 0, width = 0, height = 0;
};

// The geometry of one panel over one task (see the header comment).
class PanelGeometry {
 public:
  PanelGeometry(const scenarios::Task& task, const RenderParams& params, const Panel& panel);
  double column(double x) const;                 // px, frame coordinates
  double cursor_row() const;                     // px, frame coordinates
  double row_time(double t, double y) const;     // s: the path time shown at frame row y
  double row_for(double t, double t_row) const;  // px: the frame row showing t_row at time t

 private:
  Panel panel_;
  double px_per_m_;
  double px_per_s_;  // scroll speed on the screen
  double cursor_row_;
};

// Draw commands, in frame pixels (y up), drawn in order.
struct Polyline {
  Rgb colour;
  float width = 1.0f;
  std::vector<float> xy;  // x0, y0, x1, y1, ...
};
struct Disc {
  Rgb colour;
  float x = 0.0f, y = 0.0f, radius = 1.0f;
};
struct Text {
  Rgb colour;
  float x = 0.0f, y = 0.0f;  // top-left corner of the first glyph
  int scale = 1;             // px per font pixel
  std::string text;          // drawn with font.h (upper case, digits, a few signs)
};
struct Rect {
  Rgb colour;
  float x = 0.0f, y = 0.0f, width = 0.0f, height = 0.0f;
};
struct DisplayList {
  Panel clip;                   // everything is drawn inside this rectangle only
  Rgb background;               // fills the clip rectangle first
  std::vector<Polyline> lines;  // drawn first
  std::vector<Rect> rects;      // then these
  std::vector<Disc> discs;      // then these
  std::vector<Text> texts;      // last
};

// What the overlay says about a panel (strings are upper-cased when drawn).
struct OverlayInfo {
  std::string label;  // e.g. "HUMAN 0", "ROBOT 2"
  std::string mode;   // a robot's mode at this instant, "" to omit
};

// Appends handle `handle`'s display at sample `s` to `out`, in `panel`, and sets out's clip
// rectangle and background. `subject` is the task information that handle's screen shows
// (scenarios::info_slot).
void draw_display(const scenarios::Task& task, const scenarios::TrialSample& s, int handle,
                  int subject, const RenderParams& params, const Panel& panel,
                  DisplayList& out);
// Appends the overlay text of a panel: label, time, the part under the cursor (BODY, or
// CHOICE k and its decision type), and the mode if any.
void draw_overlay(const scenarios::Task& task, const scenarios::TrialSample& s,
                  const OverlayInfo& info, const RenderParams& params, const Panel& panel,
                  DisplayList& out);

// The handles whose displays a frame shows, left to right. One panel: {handle}. Side by
// side: in HRP human `handle` (0 or 1) and its robot (handle + 2); in HFOP and ALONE both
// subjects (0, 1). Throws std::invalid_argument for a handle the condition lacks, or side
// by side in ROBOT_ALONE (one display only).
std::vector<int> panel_handles(const controllers::Topology& topology, int handle, bool side_by_side);

// `count` panels of equal width side by side, filling a width × height frame.
std::vector<Panel> split_panels(int width, int height, int count);

// An agent's mode through a trial, from the log's "mode" events ("from->to").
class ModeTimeline {
 public:
  ModeTimeline(const std::vector<scenarios::TrialEvent>& events, int handle);
  // The mode at time t: the last change at or before t, or the mode before the first
  // change; "" if the agent never changed mode (the log does not say what it was).
  std::string at(double t) const;

 private:
  std::string initial_;
  std::vector<std::pair<double, std::string>> changes_;
};

}  // namespace dyadsim::render
