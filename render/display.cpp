#include "render/display.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <stdexcept>

namespace dyadsim::render {

namespace {

[[noreturn]] void reject(const std::string& field, const std::string& expected, double value) {
  char got[64];
  std::snprintf(got, sizeof got, "%.17g", value);
  throw std::invalid_argument("render." + field + " must be " + expected + " (got " + got + ")");
}

void require_range(const std::string& field, double v, double lo, double hi, bool lo_open) {
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
  if (!ok) {
    char range[96];
    std::snprintf(range, sizeof range, "in %s%g, %g]", lo_open ? "(" : "[", lo, hi);
    reject(field, range, v);
  }
}

void push(Polyline& line, double x, double y) {
  line.xy.push_back(static_cast<float>(x));
  line.xy.push_back(static_cast<float>(y));
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
  return s;
}

}  // namespace

void RenderParams::validate() const {
  require_range("width", width, 16, 8192, false);
  require_range("height", height, 16, 8192, false);
  require_range("fps", fps, 0.0, 1000.0, true);
  require_range("px_per_m", px_per_m, 0.0, 1e6, true);
  if (!std::isfinite(cursor_row) || cursor_row < 0.0 || cursor_row >= 1.0)
    reject("cursor_row", "in [0, 1)", cursor_row);
  require_range("cursor_radius_px", cursor_radius_px, 0.0, 1000.0, true);
  require_range("path_width_px", path_width_px, 1.0, 64.0, false);
  require_range("highlight_width_px", highlight_width_px, 1.0, 64.0, false);
  require_range("path_step_px", path_step_px, 0.0, 64.0, true);
  require_range("text_scale", text_scale, 0, 8, false);
}

Rgb RenderParams::colour(scenarios::CursorColour c) const {
  switch (c) {
    case scenarios::CursorColour::kGreen: return green;
    case scenarios::CursorColour::kOrange: return orange;
    case scenarios::CursorColour::kRed: return red;
  }
  return red;
}

PanelGeometry::PanelGeometry(const scenarios::Task& task, const RenderParams& params, const Panel& panel)
    : panel_(panel),
      px_per_m_(params.px_per_m),
      px_per_s_(params.px_per_m * task.params().scroll_speed),
      cursor_row_(panel.y + params.cursor_row * panel.height) {}

double PanelGeometry::column(double x) const { return panel_.x + 0.5 * panel_.width + x * px_per_m_; }
double PanelGeometry::cursor_row() const { return cursor_row_; }
double PanelGeometry::row_time(double t, double y) const { return t + (y - cursor_row_) / px_per_s_; }
double PanelGeometry::row_for(double t, double t_row) const { return cursor_row_ + (t_row - t) * px_per_s_; }

void draw_display(const scenarios::Task& task, const scenarios::TrialSample& s, int handle,
                  int subject, const RenderParams& params, const Panel& panel,
                  DisplayList& out) {
  using scenarios::Highlight;
  const PanelGeometry g(task, params, panel);
  const double t = s.time;
  out.clip = panel;
  out.background = params.background;

  // The path, sampled every path_step_px rows from the bottom to the top edge. Outside a
  // fork both branches equal the centre line, so two polylines (left, right) draw it all.
  std::vector<double> rows;
  for (double y = panel.y; y < panel.y + panel.height; y += params.path_step_px) rows.push_back(y);
  rows.push_back(panel.y + panel.height);
  std::vector<scenarios::PathPoint> points;
  std::vector<Highlight> marks;
  points.reserve(rows.size());
  marks.reserve(rows.size());
  for (double y : rows) {
    const double tr = g.row_time(t, y);
    points.push_back(task.at(tr));
    marks.push_back(task.highlight(subject, tr));
  }
  Polyline left{params.path, static_cast<float>(params.path_width_px), {}};
  Polyline right = left;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    push(left, g.column(points[i].left), rows[i]);
    push(right, g.column(points[i].right), rows[i]);
  }
  out.lines.push_back(std::move(left));
  out.lines.push_back(std::move(right));

