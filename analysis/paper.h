// The paper's reported values and findings (Roche & Saint-Bauzel), in one table: the report
// prints them beside the simulated ones, check_findings judges a summary by them, sweep
// ranks its cells by them, and docs/analysis.md lists them (report_test keeps it in step).
#pragma once

#include <array>
#include <string_view>

#include "analysis/predictors.h"

namespace dyadsim::analysis::paper {

// Table I: each predictor's accuracy on the HFOP choices at the predictor time.
struct PredictorAccuracy {
  Predictor predictor;
  double accuracy;  // fraction
};
inline constexpr double kPredictorTime_s = 0.9;  // Table I is read 0.9 s after the fork
inline constexpr std::array<PredictorAccuracy, 6> kTableI = {{{Predictor::kXT, 0.8705},
                                                              {Predictor::kVM, 0.8681},
                                                              {Predictor::kVT, 0.8636},
                                                              {Predictor::kFM, 0.8272},
                                                              {Predictor::kXM, 0.7409},
                                                              {Predictor::kSRMS, 0.5343}}};
inline constexpr double kFirstCrossingAccuracy = 0.9423;  // 1C
inline constexpr double kFirstCrossingMeanTime_s = 0.899;
inline constexpr double kFirstCrossingOver = 0.90;  // "over 90 %"

// Motions complete at the predictor time: "about 5 %"; the finding allows up to 10 %.
inline constexpr double kCompletedAtPredictorTime = 0.05, kCompletedAtPredictorTimeAtMost = 0.10;
// The first crossing precedes the motion's end by at least 0.1 s, 0.20 s on average.
inline constexpr double kCrossingMarginMin_s = 0.1, kCrossingMarginMean_s = 0.20;

inline constexpr double kStartsLevel = 0.001;        // leaders start earlier, p < 0.001
inline constexpr double kHumanLeadFraction = 0.66;   // HRP choices the human led
inline constexpr double kDominanceLevel = 0.005;

// Choices recorded, training included.
inline constexpr int kChoicesHfop = 224, kChoicesAlone = 448, kChoicesHrp = 448;

// A finding of the paper, in report order. Relations (kRelation) read the t-test of the same
// id in summary.json: a > b or a < b at `level`, or a ~ b (p >= 0.05).
enum class Check { kBest, kOver90, kTime, kCompleted, kMargin, kRelation, kStarts, kDominance };
struct Finding {
  std::string_view id, section;
  Check check;
  std::string_view paper;  // the paper's value or relation, as the report prints it
  // kRelation: the cells compared, the relation and its level.
  std::string_view a = {}, b = {};
  char rel = 0;
  double level = 0.0;
  // The statement, for findings other than relations (whose statement is made of a and b).
  std::string_view statement = {};
};

inline constexpr std::array<Finding, 28> kFindings = {{
    {"tableI.1C.best", "Table I", Check::kBest, "94.23 % (best)", {}, {}, 0, 0.0, "1C is the most accurate predictor"},
    {"tableI.1C.over90", "Table I", Check::kOver90, "94.23 %", {}, {}, 0, 0.0, "1C reaches over 90 % accuracy"},
    {"tableI.1C.time", "Table I", Check::kTime, "0.899 s", {}, {}, 0, 0.0, "1C's mean crossing time is at most 0.9 s"},
    {"predictors.completed", "Predictors", Check::kCompleted, "5 %", {}, {}, 0, 0.0,
     "few motions (about 5 %) are complete at 0.9 s"},
    {"predictors.crossing_margin", "Predictors", Check::kMargin, ">= 0.1 s (0.20 s on average)", {}, {}, 0, 0.0,
     "the first crossing comes at least 0.1 s before the motion ends"},
    {"tableII.HFOP.SAME-ONE", "Table II", Check::kRelation, "SAME ~ ONE", "HFOP/SAME", "HFOP/ONE", '~', 0.05},
    {"tableII.HFOP.SAME-OPPO", "Table II", Check::kRelation, "SAME > OPPO **", "HFOP/SAME", "HFOP/OPPO", '>', 0.005},
    {"tableII.HFOP.ONE-OPPO", "Table II", Check::kRelation, "ONE > OPPO **", "HFOP/ONE", "HFOP/OPPO", '>', 0.005},
    {"tableII.HRP.SAME-ONE", "Table II", Check::kRelation, "SAME < ONE *", "HRP/SAME", "HRP/ONE", '<', 0.05},
    {"tableII.HRP.SAME-OPPO", "Table II", Check::kRelation, "SAME ~ OPPO", "HRP/SAME", "HRP/OPPO", '~', 0.05},
    {"tableII.HRP.ONE-OPPO", "Table II", Check::kRelation, "ONE > OPPO **", "HRP/ONE", "HRP/OPPO", '>', 0.005},
    {"tableII.ALONE.SAME-ONE", "Table II", Check::kRelation, "SAME ~ ONE", "ALONE/SAME", "ALONE/ONE", '~', 0.05},
    {"tableII.ALONE.SAME-OPPO", "Table II", Check::kRelation, "SAME ~ OPPO", "ALONE/SAME", "ALONE/OPPO", '~', 0.05},
    {"tableII.ALONE.ONE-OPPO", "Table II", Check::kRelation, "ONE ~ OPPO", "ALONE/ONE", "ALONE/OPPO", '~', 0.05},
    {"tableIII.SAME.ALONE-HFOP", "Table III", Check::kRelation, "ALN > HFOP **", "ALONE/SAME", "HFOP/SAME", '>', 0.005},
    {"tableIII.SAME.HRP-HFOP", "Table III", Check::kRelation, "HRP > HFOP **", "HRP/SAME", "HFOP/SAME", '>', 0.005},
    {"tableIII.ONE.ALONE-HFOP", "Table III", Check::kRelation, "ALN > HFOP **", "ALONE/ONE", "HFOP/ONE", '>', 0.005},
    {"tableIII.ONE.HRP-HFOP", "Table III", Check::kRelation, "HRP > HFOP **", "HRP/ONE", "HFOP/ONE", '>', 0.005},
    {"tableIII.OPPO.ALONE-HFOP", "Table III", Check::kRelation, "ALN > HFOP **", "ALONE/OPPO", "HFOP/OPPO", '>', 0.005},
    {"tableIII.OPPO.HRP-HFOP", "Table III", Check::kRelation, "HRP > HFOP **", "HRP/OPPO", "HFOP/OPPO", '>', 0.005},
    {"tableIII.SAME.ALONE-HRP", "Table III", Check::kRelation, "ALN ~ HRP", "ALONE/SAME", "HRP/SAME", '~', 0.05},
    {"tableIII.ONE.ALONE-HRP", "Table III", Check::kRelation, "ALN < HRP **", "ALONE/ONE", "HRP/ONE", '<', 0.005},
    {"tableIII.OPPO.ALONE-HRP", "Table III", Check::kRelation, "ALN > HRP *", "ALONE/OPPO", "HRP/OPPO", '>', 0.05},
    {"starts.HFOP.leader-follower", "Starting times", Check::kStarts, "leader < follower, p < 0.001", "HFOP", {}, 0,
     kStartsLevel, "leaders start earlier than followers in HFOP"},
    {"starts.HRP.leader-follower", "Starting times", Check::kStarts, "leader < follower, p < 0.001", "HRP", {}, 0,
     kStartsLevel, "leaders start earlier than followers in HRP"},
    {"dominance.HRP.human", "Dominance", Check::kDominance, "66 % human, p < 0.005", {}, {}, 0, kDominanceLevel,
     "in HRP the human leads most choices"},
    {"robot_alone.HFOP", "Robot alone", Check::kRelation, "robot > HFOP, p < 0.001", "ROBOT_ALONE", "HFOP", '>', 0.001},
    {"robot_alone.ALONE", "Robot alone", Check::kRelation, "robot < ALONE, p < 0.001", "ROBOT_ALONE", "ALONE", '<', 0.001},
}};

}  // namespace dyadsim::analysis::paper
