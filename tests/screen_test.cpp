// A subject's screen: the task's path up to the preview horizon and no further, that
// subject's highlight, and the task's choice geometry passed on unchanged.
#include "scenarios/screen.h"

#include <gtest/gtest.h>

namespace dyadsim::scenarios {
namespace {

Task task_with(double straight, double transition) {
  TaskParams p;
  p.choice_straight = straight;
  p.fork_transition = transition;
  return Task::generate(p, {1, 0, 0, 0, sim::StreamPurpose::kTask});
}

TEST(TaskScreen, ChoiceGeometryIsTheTasks) {
  // Off the defaults (1 s, 0.2 s) and unlike each other.
  const Task task = task_with(0.8, 0.35);
  const TaskScreen screen(task, 0);
  EXPECT_EQ(screen.choice_geometry().straight, 0.8);
  EXPECT_EQ(screen.choice_geometry().fork_transition, 0.35);
}

TEST(TaskScreen, ShowsNothingBeyondThePreviewHorizon) {
  const Task task = task_with(1.0, 0.2);
  TaskScreen screen(task, 0);
  const Choice& c = task.choices().at(2);
  const double horizon = kPreviewDistance / task.params().scroll_speed;
  EXPECT_EQ(screen.preview_horizon(), horizon);
  // The hold's middle, while the horizon is still on the straight part before the fork:
  // not yet on the screen, which shows the horizon's row instead.
  const double t = 0.5 * (c.hold_start + c.merge_start);
  screen.set_now(c.start - horizon);
  ASSERT_TRUE(task.at(t).forked);
  EXPECT_FALSE(screen.path(t).forked);
  EXPECT_EQ(screen.path(t).centre, task.at(screen.now() + horizon).centre);
  EXPECT_EQ(screen.highlight(t), agents::Side::kNone);
  // Once the horizon reaches it, it is there, with the subject's highlight.
  screen.set_now(t - horizon);
  EXPECT_TRUE(screen.path(t).forked);
  EXPECT_EQ(screen.path(t).right, task.at(t).right);
  const Highlight h = task.highlight(0, t);
  EXPECT_EQ(screen.highlight(t), h == Highlight::kLeft    ? agents::Side::kLeft
                                 : h == Highlight::kRight ? agents::Side::kRight
                                                          : agents::Side::kNone);
}

}  // namespace
}  // namespace dyadsim::scenarios
