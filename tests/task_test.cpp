#include "scenarios/task.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "sim/random.h"

namespace dyadsim::scenarios {
namespace {

// Tolerances, in one place.
constexpr double kTimeTol = 1e-9;         // s: boundaries computed from sums of durations
constexpr double kPositionTol = 1e-12;    // m: positions that are exact by construction
constexpr double kSampleDt = 1e-3;        // s: the simulation's 1 kHz tick
constexpr double kSlopeSlack = 1.0 + 1e-6;  // relative slack on the max-slope bound
constexpr double kFrequencyTol = 0.02;    // absolute, on frequencies from ≥ 16000 draws
constexpr double kTrialFrequencyTol = 0.05;  // absolute, on frequencies from 3000 trials
constexpr int kManySeeds = 1000;

sim::StreamKey task_key(std::uint64_t seed, std::uint32_t trial = 0) {
  return {seed, 0, 0, trial, sim::StreamPurpose::kTask};
}

Task default_task(std::uint64_t seed = 1) { return Task::generate(TaskParams{}, task_key(seed)); }

std::string csv_of(const Task& task, double dt = 0.01) {
  std::ostringstream out;
  write_path_csv(task, dt, out);
  return out.str();
}

std::array<int, 3> count_types(const Task& task) {
  std::array<int, 3> n{};
  for (const Choice& c : task.choices()) ++n[static_cast<std::size_t>(c.type)];
  return n;
}

TEST(TaskTest, DefaultsAreValidAndFillTheTrial) {
  const TaskParams p;
  EXPECT_NO_THROW(p.validate());
  EXPECT_NEAR(p.choice_duration(), 1.0 + 0.2 + 3.0 + 0.5, kTimeTol);
  EXPECT_NEAR(p.body_duration(), (120.0 - 16 * 4.7) / 17.0, kTimeTol);
}

TEST(TaskTest, ChoiceScheduleFitsTheTrial) {
  const Task task = default_task();
  const TaskParams& p = task.params();
  const auto& choices = task.choices();
  ASSERT_EQ(static_cast<int>(choices.size()), p.choices_per_trial);
  double previous_end = 0.0;
  for (const Choice& c : choices) {
    SCOPED_TRACE(c.index);
    EXPECT_GE(c.start, 0.0);
    EXPECT_LE(c.end, p.trial_duration);
    // A BODY part of the derived duration precedes every choice: no overlap.
    EXPECT_NEAR(c.start - previous_end, task.body_duration(), kTimeTol);
    EXPECT_NEAR(c.fork, c.start + 1.0, kTimeTol);
    EXPECT_NEAR(c.hold_start, c.fork + p.fork_transition, kTimeTol);
    EXPECT_NEAR(c.merge_start, c.hold_start + 3.0, kTimeTol);
    EXPECT_NEAR(c.end, c.merge_start + p.merge_transition, kTimeTol);
    EXPECT_EQ(task.choice_at(c.start), c.index);
    EXPECT_EQ(task.choice_at(0.5 * (c.fork + c.end)), c.index);
    EXPECT_EQ(task.at(c.fork).kind, SegmentKind::kChoice);
    EXPECT_EQ(task.at(c.fork).choice, c.index);
    EXPECT_FALSE(task.choice_at(c.start - 0.5 * task.body_duration()).has_value());
    previous_end = c.end;
  }
  // The trailing BODY part closes the trial.
  EXPECT_NEAR(p.trial_duration - previous_end, task.body_duration(), kTimeTol);
  EXPECT_EQ(task.at(previous_end).kind, SegmentKind::kBody);
}

TEST(TaskTest, ForkGeometry) {
  const Task task = default_task(7);
  const double x_max = task.params().x_max;
  for (const Choice& c : task.choices()) {
    SCOPED_TRACE(c.index);
    for (double t = c.start; t < c.fork - kTimeTol; t += 0.1) {  // straight at the centre
      const PathPoint p = task.at(t);
      EXPECT_FALSE(p.forked);
      EXPECT_EQ(p.centre, 0.0);
      EXPECT_EQ(p.left, 0.0);
      EXPECT_EQ(p.right, 0.0);
    }
    EXPECT_TRUE(task.at(c.fork).forked);
    const PathPoint split = task.at(0.5 * (c.fork + c.hold_start));
    EXPECT_LT(split.left, 0.0);
    EXPECT_GT(split.right, 0.0);
    EXPECT_NEAR(split.left, -split.right, kPositionTol);
    for (double t = c.hold_start + kTimeTol; t < c.merge_start; t += 0.1) {  // the hold
      const PathPoint p = task.at(t);
      EXPECT_TRUE(p.forked);
      EXPECT_NEAR(p.left, -x_max, kPositionTol);
      EXPECT_NEAR(p.right, x_max, kPositionTol);
      EXPECT_EQ(p.centre, 0.0);
    }
    // The merge returns to the centre.
    const PathPoint merged = task.at(c.end - 1e-6);
    EXPECT_NEAR(merged.left, 0.0, 1e-9);
    EXPECT_NEAR(merged.right, 0.0, 1e-9);
    const PathPoint after = task.at(c.end);
    EXPECT_FALSE(after.forked);
    EXPECT_NEAR(after.centre, 0.0, kPositionTol);
  }
}

TEST(TaskTest, PathIsContinuousAtTheTickRate) {
  // Documented shapes: raised-cosine BODY bump, quintic smoothstep split and merge.
  const TaskParams p;
  const double max_slope = std::max({std::numbers::pi * p.body_amplitude / p.body_duration(),
                                     1.875 * p.x_max / p.fork_transition,
                                     1.875 * p.x_max / p.merge_transition});
  const double bound = max_slope * kSampleDt * kSlopeSlack;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Task task = default_task(seed);
    PathPoint prev = task.at(0.0);
    EXPECT_EQ(prev.centre, 0.0);
    const auto n = static_cast<int>(std::llround(p.trial_duration / kSampleDt));
    for (int i = 1; i <= n; ++i) {
      const double t = i * kSampleDt;
      const PathPoint cur = task.at(t);
      ASSERT_LE(std::abs(cur.left - prev.left), bound) << "t = " << t;
      ASSERT_LE(std::abs(cur.right - prev.right), bound) << "t = " << t;
      ASSERT_LE(std::abs(cur.centre - prev.centre), bound) << "t = " << t;
      ASSERT_LE(std::abs(cur.left), p.x_max + kPositionTol);
      ASSERT_LE(std::abs(cur.right), p.x_max + kPositionTol);
      if (cur.kind == SegmentKind::kBody) {
        ASSERT_LE(std::abs(cur.centre), p.body_amplitude + kPositionTol);
      }
      prev = cur;
    }
  }
}

TEST(TaskTest, BodyPartsGoBothWays) {
  int left = 0;
  int right = 0;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const Task task = default_task(seed);
    const double mid = 0.5 * task.body_duration();
    const double x = task.at(mid).centre;  // the peak of the first bump
    EXPECT_NEAR(std::abs(x), task.params().body_amplitude, kPositionTol);
    (x < 0.0 ? left : right)++;
  }
  EXPECT_GT(left, 0);
  EXPECT_GT(right, 0);
}

