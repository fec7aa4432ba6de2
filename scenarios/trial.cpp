#include "scenarios/trial.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "agents/scripted.h"

namespace dyadsim::scenarios {

AgentFactory scripted_agents() {
  return [](const TrialSpec&, int, controllers::Role) {
    return std::make_unique<agents::ScriptedAgent>(agents::ScriptedParams{});
  };
}

std::string TrialEvent::detail() const {
  if (!decision_type.empty()) return decision_type;
  if (from.empty() && to.empty()) return cause;
  std::string d = from + "->" + to;
  if (!cause.empty()) d.append(" (").append(cause).append(")");
  return d;
}

namespace {

// The task's structure as events, up to time `until`.
void add_task_events(const Task& task, double until, double dt, std::vector<TrialEvent>& out) {
  auto add = [&](double t, const char* kind, const Choice& c) {
    if (t <= until)
      out.push_back({.time = t, .tick = std::llround(t / dt), .kind = kind, .choice = c.index,
                     .decision_type = std::string(to_string(c.type))});
  };
  for (const Choice& c : task.choices()) {
    add(c.start, "choice_start", c);
    add(c.fork, "fork", c);
    add(c.end, "choice_end", c);
  }
}

}  // namespace

struct TrialRunner::Snapshot {
  controllers::ClosedLoop::State loop;
  std::vector<std::shared_ptr<const agents::Agent>> agents;
  std::vector<std::string> modes;
  std::vector<std::uint64_t> transitions;
  std::vector<TrialEvent> agent_events;
  std::size_t samples = 0;
  std::int64_t tick = 0;
  bool diverged = false;
};

TrialRunner::TrialRunner(const Scenario& sc, const TrialSpec& spec, const AgentFactory& make_agent,
                         const TrialOptions& options)
    : dt_(sc.rig.control_dt),
      keep_samples_(options.keep_samples),
      sink_(options.sample_sink),
      sink_rows_(std::max<std::size_t>(1, options.sink_rows)) {
  log_.spec = spec;
  log_.dt = dt_;
  const Task& task = log_.task.emplace(Task::generate(sc.task, spec.key(sim::StreamPurpose::kTask)));
  loop_ = std::make_unique<controllers::ClosedLoop>(sc.rig, sc.control, spec.condition,
                                                    spec.key(sim::StreamPurpose::kForceSensorNoise));
  log_.topology = loop_->topology();
  const int handles = log_.topology.layout.handles;
  for (int h = 0; h < handles; ++h) {
    screens_.emplace_back(task, info_slot(spec.condition, h));
    agents_.push_back(make_agent(spec, h, log_.topology.roles[h]));
    modes_.emplace_back(agents_.back()->mode());
    transitions_.push_back(agents_.back()->transitions());
  }
  const double duration = options.max_duration >= 0.0 ? std::min(options.max_duration, sc.task.trial_duration)
                                                      : sc.task.trial_duration;
  ticks_ = static_cast<std::int64_t>(std::llround(duration / dt_));
  if (keep_samples_) log_.samples.reserve(sink_ ? sink_rows_ : static_cast<size_t>(ticks_));
}

TrialRunner::~TrialRunner() = default;

bool TrialRunner::done() const { return diverged_ || tick_ >= ticks_; }
double TrialRunner::time() const { return loop_->time(); }

bool TrialRunner::step() {
  if (done()) return false;
  const Task& task = *log_.task;
  const int handles = log_.topology.layout.handles;
  std::array<double, sim::kMaxHandles> force{};
  const double t = static_cast<double>(tick_) * dt_;
  for (int h = 0; h < handles; ++h) {
    screens_[h].set_now(t);
    const sim::HandleTruth hand = loop_->rig().handle(h);
    const agents::Observation obs{.time = t,
                                  .cursor = loop_->cursor(h),
                                  .hand_position = hand.tip_position,
                                  .hand_velocity = hand.tip_velocity,
                                  .handle_force = loop_->rig().sensors(h).force,
                                  .screen = &screens_[h]};
    force[h] = agents_[h]->act(obs);
    const std::string_view mode = agents_[h]->mode();
    if (mode != modes_[h] || agents_[h]->transitions() != transitions_[h]) {
      transitions_[h] = agents_[h]->transitions();
      agent_events_.push_back({.time = t, .tick = tick_, .kind = "mode", .handle = h, .from = modes_[h],
                               .to = std::string(mode), .cause = std::string(agents_[h]->transition_cause())});
      modes_[h] = mode;
    }
  }
  const bool ok = loop_->tick(force);
  ++tick_;
  if (keep_samples_ && ok) {
    TrialSample s;
    s.tick = tick_;
    s.time = loop_->time();
    for (int h = 0; h < handles; ++h) {
      const sim::HandleTruth hand = loop_->rig().handle(h);
      s.position[h] = hand.tip_position;
      s.velocity[h] = hand.tip_velocity;
      s.finger_force[h] = hand.finger_force;
      s.sensed_force[h] = loop_->rig().sensors(h).force;
      s.motor_torque[h] = hand.motor_torque;
      s.cursor[h] = loop_->cursor(h);
      s.cursor_velocity[h] = loop_->cursor_velocity(h);
      s.highlight[h] = task.highlight(info_slot(log_.spec.condition, h), s.time);
    }
    s.path = task.at(s.time);
    log_.samples.push_back(s);
    ++log_.samples_kept;
    if (sink_ && log_.samples.size() >= sink_rows_) flush_samples();
  }
  diverged_ = !ok;
  return true;
}

void TrialRunner::flush_samples() {
  if (log_.samples.empty()) return;
  sink_(log_);
  log_.samples.clear();
}

std::shared_ptr<const TrialRunner::Snapshot> TrialRunner::snapshot() const {
  if (sink_) throw std::logic_error("trial snapshot: the samples went to a sink and cannot be restored");
  auto s = std::make_shared<Snapshot>();
  s->loop = loop_->state();
  for (std::size_t h = 0; h < agents_.size(); ++h) {
    std::unique_ptr<agents::Agent> copy = agents_[h]->clone();
    if (!copy) throw std::logic_error("trial snapshot: the agent on handle " + std::to_string(h) + " cannot be copied");
    s->agents.push_back(std::move(copy));
  }
  s->modes = modes_;
  s->transitions = transitions_;
  s->agent_events = agent_events_;
  s->samples = log_.samples.size();
  s->tick = tick_;
  s->diverged = diverged_;
  return s;
}

void TrialRunner::restore(const Snapshot& s) {
  loop_->set_state(s.loop);
  for (std::size_t h = 0; h < agents_.size(); ++h) agents_[h] = s.agents[h]->clone();
  modes_ = s.modes;
  transitions_ = s.transitions;
  agent_events_ = s.agent_events;
  log_.samples.resize(std::min(log_.samples.size(), s.samples));
  log_.samples_kept = log_.samples.size();
  tick_ = s.tick;
  diverged_ = s.diverged;
}

TrialLog TrialRunner::finish() {
  if (sink_) flush_samples();
  log_.duration = loop_->time();
  log_.diagnostics = loop_->diagnostics();
  add_task_events(*log_.task, log_.duration, dt_, log_.events);
  log_.events.insert(log_.events.end(), agent_events_.begin(), agent_events_.end());
  if (!log_.ok())
    log_.events.push_back({.time = log_.diagnostics.time, .tick = std::llround(log_.diagnostics.time / dt_),
                           .kind = log_.diagnostics.diverged ? "diverged" : "saturated",
                           .cause = log_.diagnostics.what});
  std::stable_sort(log_.events.begin(), log_.events.end(),
                   [](const TrialEvent& a, const TrialEvent& b) { return a.time < b.time; });
  return std::move(log_);
}

TrialLog run_trial(const Scenario& sc, const TrialSpec& spec, const AgentFactory& make_agent,
                   const TrialOptions& options) {
  TrialRunner runner(sc, spec, make_agent, options);
  while (runner.step()) {
  }
  return runner.finish();
}

}  // namespace dyadsim::scenarios
