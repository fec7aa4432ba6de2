#include "analysis/extract.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "scenarios/screen.h"

namespace dyadsim::analysis {

namespace {

// First time |x| leaves [−x_th, x_th], and the side it left by.
std::pair<double, Side> first_exit(const ChoiceWindow& w, const std::vector<double>& x, double x_th) {
  for (size_t k = 0; k < x.size(); ++k)
    if (std::abs(x[k]) > x_th) return {w.time(k), side_of(x[k])};
  return {kNaN, Side::kNone};
}

}  // namespace

void score_choice(ChoiceRecord& r, double x_th, double x_complete) {
  ChoiceWindow& w = r.window;
  if (w.size() == 0) return;
  r.chosen = side_of(w.cursor.back());

  // RMS between cursor and the path the unit ended up on.
  double sum = 0.0;
  for (size_t k = 0; k < w.size(); ++k) {
    const double e = w.cursor[k] - w.target[k];
    sum += e * e;
  }
  r.rms = std::sqrt(sum / static_cast<double>(w.size()));

  // Start times of each partner, and the first crossing among them.
  r.first_crossing_time = kNaN;
  r.first_crossing_side = Side::kNone;
  for (int p = 0; p < r.partners; ++p) {
    const auto [t, side] = first_exit(w, w.position[p], x_th);
    r.start_time[p] = t;
    if (!std::isnan(t) && !(t >= r.first_crossing_time)) {
      r.first_crossing_time = t;
      r.first_crossing_side = side;
    }
  }

  // Motion completion: the cursor reaches x_complete on the chosen side.
  r.completion_time = kNaN;
  if (r.chosen != Side::kNone)
    for (size_t k = 0; k < w.size(); ++k)
      if (w.cursor[k] * sign(r.chosen) >= x_complete) {
        r.completion_time = w.time(k);
        break;
      }

  // Leader: the only partner told the chosen side, else the first to start.
  r.leader = -1;
  if (r.partners == 2) {
    const bool a = r.told[0] == r.chosen && r.chosen != Side::kNone, b = r.told[1] == r.chosen && r.chosen != Side::kNone;
    if (a != b) {
      r.leader = a ? 0 : 1;
    } else {
      const double t0 = r.start_time[0], t1 = r.start_time[1];
      if (!std::isnan(t0) && (std::isnan(t1) || t0 <= t1)) r.leader = 0;
      else if (!std::isnan(t1)) r.leader = 1;
    }
  }
}

std::vector<ChoiceRecord> extract_choices(const scenarios::TrialLog& log, const scenarios::Scenario& sc) {
  if (!log.ok()) throw std::invalid_argument("trial " + log.spec.name() + " diverged: it cannot be scored");
  if (log.samples.empty()) throw std::invalid_argument("trial " + log.spec.name() + " has no samples to score");
  const controllers::Topology& topo = log.topology;
  const double dt = sc.rig.control_dt;
  const double x_th = sc.analysis.initiative_fraction * sc.task.x_max;
  const double x_complete = sc.analysis.completion_fraction * sc.task.x_max;
  const auto n = static_cast<size_t>(std::llround(sc.analysis.window / dt));
  std::vector<ChoiceRecord> out;

  for (const scenarios::Choice& c : log.task->choices()) {
    // Sample k holds the state at (k + 1)·dt: the first sample after the CHOICE start.
    const auto first = static_cast<size_t>(std::floor(c.start / dt + 1e-9));
    if (first + n > log.samples.size()) continue;
    for (int u = 0; u < topo.group_count; ++u) {
      const controllers::Group& g = topo.groups[u];
      ChoiceRecord r;
      r.replication = log.spec.replication;
      r.dyad = log.spec.dyad;
      r.session_index = log.spec.session_index;
      r.trial = log.spec.name();
      r.condition = log.spec.condition;
      r.training = log.spec.training;
      r.unit = u;
      r.choice = c.index;
      r.decision_type = c.type;
      r.partners = g.handle_count;
      for (int p = 0; p < g.handle_count; ++p) {
        r.role[p] = topo.roles[g.handles[p]];
        r.told[p] = c.highlight[scenarios::info_slot(log.spec.condition, g.handles[p])];
      }
      ChoiceWindow& w = r.window;
      w.dt = dt;
      w.t0 = log.samples[first].time - c.start;
      const int h0 = g.handles[0];
      for (size_t k = first; k < first + n; ++k) {
        const scenarios::TrialSample& s = log.samples[k];
        w.cursor.push_back(s.cursor[h0]);
        w.cursor_velocity.push_back(s.cursor_velocity[h0]);
        for (int p = 0; p < g.handle_count; ++p) {
          w.position[p].push_back(s.position[g.handles[p]]);
          w.force[p].push_back(s.finger_force[g.handles[p]]);
        }
      }
      // The target: the centre before the fork, the branch the unit ends on after it.
      const Side chosen = side_of(w.cursor.back());
      for (size_t k = first; k < first + n; ++k) {
        const scenarios::PathPoint& p = log.samples[k].path;
        w.target.push_back(!p.forked ? p.centre : (chosen == Side::kLeft ? p.left : p.right));
      }
      score_choice(r, x_th, x_complete);
      out.push_back(std::move(r));
    }
  }
  return out;
}

double assign_performance(const std::vector<ChoiceRecord*>& records) {
  double rms_max = 0.0;
  for (const ChoiceRecord* r : records)
    if (std::isfinite(r->rms)) rms_max = std::max(rms_max, r->rms);
  for (ChoiceRecord* r : records) r->performance = rms_max > 0.0 ? 1.0 - r->rms / rms_max : kNaN;
  return rms_max;
}

}  // namespace dyadsim::analysis