TEST(TaskTest, OutsideTheTrialThePathIsTheCentre) {
  const Task task = default_task();
  for (double t : {-1.0, 120.0, 125.0, std::numeric_limits<double>::quiet_NaN()}) {
    const PathPoint p = task.at(t);
    EXPECT_EQ(p.centre, 0.0);
    EXPECT_FALSE(p.forked);
    EXPECT_EQ(p.kind, SegmentKind::kBody);
    EXPECT_EQ(p.choice, -1);
    EXPECT_FALSE(task.choice_at(t).has_value());
  }
}

TEST(TaskTest, AheadLooksUpThePathFurtherInTime) {
  const Task task = default_task();
  const Choice& c = task.choices()[3];
  const double dy = 0.035;  // 1 s of scrolling at the default speed
  const PathPoint seen = task.ahead(c.hold_start - 1.0 + 0.1, dy);
  EXPECT_TRUE(seen.forked);
  EXPECT_EQ(seen.choice, 3);
}

TEST(TaskTest, BalancedSchemeGivesEachTrialItsQuota) {
  std::array<int, 3> got_six{};
  constexpr int kTrials = 3000;
  for (int s = 0; s < kTrials; ++s) {
    const auto n = count_types(Task::generate(TaskParams{}, task_key(42, s)));
    std::array<int, 3> sorted = n;
    std::sort(sorted.begin(), sorted.end());
    ASSERT_EQ(sorted, (std::array<int, 3>{5, 5, 6}));
    ++got_six[static_cast<std::size_t>(std::max_element(n.begin(), n.end()) - n.begin())];
  }
  for (int k : got_six) {
    EXPECT_NEAR(static_cast<double>(k) / kTrials, 1.0 / 3.0, kTrialFrequencyTol);
  }

  TaskParams p;
  p.decision_weights = {2.0, 1.0, 1.0};
  EXPECT_EQ(count_types(Task::generate(p, task_key(1))), (std::array<int, 3>{8, 4, 4}));
  p.decision_weights = {1.0, 0.0, 1.0};
  EXPECT_EQ(count_types(Task::generate(p, task_key(1))), (std::array<int, 3>{8, 0, 8}));
  p.decision_weights = {1.0, 2.0, 4.0};  // quotas 2.29, 4.57, 9.14: the leftover goes to ONE
  EXPECT_EQ(count_types(Task::generate(p, task_key(1))), (std::array<int, 3>{2, 5, 9}));
}

