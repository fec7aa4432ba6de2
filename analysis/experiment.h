// The paper's experiment end to end: expand the protocol, run every trial (jobs at a
// time), extract and score each trial's choices in its worker, and analyse the sample.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/report.h"
#include "analysis/summary.h"
#include "scenarios/scenario.h"
#include "scenarios/trial.h"

namespace dyadsim::analysis {

struct DivergedTrial {
  std::string trial;
  double time = 0.0;  // s
  std::string what;
};

// "2 trial(s) diverged and were not scored: d0_HFOP at 3.2 s (what); ..." (the first 5).
std::string describe_diverged(const std::vector<DivergedTrial>& diverged);

// A run that cannot go on because trials diverged (e.g. no HFOP leader is left to fit the
// robot to): the message names the diverged trials first.
struct DivergedError : std::runtime_error {
  DivergedError(const std::string& what, std::vector<DivergedTrial> d) : std::runtime_error(what), trials(std::move(d)) {}
  std::vector<DivergedTrial> trials;
};

struct Experiment {
  std::vector<ChoiceRecord> records;   // every recorded choice, in protocol order
  std::vector<DivergedTrial> diverged; // reported, never scored
  int trials = 0;
};

// `only`: run just the trials of these conditions (empty: the whole protocol).
Experiment run_experiment(const scenarios::Scenario& sc, const scenarios::AgentFactory& agents, int jobs,
                          int replication = 0, const std::vector<controllers::Condition>& only = {});

}  // namespace dyadsim::analysis

namespace dyadsim::analysis {

// The robot's free parameters fitted from the human-human data, as the paper did ("based on
// the average and standard deviation of the human behavior data"), from the analysed HFOP
// leaders that were told the side the dyad took (docs/robot.md, "Fitted from the humans"):
//  - movement time: each leader's own reach, from its start (X_TH, 30 % of X_MAX) to the
//    completion threshold (90 % of X_MAX), is the part of a minimum-jerk reach between the
//    two fractions; the robot's movement time is the median over the leaders (a median: a
//    leader held back in a conflict reaches late, and is no measure of a reach);
//  - start time: the leaders' crossing times, mean and SD, the onset set earlier by the time
//    the fitted minimum-jerk reach takes to cover X_TH;
//  - CHOICE stiffness: the humans' (the population's mean finger stiffness). The paper's
//    robot is "designed to model human"; an impedance stiffer than its partner's would hold
//    an initiating human back until it gives up, one softer would be dragged around.
struct RobotFit {
  int n = 0;                         // leaders the start time came from
  double leader_mean_s = 0.0, leader_sd_s = 0.0;
  int reaches = 0;                   // leaders the movement time came from
  double movement_time_s = 0.0;      // the robot's fitted movement time
  double onset_offset_s = 0.0;       // subtracted from the crossing mean
  double start_time_mean_s = 0.0, start_time_sd_s = 0.0;  // the robot's fitted parameters
  double choice_stiffness_N_m = 0.0;
};
RobotFit fit_robot(const std::vector<ChoiceRecord>& records, const scenarios::Scenario& sc);
// The robot.* keys the fit sets: a sweep over one of them would be overwritten in every cell.
inline constexpr std::array<std::string_view, 4> kRobotFittedKeys = {
    "robot.start_time_mean_s", "robot.start_time_sd_s", "robot.movement_time_s", "robot.choice_stiffness_N_m"};

// One replication end to end, as `dyadsim reproduce` and `dyadsim batch` run it: the
// experiment, its analysis (summary.json with the robot fit and any diverged trials), and
// the paper's findings checked.
struct Reproduction {
  scenarios::Scenario scenario;  // as run: with the fitted robot
  RobotFit fit;
  Experiment experiment;
  Analysis analysis;
  std::vector<FindingCheck> findings;
};
Reproduction reproduce(const scenarios::Scenario& sc, bool scripted, int jobs, bool fit_robot, int replication = 0);

// The same in two phases. The human phase (HFOP and ALONE trials) does
// not depend on any robot.* key, so a sweep over robot keys runs it once per replication
// and completes it per cell: complete(human_phase(base), cell) == reproduce(cell) whenever
// the cell differs from base in robot.* keys only (tested).
struct HumanPhase {
  Experiment experiment;  // HFOP and ALONE
  bool fit_robot = true, scripted = false;
  int replication = 0;
};
HumanPhase human_phase(const scenarios::Scenario& sc, bool scripted, int jobs, bool fit_robot, int replication);
Reproduction complete(const HumanPhase& phase, const scenarios::Scenario& sc, int jobs);

}  // namespace dyadsim::analysis
