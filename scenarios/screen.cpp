#include "scenarios/screen.h"

#include <algorithm>

namespace dyadsim::scenarios {

int info_slot(controllers::Condition c, int handle) {
  switch (c) {
    case controllers::Condition::kHrp:
      // Handles 0, 1 are the humans; 2, 3 their robots (robot k partners human k).
      return handle < 2 ? handle : 1 - (handle - 2);
    case controllers::Condition::kRobotAlone: return 0;
    default: return handle;
  }
}

TaskScreen::TaskScreen(const Task& task, int subject)
    : task_(&task), subject_(subject), horizon_(kPreviewDistance / task.params().scroll_speed) {}

agents::PathSample TaskScreen::path(double t) const {
  const PathPoint p = task_->at(std::min(t, now_ + horizon_));
  return {p.centre, p.left, p.right, p.forked};
}

agents::Side TaskScreen::highlight(double t) const { return task_->highlight(subject_, std::min(t, now_ + horizon_)); }

}  // namespace dyadsim::scenarios