TEST(TaskTest, BalancedQuotasAreLargestRemaindersForAnyWeights) {
  // For N choices and weights w: quota_k = N w_k / Σw; each type gets floor(quota_k),
  // and the seats left go one each to the largest remainders (equal ones in any order);
  // a zero weight gets nothing.
  sim::Stream rng({.seed = 5, .purpose = sim::StreamPurpose::kTest});
  for (int trial = 0; trial < 300; ++trial) {
    TaskParams p;
    p.choices_per_trial = 3 + static_cast<int>(rng.below(14));
    for (double& w : p.decision_weights) w = rng.uniform() * 10.0;
    if (trial % 5 == 0) p.decision_weights[rng.below(3)] = 0.0;
    const auto& w = p.decision_weights;
    const double total = w[0] + w[1] + w[2];
    if (!(total > 0.0)) continue;
    const auto n = count_types(Task::generate(p, task_key(1, trial)));
    ASSERT_EQ(n[0] + n[1] + n[2], p.choices_per_trial);
    std::array<double, 3> remainder{};
    for (std::size_t k = 0; k < 3; ++k) {
      const double quota = p.choices_per_trial * w[k] / total;
      ASSERT_TRUE(n[k] == std::floor(quota) || n[k] == std::floor(quota) + 1) << "trial " << trial << " type " << k;
      remainder[k] = quota - std::floor(quota);
      if (w[k] == 0.0) {
        ASSERT_EQ(n[k], 0);
      }
    }
    for (std::size_t a = 0; a < 3; ++a)
      for (std::size_t b = 0; b < 3; ++b) {
        const double qa = p.choices_per_trial * w[a] / total, qb = p.choices_per_trial * w[b] / total;
        const bool a_seated = n[a] > std::floor(qa), b_seated = n[b] > std::floor(qb);
        if (a_seated && !b_seated && w[b] > 0.0) {
          ASSERT_GE(remainder[a], remainder[b]) << "trial " << trial << ": a leftover seat skipped a larger remainder";
        }
      }
  }
}

TEST(TaskTest, BalancedSchemeShufflesTheOrder) {
  // The first choice's type should vary between trials.
  std::array<int, 3> first{};
  for (int s = 0; s < 300; ++s) {
    const Task task = Task::generate(TaskParams{}, task_key(s));
    ++first[static_cast<std::size_t>(task.choices()[0].type)];
  }
  for (int k : first) EXPECT_GT(k, 50);
}

TEST(TaskTest, IndependentSchemeFrequenciesFollowTheWeights) {
  TaskParams p;
  p.decision_scheme = DecisionScheme::kIndependent;
  p.decision_weights = {1.0, 2.0, 1.0};
  std::array<int, 3> n{};
  int total = 0;
  bool some_trial_unbalanced = false;
  for (int s = 0; s < kManySeeds; ++s) {
    const auto counts = count_types(Task::generate(p, task_key(s)));
    if (counts != std::array<int, 3>{4, 8, 4}) some_trial_unbalanced = true;
    for (std::size_t k = 0; k < 3; ++k) n[k] += counts[k];
    total += p.choices_per_trial;
  }
  EXPECT_TRUE(some_trial_unbalanced);
  EXPECT_NEAR(static_cast<double>(n[0]) / total, 0.25, kFrequencyTol);
  EXPECT_NEAR(static_cast<double>(n[1]) / total, 0.50, kFrequencyTol);
  EXPECT_NEAR(static_cast<double>(n[2]) / total, 0.25, kFrequencyTol);

  p.decision_weights = {1.0, 0.0, 1.0};
  for (int s = 0; s < 100; ++s) EXPECT_EQ(count_types(Task::generate(p, task_key(s)))[1], 0);
}

