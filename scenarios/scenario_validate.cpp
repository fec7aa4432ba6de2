// Validation of the parts of a Scenario that no other folder owns, and of what no part
// can check alone (scenario.h, Scenario::validate).
#include <cmath>
#include <stdexcept>
#include <string>

#include "scenarios/scenario.h"
#include "scenarios/scenario_text.h"

namespace dyadsim::scenarios {

namespace {

[[noreturn]] void reject(const std::string& field, double value, const std::string& expected) {
  throw std::invalid_argument(field + " = " + format_number(value) + ": must be " + expected);
}

}  // namespace

void ProtocolParams::validate() const {
  if (dyads < 1) reject("protocol.dyads", dyads, "an integer >= 1");
  if (trials_per_condition < 1)
    reject("protocol.trials_per_condition", trials_per_condition, "an integer >= 1");
  if (!(order_a_probability >= 0.0 && order_a_probability <= 1.0))  // NaN fails too
    reject("protocol.order_a_probability", order_a_probability, "a number in [0, 1]");
  if (robot_alone_trials < 0) reject("protocol.robot_alone_trials", robot_alone_trials, "an integer >= 0");
}

void AnalysisParams::validate() const {
  auto in = [](double v, double lo, double hi, bool lo_open) {
    return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
  };
  if (!in(window, 0.0, 10.0, true)) reject("analysis.window", window, "in (0, 10] s");
  if (!(in(initiative_fraction, 0.0, 1.0, true) && initiative_fraction < 1.0))
    reject("analysis.initiative_fraction", initiative_fraction, "in (0, 1)");
  if (!in(completion_fraction, 0.0, 1.0, true))
    reject("analysis.completion_fraction", completion_fraction, "in (0, 1]");
  if (!in(predictor_time, 0.0, window, true))
    reject("analysis.predictor_time", predictor_time, "in (0, analysis.window] s");
  if (!in(grid_step, 0.0, predictor_time, true))
    reject("analysis.grid_step", grid_step, "in (0, analysis.predictor_time] s");
}

void Scenario::validate() const {
  rig.validate();
  control.validate();
  task.validate();
  protocol.validate();
  analysis.validate();
  humans.validate();
  robot.validate();
  // The paper defines taking the initiative once: a displacement over 30 % of the way from
  // the start to the branch. The robot detects its partner's initiative with it and the
  // analysis finds the first crossing (1C) and fits the robot's start with it: one fact,
  // so two keys that disagree are refused rather than silently measuring another thing.
  if (robot.initiative_fraction != analysis.initiative_fraction)
    reject("robot.initiative_fraction", robot.initiative_fraction,
           "equal to analysis.initiative_fraction = " + format_number(analysis.initiative_fraction) +
               " (the paper's one definition of initiative; set both)");
  // The velocity estimator checks its cutoff against the loop's Nyquist frequency only when
  // a ClosedLoop is built (the same rule, so a run can never fail on it later).
  const double nyquist_hz = 0.5 / rig.control_dt;
  const double cutoff_hz = control.coupling.velocity.cutoff_hz;
  if (!(cutoff_hz <= nyquist_hz))
    reject("coupling.velocity.cutoff_hz", cutoff_hz,
           "<= 1/(2 rig.control_dt) = " + format_number(nyquist_hz) + " Hz");
  const double ticks = task.trial_duration / rig.control_dt;
  if (!(ticks <= kMaxTrialTicks))
    reject("rig.control_dt", rig.control_dt,
           ">= task.trial_duration / " + format_number(kMaxTrialTicks) + " = " +
               format_number(task.trial_duration / kMaxTrialTicks) + " s: a trial of " +
               format_number(task.trial_duration) + " s would take " + format_number(ticks) + " ticks, more than " +
               format_number(kMaxTrialTicks) + " (an hour at 1 kHz)");
}

}  // namespace dyadsim::scenarios
