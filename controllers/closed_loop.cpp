#include "controllers/closed_loop.h"

namespace dyadsim::controllers {

ClosedLoop::ClosedLoop(const sim::RigParams& rig, const ControlParams& control,
                       Condition condition, sim::StreamKey noise_key)
    : topology_(controllers::topology(condition)),
      rig_(rig, topology_.layout, noise_key),
      controller_(control.coupling, topology_, rig.handle, rig.control_dt) {}

bool ClosedLoop::tick(const std::array<double, sim::kMaxHandles>& finger_force) {
  std::array<std::int64_t, sim::kMaxHandles> counts{};
  std::array<sim::ObjectTruth, sim::kMaxObjects> objects{};
  const sim::Layout layout = topology_.layout;
  for (int h = 0; h < layout.handles; ++h) counts[h] = rig_.sensors(h).encoder_counts;
  for (int o = 0; o < layout.objects; ++o) objects[o] = rig_.object(o);
  last_ = controller_.update(counts, objects);
  last_.command.finger_force = finger_force;
  return rig_.step(last_.command);
}

void ClosedLoop::set_state(const State& s) {
  rig_.set_state(s.rig);
  controller_.set_state(s.controller);
  last_ = s.last;
}

}  // namespace dyadsim::controllers
