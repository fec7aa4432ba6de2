#include "controllers/closed_loop.h"

#include <sstream>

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
  const std::int64_t clipped_before = rig_.diagnostics().saturated_ticks;
  const bool ok = rig_.step(last_.command);
  if (ok && (last_.saturated || rig_.diagnostics().saturated_ticks != clipped_before)) ++saturated_ticks_;
  return ok;
}

sim::Diagnostics ClosedLoop::diagnostics() const {
  sim::Diagnostics d = rig_.diagnostics();
  d.saturated_ticks = saturated_ticks_;
  const std::int64_t ticks = rig_.tick();
  const double limit = rig_.params().saturation_limit;
  if (!d.diverged && static_cast<double>(saturated_ticks_) > limit * static_cast<double>(ticks)) {
    std::ostringstream os;
    os << "a motor sat at its torque limit in " << 100.0 * static_cast<double>(saturated_ticks_) / static_cast<double>(ticks)
       << " % of the ticks (" << saturated_ticks_ << " of " << ticks << "), more than rig.saturation_limit = "
       << limit << ": the controller no longer controls";
    d.saturated = true;
    d.time = rig_.time();
    d.what = os.str();
  }
  return d;
}

void ClosedLoop::set_state(const State& s) {
  rig_.set_state(s.rig);
  controller_.set_state(s.controller);
  last_ = s.last;
  saturated_ticks_ = s.saturated_ticks;
}

}  // namespace dyadsim::controllers
