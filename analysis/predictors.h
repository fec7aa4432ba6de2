// The paper's intention predictors (Intention predictor, Table I). Each predicts the side
// a unit will choose from the window before the motion completes:
//   XT   cursor position at t_stop            XM   mean cursor position over [t_start, t_stop]
//   VT   cursor velocity at t_stop            VM   mean cursor velocity over [t_start, t_stop]
//   FM   mean sum of the partners' finger forces over [t_start, t_stop]
//   SRMS mean signed squared deviation from XM: mean((x − XM)·|x − XM|)
//   1C   the side by which a partner's own handle first leaves [−X_TH, X_TH]
// A prediction is right when its sign is the chosen side. The paper picks t_start and
// t_stop to maximise accuracy; we do the same on a grid, and also report a
// leave-one-dyad-out cross-validated accuracy, which says how much that choice overfits.
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "analysis/choice.h"

namespace dyadsim::analysis {

enum class Predictor { kXT, kXM, kVT, kVM, kFM, kSRMS };
inline constexpr std::array<Predictor, 6> kAllPredictors = {Predictor::kXT, Predictor::kXM, Predictor::kVT,
                                                            Predictor::kVM, Predictor::kFM, Predictor::kSRMS};
std::string_view to_string(Predictor p);
// Its value's SI unit as a column-name suffix (docs/data.md): "m", "m_s", "N", "m2".
std::string_view unit_suffix(Predictor p);
// XT and VT read only t_stop.
bool uses_t_start(Predictor p);

// The predictor's value for one record over [t_start, t_stop] (s from the CHOICE start).
double predictor_value(const ChoiceRecord& r, Predictor p, double t_start, double t_stop);

struct PredictorFit {
  Predictor predictor = Predictor::kXT;
  double t_start = 0.0, t_stop = 0.0;  // s, the window that maximises accuracy
  double accuracy = kNaN;              // on the whole sample, at that window
  double cv_accuracy = kNaN;           // leave-one-dyad-out (NaN with fewer than two dyads)
  int n = 0;
};

// Grid search over t_start < t_stop ≤ t_max in steps of `step` (ties: the earliest
// t_stop, then the earliest t_start).
PredictorFit fit_predictor(const std::vector<const ChoiceRecord*>& sample, Predictor p, double t_max, double step);

struct FirstCrossing {
  double threshold_fraction = 0.0;  // X_TH / X_MAX
  double accuracy = kNaN;           // crossings after `until` (or none) count as wrong
  double mean_time = kNaN;          // s, over the choices that crossed by `until`
  int crossed = 0, n = 0;
};
FirstCrossing first_crossing(const std::vector<const ChoiceRecord*>& sample, double threshold_fraction,
                             double x_max, double until);

// Accuracy as a function of analysis time: for each t_stop on the grid, each predictor's
// best accuracy over t_start, and 1C's accuracy counting crossings up to t_stop.
struct AccuracyCurve {
  std::vector<double> time;                        // s
  std::array<std::vector<double>, 6> predictors;   // in kAllPredictors order
  std::vector<double> first_crossing;
};
AccuracyCurve accuracy_vs_time(const std::vector<const ChoiceRecord*>& sample, double threshold_fraction,
                               double x_max, double t_max, double step);

}  // namespace dyadsim::analysis
