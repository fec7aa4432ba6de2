#include "render/render.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "render/gl_paint.h"
#include "scenarios/screen.h"

namespace dyadsim::render {

namespace {

constexpr double kTimeSlack = 1e-9;  // s

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string number(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc{} ? std::string(buf, end) : "?";
}

[[noreturn]] void reject_window(const char* field, const std::string& expected, double value) {
  throw std::invalid_argument(std::string("render.") + field + " must be " + expected + " (got " + number(value) + ")");
}

}  // namespace

std::vector<double> frame_times(double from, double to, double fps) {
  std::vector<double> times;
  for (long long k = 0;; ++k) {
    const double t = from + static_cast<double>(k) / fps;
    if (!(t < to - kTimeSlack)) break;
    times.push_back(t);
  }
  return times;
}

const scenarios::TrialSample& sample_at(const scenarios::TrialLog& log, double t) {
  const auto after = std::upper_bound(log.samples.begin(), log.samples.end(), t + kTimeSlack,
                                      [](double v, const scenarios::TrialSample& s) { return v < s.time; });
  return after == log.samples.begin() ? log.samples.front() : *std::prev(after);
}

void draw_frame(OffscreenContext& context, const std::vector<DisplayList>& panels, Image& out) {
  paint(panels, context.width(), context.height());
  out.width = context.width();
  out.height = context.height();
  context.read_rgb(out.rgb);
}

TrialRenderer::TrialRenderer(const scenarios::Task& task, const scenarios::TrialLog& log,
                             const RenderRequest& request)
    : task_(&task), log_(&log), request_(request) {
  request_.params.validate();
  if (log.samples.empty())
    throw std::invalid_argument("render: the trial log holds no samples (run the trial with keep_samples)");
  const double end = log.samples.back().time;
  if (request_.to < 0.0) request_.to = end;
  if (!std::isfinite(request_.from) || request_.from < 0.0) reject_window("from", ">= 0", request_.from);
  if (!std::isfinite(request_.to) || request_.to > end + kTimeSlack)
    reject_window("to", "at most the end of the log (" + number(end) + " s)", request_.to);
  if (!(request_.to > request_.from))
    reject_window("to", "after render.from (" + number(request_.from) + " s)", request_.to);

  handles_ = panel_handles(log.topology, request_.handle, request_.side_by_side);
  panels_ = split_panels(request_.params.width, request_.params.height, static_cast<int>(handles_.size()));
  for (int h : handles_) modes_.emplace_back(log.events, h);
  times_ = frame_times(request_.from, request_.to, request_.params.fps);
}

std::vector<DisplayList> TrialRenderer::compose(double t) const {
  const scenarios::TrialSample& s = sample_at(*log_, t);
  const RenderParams& p = request_.params;
  std::vector<DisplayList> lists(handles_.size());
  for (std::size_t k = 0; k < handles_.size(); ++k) {
    const int h = handles_[k];
    const Panel& panel = panels_[k];
    draw_display(*task_, s, h, scenarios::info_slot(log_->spec.condition, h), p, panel, lists[k]);
    if (p.overlay) {
      const bool robot = log_->topology.roles[static_cast<std::size_t>(h)] == controllers::Role::kRobot;
      const OverlayInfo info{(robot ? "ROBOT " : "HUMAN ") + std::to_string(h), robot ? modes_[k].at(s.time) : ""};
      draw_overlay(*task_, s, info, p, panel, lists[k]);
    }
    if (k > 0) lists[k].rects.push_back({p.divider, static_cast<float>(panel.x), 0.0f, 1.0f,
                                         static_cast<float>(panel.height)});
  }
  return lists;
}

RenderSummary TrialRenderer::render(OffscreenContext& context, const FrameSink& sink) const {
  if (context.width() != request_.params.width || context.height() != request_.params.height)
    throw std::invalid_argument("render: the context's size differs from render.width x render.height");
  context.make_current();
  RenderSummary summary;
  summary.from = request_.from;
  summary.to = request_.to;
  summary.handles = handles_;
  summary.gl = context.info();
  Image frame;
  for (std::size_t i = 0; i < times_.size(); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    draw_frame(context, compose(times_[i]), frame);
    summary.draw_seconds += seconds_since(t0);
    const auto t1 = std::chrono::steady_clock::now();
    sink(frame, static_cast<int>(i));
    summary.sink_seconds += seconds_since(t1);
    ++summary.frames;
  }
  return summary;
}

}  // namespace dyadsim::render
