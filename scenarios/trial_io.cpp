#include "scenarios/trial_io.h"

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <utility>

namespace dyadsim::scenarios {

Table events_table(const TrialLog& log) {
  const std::vector<TrialEvent>& ev = log.events;
  Table t;
  t.rows = ev.size();
  t.add_real("time", [&ev](std::size_t r) { return ev[r].time; });
  t.add_text("kind", [&ev](std::size_t r) -> std::string_view { return ev[r].kind; });
  t.add_integer("choice", [&ev](std::size_t r) { return ev[r].choice; });
  t.add_integer("handle", [&ev](std::size_t r) { return ev[r].handle; });
  t.add_text("detail", [&ev](std::size_t r) -> std::string_view { return ev[r].detail; });
  return t;
}

Table samples_table(const TrialLog& log) {
  const std::vector<TrialSample>& s = log.samples;
  Table t;
  t.rows = s.size();
  t.add_real("time", [&s](std::size_t r) { return s[r].time; });
  t.add_real("path_centre", [&s](std::size_t r) { return s[r].path.centre; });
  t.add_real("path_left", [&s](std::size_t r) { return s[r].path.left; });
  t.add_real("path_right", [&s](std::size_t r) { return s[r].path.right; });
  t.add_text("kind", [&s](std::size_t r) { return to_string(s[r].path.kind); });
  t.add_integer("choice", [&s](std::size_t r) { return s[r].path.choice; });
  using Field = std::array<double, sim::kMaxHandles> TrialSample::*;
  static constexpr std::pair<const char*, Field> kPerHandle[] = {
      {"position", &TrialSample::position},         {"velocity", &TrialSample::velocity},
      {"finger_force", &TrialSample::finger_force}, {"sensed_force", &TrialSample::sensed_force},
      {"motor_torque", &TrialSample::motor_torque}, {"cursor", &TrialSample::cursor}};
  for (int h = 0; h < log.topology.layout.handles; ++h) {
    const std::string prefix = "h" + std::to_string(h) + "_";
    for (const auto& [name, field] : kPerHandle)
      t.add_real(prefix + name, [&s, h, field](std::size_t r) { return (s[r].*field)[h]; });
    t.add_text(prefix + "highlight", [&s, h](std::size_t r) { return to_string(s[r].highlight[h]); });
  }
  return t;
}

void write_events_csv(const TrialLog& log, std::ostream& os) { write_csv(events_table(log), os); }

void write_samples_csv(const TrialLog& log, std::ostream& os) { write_csv(samples_table(log), os); }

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
