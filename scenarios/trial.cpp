#include "scenarios/trial.h"

#include <algorithm>
#include <cmath>

#include "agents/scripted.h"
#include "controllers/closed_loop.h"
#include "scenarios/screen.h"

namespace dyadsim::scenarios {

AgentFactory scripted_agents() {
  return [](const TrialSpec&, int, controllers::Role) {
    return std::make_unique<agents::ScriptedAgent>(agents::ScriptedParams{});
  };
}

namespace {

// The task's structure as events, up to time `until`.
void add_task_events(const Task& task, double until, std::vector<TrialEvent>& out) {
  for (const Choice& c : task.choices()) {
    const std::string type(to_string(c.type));
    if (c.start <= until) out.push_back({c.start, "choice_start", c.index, -1, type});
    if (c.fork <= until) out.push_back({c.fork, "fork", c.index, -1, type});
    if (c.end <= until) out.push_back({c.end, "choice_end", c.index, -1, type});
  }
}

}  // namespace

TrialLog run_trial(const Scenario& sc, const TrialSpec& spec, const AgentFactory& make_agent,
                   const TrialOptions& options) {
  TrialLog log;
  log.spec = spec;
  const Task& task = log.task.emplace(Task::generate(sc.task, spec.key(sim::StreamPurpose::kTask)));
  controllers::ClosedLoop loop(sc.rig, sc.control, spec.condition, spec.key(sim::StreamPurpose::kForceSensorNoise));
  log.topology = loop.topology();
  const int handles = log.topology.layout.handles;

  std::vector<TaskScreen> screens;
  std::vector<std::unique_ptr<agents::Agent>> agents;
  std::vector<std::string> modes;
  std::vector<std::uint64_t> transitions;
  for (int h = 0; h < handles; ++h) {
    screens.emplace_back(task, info_slot(spec.condition, h));
    agents.push_back(make_agent(spec, h, log.topology.roles[h]));
    modes.emplace_back(agents.back()->mode());
    transitions.push_back(agents.back()->transitions());
  }

  const double dt = sc.rig.control_dt;
  const double duration = options.max_duration >= 0.0 ? std::min(options.max_duration, sc.task.trial_duration)
                                                      : sc.task.trial_duration;
  const auto ticks = static_cast<std::int64_t>(std::llround(duration / dt));
  if (options.keep_samples) log.samples.reserve(static_cast<size_t>(ticks));
  std::vector<TrialEvent> agent_events;

  std::array<double, sim::kMaxHandles> force{};
  for (std::int64_t k = 0; k < ticks; ++k) {
    const double t = static_cast<double>(k) * dt;
    for (int h = 0; h < handles; ++h) {
      screens[h].set_now(t);
      const sim::HandleTruth hand = loop.rig().handle(h);
      const agents::Observation obs{.time = t,
                                    .cursor = loop.cursor(h),
                                    .hand_position = hand.tip_position,
                                    .hand_velocity = hand.tip_velocity,
                                    .handle_force = loop.rig().sensors(h).force,
                                    .screen = &screens[h]};
      force[h] = agents[h]->act(obs);
      const std::string_view mode = agents[h]->mode();
      if (mode != modes[h] || agents[h]->transitions() != transitions[h]) {
        transitions[h] = agents[h]->transitions();
        std::string detail = modes[h] + "->" + std::string(mode);
        if (const std::string_view cause = agents[h]->transition_cause(); !cause.empty())
          detail.append(" (").append(cause).append(")");
        agent_events.push_back({t, "mode", -1, h, std::move(detail)});
        modes[h] = mode;
      }
    }
    const bool ok = loop.tick(force);
    if (options.keep_samples && ok) {
      TrialSample s;
      s.time = loop.time();
      for (int h = 0; h < handles; ++h) {
        const sim::HandleTruth hand = loop.rig().handle(h);
        s.position[h] = hand.tip_position;
        s.velocity[h] = hand.tip_velocity;
        s.finger_force[h] = hand.finger_force;
        s.sensed_force[h] = loop.rig().sensors(h).force;
        s.motor_torque[h] = hand.motor_torque;
        s.cursor[h] = loop.cursor(h);
        s.cursor_velocity[h] = loop.cursor_velocity(h);
        s.highlight[h] = task.highlight(info_slot(spec.condition, h), s.time);
      }
      s.path = task.at(s.time);
      log.samples.push_back(s);
    }
    if (!ok) break;
  }
  log.duration = loop.time();
  log.diagnostics = loop.diagnostics();

  add_task_events(task, log.duration, log.events);
  log.events.insert(log.events.end(), agent_events.begin(), agent_events.end());
  if (!log.ok())
    log.events.push_back({log.diagnostics.time, log.diagnostics.diverged ? "diverged" : "saturated", -1, -1,
                          log.diagnostics.what});
  std::stable_sort(log.events.begin(), log.events.end(),
                   [](const TrialEvent& a, const TrialEvent& b) { return a.time < b.time; });
  return log;
}

}  // namespace dyadsim::scenarios
