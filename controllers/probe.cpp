#include "controllers/probe.h"

#include <Eigen/Dense>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <ostream>
#include <stdexcept>

#include "sim/kinematics.h"

namespace dyadsim::controllers {

namespace {

[[noreturn]] void reject(const std::string& what, double v, const std::string& expected) {
  throw std::invalid_argument("probe " + what + " = " + std::to_string(v) + ": must be " + expected);
}

double applied_force(const ProbeSpec& s, double t) {
  if (t >= s.duration) return 0.0;
  switch (s.signal) {
    case ProbeSignal::kStep: return s.force;
    case ProbeSignal::kRamp: return s.force * t / s.duration;
    case ProbeSignal::kSweep: {
      // Linear chirp: phase = 2π (f0 t + (f1 − f0) t² / (2 T)).
      const double k = (s.sweep_end_hz - s.sweep_start_hz) / s.duration;
      return s.force * std::sin(2.0 * std::numbers::pi * (s.sweep_start_hz * t + 0.5 * k * t * t));
    }
  }
  return 0.0;
}

// Least-squares fit x(t) = c0 + c1 t + ½ a t²; returns a.
double fit_acceleration(const std::vector<double>& t, const std::vector<double>& x) {
  Eigen::MatrixXd A(t.size(), 3);
  Eigen::VectorXd b(t.size());
  for (size_t i = 0; i < t.size(); ++i) {
    A(i, 0) = 1.0;
    A(i, 1) = t[i];
    A(i, 2) = 0.5 * t[i] * t[i];
    b(i) = x[i];
  }
  return A.colPivHouseholderQr().solve(b)(2);
}

// Largest deviation from the window's mean of the coupling errors of the pushed group.
double envelope(const std::vector<double>& e, size_t from, size_t to) {
  if (to <= from) return 0.0;
  double mean = 0.0;
  for (size_t i = from; i < to; ++i) mean += e[i];
  mean /= static_cast<double>(to - from);
  double m = 0.0;
  for (size_t i = from; i < to; ++i) m = std::max(m, std::abs(e[i] - mean));
  return m;
}

}  // namespace

void ProbeSpec::validate(const Topology& t) const {
  if (!std::isfinite(force) || std::abs(force) > 10.0) reject("--force", force, "finite, |F| <= 10 N");
  if (!(duration > 0.0 && duration <= 600.0)) reject("--duration", duration, "in (0, 600] s");
  if (!(tail >= 0.05 && tail <= 60.0)) reject("--tail", tail, "in [0.05, 60] s");
  if (handle < 0 || handle >= t.layout.handles)
    reject("--handle", handle, "in [0, " + std::to_string(t.layout.handles) + ") for " +
                                   std::string(to_string(t.condition)));
  if (opposing && t.groups[t.group_of_handle[handle]].handle_count < 2)
    throw std::invalid_argument("probe --opposing: handle " + std::to_string(handle) + " in " +
                                std::string(to_string(t.condition)) + " has no partner handle");
  if (!(sweep_start_hz > 0.0) || !std::isfinite(sweep_start_hz)) reject("--sweep-from", sweep_start_hz, "> 0 Hz");
  if (!(sweep_end_hz > 0.0) || !std::isfinite(sweep_end_hz)) reject("--sweep-to", sweep_end_hz, "> 0 Hz");
  if (!(settle >= 0.0 && settle < duration)) reject("--settle", settle, "in [0, duration)");
}

ProbeResult run_probe(const sim::RigParams& rig_params, const ControlParams& control,
                      const ProbeSpec& spec) {
  ClosedLoop loop(rig_params, control, spec.condition, {.seed = spec.seed, .purpose = sim::StreamPurpose::kForceSensorNoise});
  ProbeResult r;
  r.topology = loop.topology();
  spec.validate(r.topology);
  const Group& group = r.topology.groups[r.topology.group_of_handle[spec.handle]];
  const int partner = group.handle_count == 2
                          ? (group.handles[0] == spec.handle ? group.handles[1] : group.handles[0])
                          : -1;

  const double dt = rig_params.control_dt;
  const auto forcing_ticks = static_cast<size_t>(std::llround(spec.duration / dt));
  const auto total_ticks = forcing_ticks + static_cast<size_t>(std::llround(spec.tail / dt));
  r.samples.reserve(total_ticks);
  std::vector<double> coupling_error;  // pushed handle − its object
  coupling_error.reserve(total_ticks);

  for (size_t k = 0; k < total_ticks; ++k) {
    const double f = applied_force(spec, static_cast<double>(k) * dt);
    std::array<double, sim::kMaxHandles> finger{};
    finger[spec.handle] = f;
    if (spec.opposing) finger[partner] = -f;
    const bool ok = loop.tick(finger);
    ProbeSample s;
    s.time = loop.time();
    for (int h = 0; h < r.topology.layout.handles; ++h) s.handles[h] = loop.rig().handle(h);
    for (int o = 0; o < r.topology.layout.objects; ++o) s.objects[o] = loop.rig().object(o);
    coupling_error.push_back(s.handles[spec.handle].tip_position - s.objects[group.object].position);
    r.samples.push_back(s);
    if (!ok) break;
  }
  r.diagnostics = loop.diagnostics();
  if (r.diagnostics.diverged) return r;

  // Stability: the free response in the tail decays (or is already at encoder level).
  const size_t tail_from = forcing_ticks, n = coupling_error.size();
  const size_t window = std::min<size_t>(50, (n - tail_from) / 2);
  const double first = envelope(coupling_error, tail_from, tail_from + window);
  const double last = envelope(coupling_error, n - window, n);
  r.stable = last <= first || last <= 2.0 * sim::encoder_step_tip(rig_params.handle);

  const sim::HandleParams& hp = rig_params.handle;
  if (spec.signal == ProbeSignal::kStep && !spec.opposing) {
    std::vector<double> t, x;
    double mean_v = 0.0;
    for (size_t k = 0; k < forcing_ticks; ++k) {
      if (r.samples[k].time <= spec.settle) continue;
      t.push_back(r.samples[k].time);
      x.push_back(r.samples[k].handles[spec.handle].tip_position);
      mean_v += r.samples[k].handles[spec.handle].tip_velocity;
    }
    mean_v /= static_cast<double>(t.size());
    // Friction of every handle in the group, moving together, referred to the tip.
    const double n_tip = hp.ratio() / hp.handle_radius;
    const double friction = group.handle_count * (std::copysign(hp.coulomb_friction, spec.force) * n_tip +
                                                  hp.viscous_friction * n_tip * n_tip * mean_v);
    r.effective_mass = (spec.force - friction) / fit_acceleration(t, x);
    r.expected_effective_mass = rig_params.object.mass + group.handle_count * hp.effective_mass();
  }
  if (spec.opposing) {
    double worst = 0.0;
    for (size_t k = 0; k < forcing_ticks; ++k)
      worst = std::max(worst, std::abs(r.samples[k].handles[spec.handle].tip_position -
                                       r.samples[k].handles[partner].tip_position));
    const ProbeSample& end = r.samples[forcing_ticks - 1];
    r.max_handle_mismatch = worst;
    r.final_handle_mismatch = std::abs(end.handles[spec.handle].tip_position - end.handles[partner].tip_position);
    r.coupling_stiffness = std::abs(spec.force) / worst;
  }
  return r;
}

void write_probe_csv(const ProbeResult& r, std::ostream& os) {
  const sim::Layout l = r.topology.layout;
  // samples.csv's names for the same quantities, with their units (docs/data.md).
  os << "time_s";
  for (int h = 0; h < l.handles; ++h)
    os << ",h" << h << "_position_m,h" << h << "_velocity_m_s,h" << h << "_finger_force_N,h" << h << "_motor_torque_N_m";
  for (int o = 0; o < l.objects; ++o) os << ",obj" << o << "_position_m,obj" << o << "_velocity_m_s";
  os << '\n';
  // Shortest round-trip formatting: byte-identical files for identical runs.
  char buf[32];
  auto put = [&](double v) {
    auto res = std::to_chars(buf, buf + sizeof buf, v);
    os << ',';
    os.write(buf, res.ptr - buf);
  };
  for (const ProbeSample& s : r.samples) {
    auto res = std::to_chars(buf, buf + sizeof buf, s.time);
    os.write(buf, res.ptr - buf);
    for (int h = 0; h < l.handles; ++h) {
      put(s.handles[h].tip_position);
      put(s.handles[h].tip_velocity);
      put(s.handles[h].finger_force);
      put(s.handles[h].motor_torque);
    }
    for (int o = 0; o < l.objects; ++o) {
      put(s.objects[o].position);
      put(s.objects[o].velocity);
    }
    os << '\n';
  }
}

}  // namespace dyadsim::controllers
