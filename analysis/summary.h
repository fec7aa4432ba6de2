// Everything the paper reports, computed over a sample of recorded choices: predictor
// accuracies (Table I), performance by condition and decision type with the t-tests of
// Tables II and III, leaders' and followers' starting times, dominance in HRP, and the
// robot alone. The result is summary.json's content; the report is drawn from it alone.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "analysis/choice.h"
#include "analysis/predictors.h"
#include "scenarios/scenario.h"
#include "scenarios/table.h"

namespace dyadsim::analysis {

struct Analysis {
  nlohmann::ordered_json summary;          // summary.json
  std::vector<PredictorFit> predictors;    // at the chosen windows, for choices.csv
  AccuracyCurve accuracy_curve;            // for the plots
  std::vector<FirstCrossing> threshold_sweep;
  double rms_max = kNaN;                   // m
};

// `records` are all recorded choices (training included); the analysed sample follows
// scenario.analysis.include_training. Fills each record's performance.
Analysis analyse(std::vector<ChoiceRecord>& records, const scenarios::Scenario& scenario);

// choices.csv: one row per recorded choice, one column per variable (tidy); NaN as NA.
// The table reads `records` and `a`, which must outlive it.
scenarios::Table choices_table(const std::vector<ChoiceRecord>& records, const Analysis& a);
void write_choices_csv(const std::vector<ChoiceRecord>& records, const Analysis& a, std::ostream& os);

}  // namespace dyadsim::analysis
