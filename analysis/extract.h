// From a trial's log to its recorded choices: one ChoiceRecord per CHOICE part and
// independent unit, with its window and every per-choice criterion (analysis/choice.h).
#pragma once

#include <vector>

#include "analysis/choice.h"
#include "scenarios/scenario.h"
#include "scenarios/trial.h"

namespace dyadsim::analysis {

// The log must hold samples (TrialOptions::keep_samples) and must not have diverged
// (throws std::invalid_argument otherwise: a diverged run is never scored). A choice whose
// window runs past the end of the log is left out.
std::vector<ChoiceRecord> extract_choices(const scenarios::TrialLog& log, const scenarios::Scenario& scenario);

// Fills the criteria of a record from its window: chosen side, target, RMS, start times,
// first crossing, completion, leader. x_th and x_complete in m.
void score_choice(ChoiceRecord& r, double x_th, double x_complete);

// Performance = 1 − RMS / RMS_max, RMS_max over the records given (the sample analysed,
// all conditions together, as the paper's "whole sample of trials"). Returns RMS_max.
double assign_performance(const std::vector<ChoiceRecord*>& records);

}  // namespace dyadsim::analysis
