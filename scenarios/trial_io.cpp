#include "scenarios/trial_io.h"

#include <nlohmann/json.hpp>

#include <charconv>
#include <ostream>

namespace dyadsim::scenarios {

namespace {

void put(std::ostream& os, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  os.write(buf, r.ptr - buf);
}

}  // namespace

void write_events_csv(const TrialLog& log, std::ostream& os) {
  os << "time,kind,choice,handle,detail\n";
  for (const TrialEvent& e : log.events) {
    put(os, e.time);
    os << ',' << e.kind << ',' << e.choice << ',' << e.handle << ',' << e.detail << '\n';
  }
}

void write_samples_csv(const TrialLog& log, std::ostream& os) {
  const int n = log.topology.layout.handles;
  os << "time,path_centre,path_left,path_right,kind,choice";
  for (int h = 0; h < n; ++h)
    for (const char* c : {"position", "velocity", "finger_force", "sensed_force", "motor_torque", "cursor", "highlight"})
      os << ",h" << h << '_' << c;
  os << '\n';
  for (const TrialSample& s : log.samples) {
    put(os, s.time);
    for (double v : {s.path.centre, s.path.left, s.path.right}) {
      os << ',';
      put(os, v);
    }
    os << ',' << to_string(s.path.kind) << ',' << s.path.choice;
    for (int h = 0; h < n; ++h) {
      for (double v : {s.position[h], s.velocity[h], s.finger_force[h], s.sensed_force[h], s.motor_torque[h], s.cursor[h]}) {
        os << ',';
        put(os, v);
      }
      os << ',' << to_string(s.highlight[h]);
    }
    os << '\n';
  }
}

void write_trial_json(const TrialLog& log, const Scenario& sc, std::ostream& os) {
  nlohmann::ordered_json j;
  j["trial"] = log.spec.name();
  j["condition"] = controllers::to_string(log.spec.condition);
  j["seed"] = log.spec.seed;
  j["replication"] = log.spec.replication;
  j["dyad"] = log.spec.dyad;
  j["session_index"] = log.spec.session_index;
  j["training"] = log.spec.training;
  j["order"] = std::string(1, log.spec.order);
  j["duration_s"] = log.duration;
  j["planned_duration_s"] = sc.task.trial_duration;
  j["handles"] = log.topology.layout.handles;
  j["objects"] = log.topology.layout.objects;
  j["events"] = log.events.size();
  j["samples"] = log.samples.size();
  j["diagnostics"] = {{"ok", log.ok()},
                      {"diverged", log.diagnostics.diverged},
                      {"divergence_time_s", log.diagnostics.diverged ? nlohmann::ordered_json(log.diagnostics.time) : nullptr},
                      {"divergence", log.diagnostics.diverged ? nlohmann::ordered_json(log.diagnostics.what) : nullptr},
                      {"saturated_ticks", log.diagnostics.saturated_ticks},
                      {"saturated", log.diagnostics.saturated},
                      {"saturation", log.diagnostics.saturated ? nlohmann::ordered_json(log.diagnostics.what) : nullptr}};
  os << j.dump(2) << '\n';
}

}  // namespace dyadsim::scenarios
