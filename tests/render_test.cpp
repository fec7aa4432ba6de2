#include "render/render.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/video.h"
#include "scenarios/trial_io.h"

namespace dyadsim::render {
namespace {

using controllers::Condition;
using scenarios::Highlight;

// Rasterization puts a line or disc on the pixel its centre falls in: pixel positions are
// checked at the centre and at least this far from any other feature.
constexpr int kClearancePx = 10;

scenarios::Task paper_task(std::uint64_t seed = 1) {
  return scenarios::Task::generate(scenarios::TaskParams{},
                                   scenarios::single_trial(seed, Condition::kHfop).key(sim::StreamPurpose::kTask));
}

RenderParams plain_params() {
  RenderParams p;
  p.overlay = false;
  return p;
}

// A hand-built sample: time t, cursor of handle 0 at x.
scenarios::TrialSample sample(double t, double x) {
  scenarios::TrialSample s;
  s.time = t;
  s.cursor[0] = x;
  return s;
}

Image draw_one(const scenarios::Task& task, const scenarios::TrialSample& s, int subject, const RenderParams& p) {
  const auto context = make_osmesa_context(p.width, p.height);
  DisplayList list;
  draw_display(task, s, 0, subject, p, Panel{0, 0, p.width, p.height}, list);
  Image image;
  draw_frame(*context, {list}, image);
  return image;
}

int px(double v) { return static_cast<int>(std::floor(v)); }

// A short trial: 2 s of BODY, no choice.
scenarios::Scenario two_seconds() {
  scenarios::Scenario s;
  s.task.trial_duration = 2.0;
  s.task.choices_per_trial = 0;
  return s;
}

std::string log_text(const scenarios::TrialLog& log) {
  std::ostringstream os;
  scenarios::write_samples_csv(log, os);
  scenarios::write_events_csv(log, os);
  return os.str();
}

TEST(RenderParams, ValidationNamesTheField) {
  const auto message = [](auto change) {
    RenderParams p;
    change(p);
    try {
      p.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NO_THROW(RenderParams{}.validate());
  EXPECT_EQ(message([](RenderParams& p) { p.width = 0; }), "render.width must be in [16, 8192] (got 0)");
  EXPECT_EQ(message([](RenderParams& p) { p.fps = 0; }), "render.fps must be in (0, 1000] (got 0)");
  EXPECT_EQ(message([](RenderParams& p) { p.cursor_row = 1.0; }), "render.cursor_row must be in [0, 1) (got 1)");
  EXPECT_EQ(message([](RenderParams& p) { p.px_per_m = NAN; }), "render.px_per_m must be in (0, 1e+06] (got nan)");
}

TEST(Render, ContextIsLlvmpipeOrSoftpipe) {
  const auto context = make_osmesa_context(32, 32);
  const GlInfo gl = context->info();
  EXPECT_TRUE(gl.renderer.find("llvmpipe") != std::string::npos || gl.renderer.find("softpipe") != std::string::npos)
      << gl.renderer;
  EXPECT_FALSE(gl.version.empty());
}

TEST(Render, CursorColourByDistanceToThePath) {
  const scenarios::Task task = paper_task();
  const RenderParams p = plain_params();
  const double t = task.body_duration() / 2.0;  // the first BODY bump's peak
  ASSERT_FALSE(task.at(t).forked);
  const double path = task.at(t).centre;
  const PanelGeometry g(task, p, Panel{0, 0, p.width, p.height});
  const struct {
    double error;
    Rgb expected;
  } cases[] = {{0.002, p.green}, {0.007, p.orange}, {0.020, p.red}};
  for (const auto& c : cases) {
    for (double sign : {-1.0, 1.0}) {
      const double x = path + sign * c.error;
      const Image image = draw_one(task, sample(t, x), 0, p);
      EXPECT_EQ(image.at(px(g.column(x)), px(g.cursor_row())), c.expected) << "error " << sign * c.error << " m";
    }
  }
}

TEST(Render, PathAtTheExpectedColumnScrollingDown) {
  const scenarios::Task task = paper_task();
  const RenderParams p = plain_params();
  const PanelGeometry g(task, p, Panel{0, 0, p.width, p.height});
  const double peak = task.body_duration() / 2.0;  // the bump is vertical on the screen here
  const double x = task.at(peak).centre;
  ASSERT_GT(std::abs(x), 0.01);
  // Half a second before the peak reaches the cursor, it is 0.5 s · 35 mm/s · 3200 px/m =
  // 56 px above the cursor row.
  for (double lead : {0.5, 1.5}) {
    const Image image = draw_one(task, sample(peak - lead, 0.0), 0, p);
    const int row = px(g.row_for(peak - lead, peak));
    EXPECT_EQ(row, px(g.cursor_row() + lead * 0.035 * p.px_per_m));
    const int col = px(g.column(x));
    EXPECT_EQ(image.at(col, row), p.path) << "lead " << lead;
    EXPECT_EQ(image.at(col - kClearancePx, row), p.background);
    EXPECT_EQ(image.at(col + kClearancePx, row), p.background);
  }
}

TEST(Render, HighlightedBranchInItsColour) {
  const scenarios::Task task = paper_task();
  const RenderParams p = plain_params();
  const PanelGeometry g(task, p, Panel{0, 0, p.width, p.height});
  const double x_max = task.params().x_max;
  int checked = 0, highlighted = 0;
  for (const scenarios::Choice& c : task.choices()) {
    const double t = c.hold_start + 0.1;
    const int row = px(g.cursor_row()) + 100;  // 0.9 s ahead: still on the straight branches
    ASSERT_LT(g.row_time(t, row), c.merge_start);
    for (int subject : {0, 1}) {
      const Highlight h = c.highlight[static_cast<std::size_t>(subject)];
      const Image image = draw_one(task, sample(t, 0.0), subject, p);
      const Rgb left = image.at(px(g.column(-x_max)), row), right = image.at(px(g.column(x_max)), row);
      EXPECT_EQ(left, h == Highlight::kLeft ? p.highlight : p.path) << "choice " << c.index;
      EXPECT_EQ(right, h == Highlight::kRight ? p.highlight : p.path) << "choice " << c.index;
      EXPECT_EQ(image.at(px(g.column(0.0)), row), p.background);
      ++checked;
      highlighted += h != Highlight::kNone;
    }
    if (checked >= 8) break;
  }
  EXPECT_GT(highlighted, 0);
}

TEST(Render, FrameCountIsFpsTimesDuration) {
  EXPECT_EQ(frame_times(0.0, 2.0, 30.0).size(), 60u);
  EXPECT_EQ(frame_times(0.5, 1.5, 24.0).size(), 24u);
  EXPECT_EQ(frame_times(0.0, 120.0, 30.0).size(), 3600u);

  const scenarios::Scenario sc = two_seconds();
  const auto spec = scenarios::single_trial(2, Condition::kHrp);
  const scenarios::TrialLog log = run_trial(sc, spec, scenarios::scripted_agents(), {.keep_samples = true});
  const scenarios::Task task = scenarios::Task::generate(sc.task, spec.key(sim::StreamPurpose::kTask));
  RenderRequest request;
  request.params.width = 160;
  request.params.height = 120;
  request.params.fps = 15.0;
  request.side_by_side = true;
  const TrialRenderer renderer(task, log, request);
  EXPECT_EQ(renderer.handles(), (std::vector<int>{0, 2}));  // human 0 and its robot

  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "dyadsim_render_test_frames";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto context = make_osmesa_context(160, 120);
  const RenderSummary summary = renderer.render(*context, [&](const Image& f, int i) {
    write_png(dir / ("frame_" + std::to_string(i) + ".png"), f);
  });
  EXPECT_EQ(summary.frames, 30);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator{}), 30);
  std::ifstream png(dir / "frame_0.png", std::ios::binary);
  char signature[8] = {};
  png.read(signature, 8);
  EXPECT_EQ(std::string(signature + 1, 3), "PNG");
  std::filesystem::remove_all(dir);
}

TEST(Render, RenderingChangesNothingInTheSimulation) {
  const scenarios::Scenario sc = two_seconds();
  const auto spec = scenarios::single_trial(5, Condition::kAlone);
  const scenarios::TrialLog before = run_trial(sc, spec, scenarios::scripted_agents(), {.keep_samples = true});
  const std::string reference = log_text(before);

  const scenarios::Task task = scenarios::Task::generate(sc.task, spec.key(sim::StreamPurpose::kTask));
  RenderRequest request;
  request.side_by_side = true;
  const auto context = make_osmesa_context(request.params.width, request.params.height);
  const RenderSummary summary = TrialRenderer(task, before, request).render(*context, [](const Image&, int) {});
  EXPECT_EQ(summary.frames, 60);
  EXPECT_EQ(log_text(before), reference);  // the log rendered is untouched

  // A trial run after GL drew in this thread (llvmpipe rasterizes here, and touches the
  // floating-point state while it does) gives the same log bit for bit.
  const scenarios::TrialLog after = run_trial(sc, spec, scenarios::scripted_agents(), {.keep_samples = true});
  EXPECT_EQ(log_text(after), reference);
}

TEST(Render, PanelsAndTheirErrors) {
  EXPECT_EQ(panel_handles(controllers::topology(Condition::kHrp), 1, true), (std::vector<int>{1, 3}));
  EXPECT_EQ(panel_handles(controllers::topology(Condition::kHfop), 0, true), (std::vector<int>{0, 1}));
  EXPECT_EQ(panel_handles(controllers::topology(Condition::kAlone), 1, false), (std::vector<int>{1}));
  EXPECT_THROW(panel_handles(controllers::topology(Condition::kRobotAlone), 0, true), std::invalid_argument);
  EXPECT_THROW(panel_handles(controllers::topology(Condition::kHrp), 2, true), std::invalid_argument);
  EXPECT_THROW(panel_handles(controllers::topology(Condition::kHfop), 2, false), std::invalid_argument);
  const std::vector<Panel> panels = split_panels(641, 480, 2);
  EXPECT_EQ(panels[0].width + panels[1].width, 641);
  EXPECT_EQ(panels[1].x, panels[0].width);
}

TEST(Render, OverlayShowsTimeDecisionTypeAndRobotMode) {
  auto mode = [](double t, int h, const char* from, const char* to) {
    return scenarios::TrialEvent{.time = t, .kind = "mode", .handle = h, .from = from, .to = to};
  };
  const std::vector<scenarios::TrialEvent> events = {mode(1.0, 2, "track", "fork-highlight"), mode(2.0, 3, "track", "x"),
                                                     mode(3.0, 2, "fork-highlight", "track")};
  const ModeTimeline modes(events, 2);
  EXPECT_EQ(modes.at(0.5), "track");
  EXPECT_EQ(modes.at(1.0), "fork-highlight");
  EXPECT_EQ(modes.at(5.0), "track");
  EXPECT_EQ(ModeTimeline(events, 0).at(1.0), "");

  const scenarios::Task task = paper_task();
  const scenarios::Choice& c = task.choices()[0];
  const RenderParams p;
  DisplayList list;
  list.clip = Panel{0, 0, 640, 480};
  draw_overlay(task, sample(c.fork, 0.0), {"ROBOT 2", "fork-highlight"}, p, Panel{0, 0, 640, 480}, list);
  ASSERT_EQ(list.texts.size(), 4u);
  EXPECT_EQ(list.texts[0].text, "ROBOT 2");
  EXPECT_EQ(list.texts[2].text, "CHOICE 0 " + std::string(to_string(c.type)));
  EXPECT_EQ(list.texts[3].text, "MODE FORK-HIGHLIGHT");

  // The text is drawn: some pixel of the first line's glyphs has the text colour.
  const auto context = make_osmesa_context(640, 480);
  Image image;
  draw_frame(*context, {list}, image);
  int lit = 0;
  for (int x = 0; x < 120; ++x)
    for (int y = 440; y < 480; ++y) lit += image.at(x, y) == p.text;
  EXPECT_GT(lit, 50);
}

TEST(Render, VideoNeedsFfmpegAndSaysSo) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "dyadsim_render_test.mp4";
  try {
    VideoEncoder(file, 64, 48, 30.0, "dyadsim-no-such-ffmpeg");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("apt-get install ffmpeg"), std::string::npos) << e.what();
  }
  EXPECT_THROW(VideoEncoder(file, 65, 48, 30.0), std::invalid_argument);  // yuv420p: even sizes
  if (find_program("ffmpeg").empty()) GTEST_SKIP() << "ffmpeg not installed: the encoding itself is not tested";
  std::filesystem::remove(file);
  {
    VideoEncoder video(file, 64, 48, 10.0);
    Image frame{64, 48, std::vector<std::uint8_t>(64 * 48 * 3, 128)};
    for (int i = 0; i < 10; ++i) video.write(frame);
    video.finish();
  }
  EXPECT_GT(std::filesystem::file_size(file), 0u);
  EXPECT_FALSE(std::filesystem::exists(file.parent_path() / "dyadsim_render_test.partial.mp4"));
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace dyadsim::render
