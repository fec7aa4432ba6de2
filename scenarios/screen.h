// One subject's monitor, as agents may read it: the scrolling path of the task with that
// subject's highlight only. Implements agents::Screen over a Task.
#pragma once

#include "agents/agent.h"
#include "controllers/condition.h"
#include "scenarios/task.h"

namespace dyadsim::scenarios {

// Rows visible ahead of the cursor: a 480 px screen at 80 px per 25 mm shows 150 mm of
// path, i.e. 4.3 s at 35 mm/s. (The render issue makes the screen geometry a parameter.)
inline constexpr double kPreviewDistance = 0.150;  // m on the screen

// Which subject's information (highlights) of the task a handle receives. HFOP and
// ALONE: subject h. HRP: each human keeps its own; its hidden robot gets what the
// partner would have had (the robot "takes the partner's place"). ROBOT_ALONE: subject 0.
int info_slot(controllers::Condition c, int handle);

class TaskScreen : public agents::Screen {
 public:
  TaskScreen(const Task& task, int subject);
  void set_now(double t) { now_ = t; }
  double now() const override { return now_; }
  double preview_horizon() const override { return horizon_; }
  agents::PathSample path(double t) const override;
  agents::Side highlight(double t) const override;
  agents::ChoiceGeometry choice_geometry() const override {
    return {.straight = task_->params().choice_straight, .fork_transition = task_->params().fork_transition};
  }

 private:
  const Task* task_;
  int subject_;
  double horizon_;
  double now_ = 0.0;
};

}  // namespace dyadsim::scenarios