TEST(TaskTest, HighlightsFollowTheDecisionType) {
  int left = 0;
  int sides = 0;
  std::array<int, 2> informed_in_one{};
  for (int s = 0; s < kManySeeds; ++s) {
    const Task task = default_task(s);
    for (const Choice& c : task.choices()) {
      const auto [h0, h1] = c.highlight;
      switch (c.type) {
        case DecisionType::kSame:
          ASSERT_EQ(h0, h1);
          ASSERT_NE(h0, Highlight::kNone);
          break;
        case DecisionType::kOppo:
          ASSERT_NE(h0, Highlight::kNone);
          ASSERT_NE(h1, Highlight::kNone);
          ASSERT_NE(h0, h1);
          break;
        case DecisionType::kOne:
          ASSERT_EQ((h0 == Highlight::kNone) + (h1 == Highlight::kNone), 1);
          ++informed_in_one[h0 == Highlight::kNone ? 1 : 0];
          break;
      }
      const Highlight told = h0 != Highlight::kNone ? h0 : h1;
      left += told == Highlight::kLeft;
      ++sides;
    }
  }
  EXPECT_NEAR(static_cast<double>(left) / sides, 0.5, kFrequencyTol);
  const double one_total = informed_in_one[0] + informed_in_one[1];
  EXPECT_NEAR(informed_in_one[0] / one_total, 0.5, kFrequencyTol * 2);

  // The screens show the highlight while the path is forked, nothing elsewhere.
  const Task task = default_task(3);
  for (const Choice& c : task.choices()) {
    for (int subject : {0, 1}) {
      const auto expected = c.highlight[static_cast<std::size_t>(subject)];
      EXPECT_EQ(task.highlight(subject, c.fork), expected);
      EXPECT_EQ(task.highlight(subject, 0.5 * (c.hold_start + c.merge_start)), expected);
      EXPECT_EQ(task.highlight(subject, c.start), Highlight::kNone);
      EXPECT_EQ(task.highlight(subject, c.end), Highlight::kNone);
    }
  }
}

TEST(TaskTest, CursorColourUsesTheClosestPath) {
  const Task task = default_task(5);
  const Choice& c = task.choices()[2];
  // Straight part before the fork: the path is exactly 0.
  const double t0 = c.start + 0.5;
  EXPECT_EQ(task.colour_for(0.002, t0), CursorColour::kGreen);
  EXPECT_EQ(task.colour_for(-0.007, t0), CursorColour::kOrange);
  EXPECT_EQ(task.colour_for(0.020, t0), CursorColour::kRed);
  EXPECT_EQ(task.colour_for(0.005, t0), CursorColour::kOrange);  // bands are [5, 10)
  EXPECT_EQ(task.colour_for(0.010, t0), CursorColour::kRed);

  // In a BODY part the distance is from the moving path.
  const double tb = 0.5 * task.body_duration();
  const double xb = task.at(tb).centre;
  EXPECT_EQ(task.colour_for(xb + 0.002, tb), CursorColour::kGreen);
  EXPECT_EQ(task.colour_for(xb - 0.007, tb), CursorColour::kOrange);
  EXPECT_EQ(task.colour_for(xb + 0.020, tb), CursorColour::kRed);

  // During the hold, the closer branch counts.
  const double th = 0.5 * (c.hold_start + c.merge_start);
  const double x_max = task.params().x_max;
  EXPECT_EQ(task.closest_path(0.010, th), x_max);
  EXPECT_EQ(task.closest_path(-0.010, th), -x_max);
  EXPECT_EQ(task.colour_for(x_max - 0.002, th), CursorColour::kGreen);
  EXPECT_EQ(task.colour_for(-x_max + 0.002, th), CursorColour::kGreen);
  EXPECT_EQ(task.colour_for(-x_max + 0.007, th), CursorColour::kOrange);
  EXPECT_EQ(task.colour_for(x_max + 0.007, th), CursorColour::kOrange);
  EXPECT_EQ(task.colour_for(-x_max + 0.020, th), CursorColour::kRed);
  EXPECT_EQ(task.colour_for(0.0, th), CursorColour::kRed);  // 25 mm from both

  // red_above is a parameter: with 15 mm, 12 mm is still orange.
  TaskParams p;
  p.red_above = 0.015;
  const Task wide = Task::generate(p, task_key(5));
  EXPECT_EQ(wide.colour_for(0.012, wide.choices()[0].start + 0.5), CursorColour::kOrange);
}

TEST(TaskTest, SameKeyGivesByteIdenticalCsv) {
  const std::string a = csv_of(default_task(11));
  const std::string b = csv_of(default_task(11));
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.substr(0, a.find('\n')),
            "time_s,path_centre_m,path_left_m,path_right_m,segment,choice,decision_type,h0_highlight,h1_highlight");
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 12001);  // header + 120 s / 10 ms
  EXPECT_EQ(a.find("-0,"), std::string::npos);
  EXPECT_NE(a.find(",CHOICE,"), std::string::npos);
  EXPECT_NE(a.find(",BODY,NA,NA,"), std::string::npos);  // no choice, no decision type

  EXPECT_NE(a, csv_of(default_task(12)));                           // another seed
  EXPECT_NE(a, csv_of(Task::generate(TaskParams{}, task_key(11, 1))));  // another trial
}

