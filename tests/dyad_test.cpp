// The synthetic dyads against published findings on physically coupled human dyads that the
// paper does not test (docs/humans.md, "Beyond the paper"). Nothing in the model is fitted to
// them: they follow from the mechanisms (impedance around a wandering intent, motor noise,
// the rigid coupling of HFOP), and these tests say they still do.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "scenarios/agent_factory.h"
#include "scenarios/protocol.h"
#include "scenarios/trial.h"
#include "tests/scenario_fixture.h"

namespace dyadsim {
namespace {

using controllers::Condition;

constexpr double kSettle = 2.0;  // s: the start, while the hands find the path, is left out
constexpr int kDyads = 6;        // seeds 1..6, each a dyad of two subjects

// One trial of the seed's two subjects (the same persons in every condition), samples kept.
scenarios::TrialLog trial(scenarios::Scenario sc, std::uint64_t seed, Condition c) {
  sc.seed = seed;
  auto log = scenarios::run_trial(sc, scenarios::single_trial(seed, c), scenarios::make_agents(sc),
                                  {.keep_samples = true});
  EXPECT_TRUE(log.ok()) << log.diagnostics.what;
  return log;
}

// One BODY-only trial.
scenarios::TrialLog body_trial(std::uint64_t seed, Condition c) {
  scenarios::Scenario sc = test::short_scenario();
  sc.task.choices_per_trial = 0;
  return trial(sc, seed, c);
}

// m, RMS of the cursor handle h's holder sees against the path.
double tracking_rms(const scenarios::TrialLog& log, int h) {
  double sum = 0.0;
  int n = 0;
  for (const auto& s : log.samples)
    if (s.time > kSettle) sum += std::pow(s.cursor[h] - s.path.centre, 2), ++n;
  return std::sqrt(sum / n);
}

// N, the mean over the trial of Σ|F| over the handles, and of |ΣF|.
struct Forces {
  double total = 0.0, net = 0.0;
};
Forces forces(const scenarios::TrialLog& log) {
  Forces f;
  int n = 0;
  for (const auto& s : log.samples)
    if (s.time > kSettle) {
      f.total += std::abs(s.finger_force[0]) + std::abs(s.finger_force[1]);
      f.net += std::abs(s.finger_force[0] + s.finger_force[1]);
      ++n;
    }
  f.total /= n;
  f.net /= n;
  return f;
}

// Ganesh, Takagi, Osu, Yoshioka, Kawato & Burdet 2014, "Two is better than one: physical
// interactions improve motor performance in humans" (Sci Rep 4:3824): coupled, each partner
// tracks better than alone, the better partner too. Here the rigid coupling averages the two
// subjects' independent intent wanders and motor noise.
TEST(Dyad, TwoAreBetterThanOneBothPartnersTrackBetterCoupledThanAlone) {
  for (std::uint64_t seed = 1; seed <= kDyads; ++seed) {
    const double dyad = tracking_rms(body_trial(seed, Condition::kHfop), 0);
    const auto alone = body_trial(seed, Condition::kAlone);
    const double better = std::min(tracking_rms(alone, 0), tracking_rms(alone, 1));
    EXPECT_LT(dyad, better) << "seed " << seed << ": the dyad " << dyad << " m against the better partner alone "
                            << better << " m";
  }
}

// Reed, Peshkin, Hartmann, Patton, Vishton & Grabowecky 2005 (IEEE ICORR); van der Wel,
// Knoblich & Sebanz 2011 (J Exp Psychol Hum Percept Perform 37:1420): physically coupled
// partners push against each other; most of their force cancels, and a dyad exerts more
// force than its members alone for the same motion.
TEST(Dyad, CoupledPartnersPushAgainstEachOther) {
  for (std::uint64_t seed = 1; seed <= kDyads; ++seed) {
    const Forces dyad = forces(body_trial(seed, Condition::kHfop));
    const Forces alone = forces(body_trial(seed, Condition::kAlone));
    EXPECT_LT(dyad.net, 0.5 * dyad.total) << "seed " << seed << ": most of the dyad's force cancels";
    EXPECT_GT(dyad.total, 2.0 * alone.total) << "seed " << seed;
  }
}

// The opposing force is small: a few tenths of a newton in tracking (Reed et al. 2005), far
// from what a finger can push (the paper: efforts below 5 N). After a conflict the partners
// do not stay locked against each other: the one held on the wrong branch has pushed at
// its force limit, and its visual correction does not wind up meanwhile (human_motor.h).
// Six dyads, 60 s HFOP trials of six OPPO choices each: in the BODY parts between them,
// both push against each other with more than 1 N for under 8 % of the time on average
// (measured: 3.1 %, 0.7-7.8 % by dyad; with a correction that winds up, 25 %, 8-42 %).
TEST(Dyad, AfterAConflictThePartnersStopPushingAgainstEachOther) {
  double share = 0.0;
  for (std::uint64_t seed = 1; seed <= kDyads; ++seed) {
    scenarios::Scenario sc = test::short_scenario();
    sc.task.trial_duration = 60.0;
    sc.task.choices_per_trial = 6;
    sc.task.decision_weights = {0.0, 0.0, 1.0};  // OPPO only
    const auto log = trial(sc, seed, Condition::kHfop);
    int body = 0, locked = 0;
    for (const auto& s : log.samples) {
      if (s.time <= kSettle || s.path.kind != scenarios::SegmentKind::kBody) continue;
      const double f0 = s.finger_force[0], f1 = s.finger_force[1];
      ++body;
      if (f0 * f1 < 0.0 && std::min(std::abs(f0), std::abs(f1)) > 1.0) ++locked;
    }
    ASSERT_GT(body, 0);
    share += static_cast<double>(locked) / body / kDyads;
  }
  EXPECT_LT(share, 0.08) << "share of BODY time locked against each other above 1 N";
}

// s, the mean time the cursor of handle h takes from X_TH (30 % of X_MAX) to the motion's
// end (90 %) on the side it goes, over the trial's choices.
double reach_time(const scenarios::TrialLog& log, const scenarios::Scenario& sc, int h) {
  const double x_th = sc.analysis.initiative_fraction * sc.task.x_max;
  const double x_done = sc.analysis.completion_fraction * sc.task.x_max;
  double sum = 0.0;
  int n = 0;
  for (const auto& e : log.events) {
    if (e.kind != "choice_start") continue;
    double crossed = -1.0, side = 0.0;
    for (const auto& s : log.samples) {
      if (s.time <= e.time) continue;
      if (crossed < 0.0 && std::abs(s.cursor[h]) >= x_th) crossed = s.time, side = s.cursor[h] > 0.0 ? 1.0 : -1.0;
      if (crossed >= 0.0 && s.cursor[h] * side >= x_done) {
        sum += s.time - crossed, ++n;
        break;
      }
    }
  }
  EXPECT_GT(n, 0);
  return sum / n;
}

// Reed, Peshkin, Hartmann, Grabowecky, Patton & Vishton 2006, "Haptically linked dyads: are
// two motor-control systems better than one?" (Psychol Sci 17:365): two people moving one
// rigid crank to a target are faster than individuals. Here both subjects of a pair are
// told the same side (SAME); alone, each reaches for it as a dyad's subject does (its drawn
// start, its minimum-jerk reach: an ALONE subject told it is alone would track the branch
// as drawn instead). Coupled, the follower aims at the leader's estimated goal carried
// forward over its delays (human_perception.h), so the pair moves faster than its members.
// Six dyads, 12 SAME choices each: coupled, the motion from X_TH to 90 % of X_MAX takes
// 0.79-0.94 of the mean of the two alone, 0.86 on average (measured); a follower aiming at
// the goal as felt, a haptic delay late, makes it 0.96-1.12, 1.05 on average (the mutant
// follower-aims-at-the-felt-goal).
TEST(Dyad, PairsReachFasterThanTheirMembersAlone) {
  scenarios::Scenario sc = test::short_scenario();
  sc.task.trial_duration = 120.0;
  sc.task.choices_per_trial = 12;
  sc.task.decision_weights = {1.0, 0.0, 0.0};  // SAME only
  // The seed's two subjects, in both conditions, never told they are alone: alone, they
  // reach at their own start.
  const scenarios::AgentFactory reaching = [&sc](const scenarios::TrialSpec& spec, int h, controllers::Role) {
    return std::unique_ptr<agents::Agent>(scenarios::make_human(sc, spec, h, /*told_alone=*/false));
  };
  double ratios = 0.0;
  for (std::uint64_t seed = 1; seed <= kDyads; ++seed) {
    sc.seed = seed;
    const auto run = [&](Condition c) {
      auto log = scenarios::run_trial(sc, scenarios::single_trial(seed, c), reaching, {.keep_samples = true});
      EXPECT_TRUE(log.ok()) << log.diagnostics.what;
      return log;
    };
    const double dyad = reach_time(run(Condition::kHfop), sc, 0);
    const auto alone = run(Condition::kAlone);
    const double members = 0.5 * (reach_time(alone, sc, 0) + reach_time(alone, sc, 1));
    EXPECT_LT(dyad, members) << "seed " << seed << ": the pair's motion " << dyad << " s against its members' alone "
                             << members << " s";
    ratios += dyad / members / kDyads;
  }
  EXPECT_LT(ratios, 0.95) << "the pair's motion over its members' alone, mean over the dyads";
}
}  // namespace
}  // namespace dyadsim