  // The highlighted branch over it: one polyline per run of highlighted segments (a
  // segment counts if either end is highlighted, so the run reaches the fork point).
  Polyline run{params.highlight, static_cast<float>(params.highlight_width_px), {}};
  Highlight run_side = Highlight::kNone;
  const auto branch_x = [&](std::size_t i, Highlight side) {
    return g.column(side == Highlight::kLeft ? points[i].left : points[i].right);
  };
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    const Highlight side = marks[i] != Highlight::kNone ? marks[i] : marks[i + 1];
    if (side != run_side && !run.xy.empty()) {
      out.lines.push_back(run);
      run.xy.clear();
    }
    run_side = side;
    if (side == Highlight::kNone) continue;
    if (run.xy.empty()) push(run, branch_x(i, side), rows[i]);
    push(run, branch_x(i + 1, side), rows[i + 1]);
  }
  if (!run.xy.empty()) out.lines.push_back(std::move(run));

  // The cursor, on top.
  const double x = s.cursor[static_cast<std::size_t>(handle)];
  out.discs.push_back({params.colour(task.colour_for(x, t)), static_cast<float>(g.column(x)),
                       static_cast<float>(g.cursor_row()), static_cast<float>(params.cursor_radius_px)});
}

void draw_overlay(const scenarios::Task& task, const scenarios::TrialSample& s,
                  const OverlayInfo& info, const RenderParams& params, const Panel& panel,
                  DisplayList& out) {
  const int scale = params.text_scale > 0 ? params.text_scale : (panel.width >= 300 ? 2 : 1);
  char line[64];
  std::vector<std::string> lines;
  if (!info.label.empty()) lines.push_back(info.label);
  std::snprintf(line, sizeof line, "T=%.2f S", s.time);
  lines.emplace_back(line);
  const scenarios::PathPoint p = task.at(s.time);
  if (p.choice >= 0) {
    const auto& c = task.choices()[static_cast<std::size_t>(p.choice)];
    std::snprintf(line, sizeof line, "CHOICE %d %s", c.index, std::string(to_string(c.type)).c_str());
    lines.emplace_back(line);
  } else {
    lines.emplace_back("BODY");
  }
  if (!info.mode.empty()) lines.push_back("MODE " + info.mode);

  const float margin = 4.0f * static_cast<float>(scale);
  float y = static_cast<float>(panel.y + panel.height) - margin;
  for (const std::string& text : lines) {
    out.texts.push_back({params.text, static_cast<float>(panel.x) + margin, y, scale, upper(text)});
    y -= 9.0f * static_cast<float>(scale);  // 7 font rows + 2 rows of leading
  }
}

std::vector<int> panel_handles(const controllers::Topology& topology, int handle, bool side_by_side) {
  const int handles = topology.layout.handles;
  const std::string condition(controllers::to_string(topology.condition));
  if (handle < 0 || handle >= handles) {
    throw std::invalid_argument("--handle " + std::to_string(handle) + ": " + condition +
                                " has handles 0.." + std::to_string(handles - 1));
  }
  if (!side_by_side) return {handle};
  switch (topology.condition) {
    case controllers::Condition::kHrp:
      if (handle >= 2) {
        throw std::invalid_argument("--handle " + std::to_string(handle) +
                                    ": side by side in HRP takes a human (0 or 1) and shows its robot beside it");
      }
      return {handle, handle + 2};
    case controllers::Condition::kRobotAlone:
      throw std::invalid_argument("--side-by-side: ROBOT_ALONE has a single display");
    default: return {0, 1};
  }
}

std::vector<Panel> split_panels(int width, int height, int count) {
  std::vector<Panel> panels;
  for (int k = 0; k < count; ++k) {
    const int x0 = width * k / count, x1 = width * (k + 1) / count;
    panels.push_back({x0, 0, x1 - x0, height});
  }
  return panels;
}

ModeTimeline::ModeTimeline(const std::vector<scenarios::TrialEvent>& events, int handle) {
  for (const scenarios::TrialEvent& e : events) {
    if (e.kind != "mode" || e.handle != handle) continue;
    if (changes_.empty()) initial_ = e.from;
    changes_.emplace_back(e.time, e.to);
  }
}

std::string ModeTimeline::at(double t) const {
  const auto after = std::upper_bound(changes_.begin(), changes_.end(), t,
                                      [](double v, const auto& c) { return v < c.first; });
  return after == changes_.begin() ? initial_ : std::prev(after)->second;
}

}  // namespace dyadsim::render