TEST(TaskTest, CsvRoundTripsNumbers) {
  const Task task = default_task(4);
  std::istringstream in(csv_of(task, 0.25));
  std::string line;
  std::getline(in, line);  // header
  for (int i = 0; std::getline(in, line); ++i) {
    const double t = i * 0.25;
    std::istringstream row(line);
    std::string field;
    std::getline(row, field, ',');
    ASSERT_EQ(std::stod(field), t);
    std::getline(row, field, ',');
    ASSERT_EQ(std::stod(field), task.at(t).centre);
    std::getline(row, field, ',');
    ASSERT_EQ(std::stod(field), task.at(t).left);
  }
  std::ostringstream out;
  EXPECT_THROW(write_path_csv(task, 0.0, out), std::invalid_argument);
}

TEST(TaskTest, NoChoicesIsOneLongBody) {
  TaskParams p;
  p.choices_per_trial = 0;
  const Task task = Task::generate(p, task_key(1));
  EXPECT_TRUE(task.choices().empty());
  EXPECT_DOUBLE_EQ(task.body_duration(), p.trial_duration);
  EXPECT_EQ(task.at(60.0).kind, SegmentKind::kBody);
}

void expect_rejected(const TaskParams& p, const std::string& field, const std::string& value) {
  try {
    p.validate();
    ADD_FAILURE() << "accepted a bad " << field;
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(field), std::string::npos) << what;
    EXPECT_NE(what.find(value), std::string::npos) << what;
  }
  EXPECT_THROW(Task::generate(p, task_key(1)), std::invalid_argument);
}

TEST(TaskTest, ValidateRejectsBadValues) {
  TaskParams p;
  p.scroll_speed = -0.035;
  expect_rejected(p, "task.scroll_speed", "-0.035");
  p = {};
  p.scroll_speed = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(p, "task.scroll_speed", "nan");
  p = {};
  p.scroll_speed = 1e-300;  // ran for ever
  expect_rejected(p, "task.scroll_speed", "1e-300");
  p = {};
  p.trial_duration = 0.0;
  expect_rejected(p, "task.trial_duration", "= 0:");
  p = {};
  p.trial_duration = 1e16;  // ran 0 s with ok: true
  expect_rejected(p, "task.trial_duration", "= 1e+16:");
  p = {};
  p.choices_per_trial = 2'000'000'000;
  expect_rejected(p, "task.choices_per_trial", "= 2000000000:");
  p = {};
  p.choices_per_trial = 26;  // 26 × 4.7 s > 120 s: no room for BODY parts
  expect_rejected(p, "task.choices_per_trial", "26");
  p = {};
  p.choices_per_trial = -1;
  expect_rejected(p, "task.choices_per_trial", "-1");
  p = {};
  p.decision_weights = {1.0, -1.0, 1.0};
  expect_rejected(p, "task.decision_weights[1]", "-1");
  p = {};
  p.decision_weights = {0.0, 0.0, 0.0};
  expect_rejected(p, "task.decision_weights", "= 0:");
  p = {};
  p.red_above = 0.004;
  expect_rejected(p, "task.red_above", "0.004");
  p = {};
  p.fork_transition = 0.0;
  expect_rejected(p, "task.fork_transition", "= 0:");
  p = {};
  p.x_max = std::numeric_limits<double>::infinity();
  expect_rejected(p, "task.x_max", "inf");
}

TEST(TaskTest, NamesRoundTrip) {
  for (DecisionType t : {DecisionType::kSame, DecisionType::kOne, DecisionType::kOppo}) {
    EXPECT_EQ(decision_type_from_string(to_string(t)), t);
  }
  EXPECT_EQ(to_string(DecisionType::kOppo), "OPPO");
  EXPECT_FALSE(decision_type_from_string("same").has_value());
  EXPECT_EQ(decision_scheme_from_string("independent"), DecisionScheme::kIndependent);
  EXPECT_EQ(to_string(Highlight::kNone), "none");
  EXPECT_EQ(to_string(SegmentKind::kChoice), "CHOICE");
  EXPECT_EQ(to_string(CursorColour::kOrange), "orange");
}

}  // namespace
}  // namespace dyadsim::scenarios
