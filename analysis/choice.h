// One recorded choice, as the analysis sees it: the 2 s window around a fork for one
// independent unit (an HFOP dyad, an HRP human-robot pair, an ALONE subject, the robot
// alone), with the time series the paper's predictors and criteria are computed from.
//
// Definitions (paper, "CHOICE Parts analysis"; where it is silent, ours):
//  - Window: from the CHOICE start to 2 s after it (the fork is at 1 s), at 1 kHz.
//  - Partners: the one or two handles tied to the unit's cursor. Partner 0 is the human
//    (or the robot in ROBOT_ALONE), partner 1 the other human (HFOP) or the hidden robot
//    (HRP).
//  - Chosen side: the side of the cursor at the end of the window (1 s after the fork,
//    when the branches are ±X_MAX apart): kNone only if the cursor is exactly at 0.
//  - Target path for RMS: the centre before the fork, the chosen branch after it (the
//    path the unit ended up following).
//  - Threshold X_TH: initiative_fraction × X_MAX (paper: 30 % of the distance between the
//    middle path and a side path).
//  - Start time of a partner: the first time its own handle leaves [−X_TH, X_TH].
//  - First crossing (1C): the first start time among the partners, and its side.
//  - Motion completion: the first time the cursor reaches 90 % of X_MAX on the chosen side.
//  - Leader: when exactly one partner was told the chosen side, that partner (OPPO: the one
//    whose side was taken; ONE: the informed one, if the unit went its way); otherwise the
//    partner that started first. Leader and follower are defined only with two partners.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "agents/agent.h"
#include "controllers/condition.h"
#include "scenarios/task.h"

namespace dyadsim::analysis {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The one side type (agents/agent.h): a highlight, a choice, a crossing. choices.csv codes it
// as sign(): -1 left, +1 right, 0 none (docs/data.md).
using agents::Side;
using agents::side_of;
using agents::sign;

// The window's time series: sample k is at t0 + k·dt seconds after the CHOICE start.
struct ChoiceWindow {
  double dt = 0.001;                   // s
  double t0 = 0.0;                     // s, time of the first sample after the CHOICE start
  std::vector<double> cursor;          // m, the unit's cursor
  std::vector<double> cursor_velocity; // m/s
  std::vector<double> target;          // m, the target path (see above)
  std::array<std::vector<double>, 2> position;  // m, each partner's own handle tip
  std::array<std::vector<double>, 2> force;     // N, each partner's applied finger force
  double time(size_t k) const { return t0 + static_cast<double>(k) * dt; }  // s from start
  size_t size() const { return cursor.size(); }
};

struct ChoiceRecord {
  // Where it comes from.
  int replication = 0;
  int dyad = 0;
  int session_index = 0;
  std::string trial;  // TrialSpec::name()
  controllers::Condition condition = controllers::Condition::kHfop;
  bool training = false;
  int unit = 0;       // 0 or 1 within the trial
  int choice = 0;     // index within the trial
  scenarios::DecisionType decision_type = scenarios::DecisionType::kSame;
  int partners = 1;
  std::array<controllers::Role, 2> role{};
  std::array<Side, 2> told{};  // the side each partner was told (kNone = nothing)

  ChoiceWindow window;

  // Criteria (filled by score_choice).
  Side chosen = Side::kNone;
  double rms = kNaN;          // m
  double performance = kNaN;  // 1 − rms / rms_max, filled over a sample
  std::array<double, 2> start_time{kNaN, kNaN};  // s from the CHOICE start
  double first_crossing_time = kNaN;  // s
  Side first_crossing_side = Side::kNone;
  double completion_time = kNaN;      // s
  int leader = -1;                    // partner index, or -1
};

}  // namespace dyadsim::analysis
