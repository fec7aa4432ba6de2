#include "scenarios/trial_io.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <initializer_list>
#include <ostream>
#include <string>
#include <utility>

namespace dyadsim::scenarios {

namespace {

// `tick` and `time_s`, the first two columns of events.csv and samples.csv.
template <class Row>
void add_time_columns(Table& t, const std::vector<Row>& rows, double dt) {
  t.rows = rows.size();
  t.add_integer("tick", [&rows](std::size_t r) { return rows[r].tick; });
  t.add_real("time_s", [&rows, dt](std::size_t r) { return tick_time(rows[r].tick, dt); });
}

// The longest name of an enum's values: a text column's width (Column::width).
template <class Enum>
std::size_t longest_name(std::initializer_list<Enum> values) {
  std::size_t n = 0;
  for (Enum v : values) n = std::max(n, to_string(v).size());
  return n;
}

}  // namespace

Table events_table(const TrialLog& log) {
  const std::vector<TrialEvent>& ev = log.events;
  Table t;
  add_time_columns(t, ev, log.dt);
  t.add_text("kind", [&ev](std::size_t r) -> std::string_view { return ev[r].kind; });
  t.add_integer("choice", [&ev](std::size_t r) { return ev[r].choice; }, -1);
  t.add_integer("handle", [&ev](std::size_t r) { return ev[r].handle; }, -1);
  t.add_text("decision_type", [&ev](std::size_t r) -> std::string_view { return ev[r].decision_type; });
  t.add_text("from", [&ev](std::size_t r) -> std::string_view { return ev[r].from; });
  t.add_text("to", [&ev](std::size_t r) -> std::string_view { return ev[r].to; });
  t.add_text("cause", [&ev](std::size_t r) -> std::string_view { return ev[r].cause; });
  return t;
}

Table samples_table(const TrialLog& log) {
  const std::vector<TrialSample>& s = log.samples;
  Table t;
  add_time_columns(t, s, log.dt);
  t.add_real("path_centre_m", [&s](std::size_t r) { return s[r].path.centre; });
  t.add_real("path_left_m", [&s](std::size_t r) { return s[r].path.left; });
  t.add_real("path_right_m", [&s](std::size_t r) { return s[r].path.right; });
  t.add_text("segment", [&s](std::size_t r) { return to_string(s[r].path.kind); },
             longest_name({SegmentKind::kBody, SegmentKind::kChoice}));
  t.add_integer("choice", [&s](std::size_t r) { return s[r].path.choice; }, -1);
  using Field = std::array<double, sim::kMaxHandles> TrialSample::*;
  static constexpr std::pair<const char*, Field> kPerHandle[] = {
      {"position_m", &TrialSample::position},         {"velocity_m_s", &TrialSample::velocity},
      {"finger_force_N", &TrialSample::finger_force}, {"sensed_force_N", &TrialSample::sensed_force},
      {"motor_torque_N_m", &TrialSample::motor_torque}, {"cursor_m", &TrialSample::cursor}};
  for (int h = 0; h < log.topology.layout.handles; ++h) {
    const std::string prefix = "h" + std::to_string(h) + "_";
    const std::string_view role = controllers::to_string(log.topology.roles[h]);
    t.add_text(prefix + "role", [role](std::size_t) { return role; },
               longest_name({controllers::Role::kHuman, controllers::Role::kRobot}));
    for (const auto& [name, field] : kPerHandle)
      t.add_real(prefix + name, [&s, h, field](std::size_t r) { return (s[r].*field)[h]; });
    t.add_text(prefix + "highlight", [&s, h](std::size_t r) { return to_string(s[r].highlight[h]); },
               longest_name({Highlight::kNone, Highlight::kLeft, Highlight::kRight}));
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
  j["samples"] = log.samples_kept;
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
