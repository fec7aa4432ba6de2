// Rendering a trial's log into frames: at each frame time the sample at or before it is
// drawn, one panel per displayed handle (display.h), then handed to a sink (PNG files,
// a video). Rendering reads the log and the task and changes nothing: the same log gives
// the same frames, and running a trial gives the same log whether or not frames are drawn.
#pragma once

#include <functional>
#include <vector>

#include "render/context.h"
#include "render/display.h"
#include "render/image.h"
#include "scenarios/task.h"
#include "scenarios/trial.h"

namespace dyadsim::render {

struct RenderRequest {
  RenderParams params;
  double from = 0.0;          // s, ≥ 0: first frame time
  double to = -1.0;           // s, (from, log duration]: frames stop before it; < 0 = end of the log
  int handle = 0;             // the display shown (side by side: see panel_handles)
  bool side_by_side = false;  // both subjects' displays in one frame
};

// Receives each frame in order; index counts from 0.
using FrameSink = std::function<void(const Image& frame, int index)>;

struct RenderSummary {
  int frames = 0;
  double from = 0.0, to = 0.0;  // s, the resolved window
  std::vector<int> handles;     // shown, left to right
  GlInfo gl;
  double draw_seconds = 0.0;    // wall time composing, drawing and reading frames
  double sink_seconds = 0.0;    // wall time in the sink (encoding, writing)
};

// Frame times from + k / fps for every k ≥ 0 with from + k / fps < to (with 1e-9 s of
// slack, so a whole number of frames per second gives exactly fps · (to − from)).
std::vector<double> frame_times(double from, double to, double fps);

// The sample drawn at time t: the last one at or before t, or the first if t precedes it.
// The log must hold samples.
const scenarios::TrialSample& sample_at(const scenarios::TrialLog& log, double t);

// Draws the panels into the context and reads the frame back.
void draw_frame(OffscreenContext& context, const std::vector<DisplayList>& panels, Image& out);

class TrialRenderer {
 public:
  // `task` must be the log's task (Task::generate with the spec's kTask key, as
  // run_trial does). Throws std::invalid_argument for bad parameters, an empty log, a
  // window outside the log or a handle the condition lacks.
  TrialRenderer(const scenarios::Task& task, const scenarios::TrialLog& log, const RenderRequest& request);

  const std::vector<int>& handles() const { return handles_; }
  const std::vector<double>& times() const { return times_; }
  const RenderRequest& request() const { return request_; }
  // The draw commands of the frame at time t (pure).
  std::vector<DisplayList> compose(double t) const;
  // Draws every frame into `context` (width × height of the request) and passes it on.
  RenderSummary render(OffscreenContext& context, const FrameSink& sink) const;

 private:
  const scenarios::Task* task_;
  const scenarios::TrialLog* log_;
  RenderRequest request_;
  std::vector<int> handles_;
  std::vector<Panel> panels_;
  std::vector<ModeTimeline> modes_;
  std::vector<double> times_;
};

}  // namespace dyadsim::render
