// The synthetic human: perception delays, traits, tracking, conflict.
#include "agents/human.h"

#include <gtest/gtest.h>

#include "tests/scenario_fixture.h"

#include <cmath>

#include "agents/delay_line.h"
#include "agents/population.h"
#include "scenarios/agent_factory.h"
#include "scenarios/protocol.h"
#include "scenarios/trial.h"

namespace dyadsim::agents {
namespace {

using controllers::Condition;

constexpr double kDt = 0.001;  // s

TEST(DelayLine, AStepReachesTheOutputExactlyOneDelayLater) {
  DelayLine d(0.11, kDt);
  EXPECT_EQ(d.delay_ticks(), 110u);
  for (int k = 0; k < 50; ++k) EXPECT_EQ(d.push(0.0), 0.0);
  for (int k = 0; k < 110; ++k) EXPECT_EQ(d.push(1.0), 0.0) << "tick " << k;
  EXPECT_EQ(d.push(1.0), 1.0);
}

TEST(Population, TraitsAreDeterministicPerSubjectAndDifferBetweenSubjects) {
  const scenarios::Scenario sc;
  const HumanTraits a = scenarios::subject_traits(sc, 0, 3, 1), b = scenarios::subject_traits(sc, 0, 3, 1);
  const HumanTraits c = scenarios::subject_traits(sc, 0, 3, 0), d = scenarios::subject_traits(sc, 0, 4, 1);
  for (const TraitInfo& t : trait_table()) {
    EXPECT_EQ(a.*t.field, b.*t.field) << t.name;
    EXPECT_GE(a.*t.field, t.min) << t.name;
    EXPECT_LE(a.*t.field, t.max) << t.name;
  }
  EXPECT_NE(a.start_mean, c.start_mean);
  EXPECT_NE(a.start_mean, d.start_mean);
}

TEST(Population, DrawsFollowTheDistributionWithinTheRange) {
  PopulationParams p;
  p["start_mean"] = {0.7, 0.1};
  sim::Stream rng({.seed = 2, .purpose = sim::StreamPurpose::kTest});
  double sum = 0, sum2 = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const double v = draw_traits(p, rng).start_mean;
    sum += v;
    sum2 += v * v;
  }
  EXPECT_NEAR(sum / n, 0.7, 0.01);
  EXPECT_NEAR(std::sqrt(sum2 / n - (sum / n) * (sum / n)), 0.1, 0.01);
}

TEST(Population, BadTraitsAreRejectedByKey) {
  PopulationParams p;
  p["visual_delay"].mean = 2.0;
  try {
    p.validate();
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("humans.visual_delay.mean = "), std::string::npos) << e.what();
  }
  p = {};
  p["yield_time"].sd = -1.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

using test::short_scenario;

TEST(Human, AloneTracksTheBodyPathWithAPlausibleError) {
  scenarios::Scenario sc = short_scenario();
  sc.task.choices_per_trial = 0;  // BODY only
  const auto log = scenarios::run_trial(sc, scenarios::single_trial(1, Condition::kAlone), scenarios::make_agents(sc),
                                        {.keep_samples = true});
  ASSERT_TRUE(log.ok()) << log.diagnostics.what;
  double sum = 0.0;
  size_t n = 0;
  for (const auto& s : log.samples)
    if (s.time > 2.0) {
      const double e = s.cursor[0] - s.path.centre;
      sum += e * e;
      ++n;
    }
  const double rms = std::sqrt(sum / n);
  // Tracking a 15 mm bump at 35 mm/s: better than not moving at all (≈ 9 mm RMS) and
  // not implausibly perfect.
  EXPECT_LT(rms, 0.004);
  EXPECT_GT(rms, 0.0002);
}

TEST(Human, TheMoreAssertiveSubjectWinsConflictsMoreOften) {
  // Two humans told opposite sides (OPPO) in HFOP, same start times, one far more
  // assertive (yields only to 3 N over 0.6 s) than the other (0.3 N over 0.1 s).
  scenarios::Scenario sc = short_scenario();
  sc.task.decision_weights = {0.0, 0.0, 1.0};
  for (const char* trait : {"start_mean", "start_sd", "yield_force", "yield_time"}) sc.humans[trait].sd = 0.0;
  sc.humans["start_sd"].mean = 0.02;
  int wins = 0, choices = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    sc.seed = seed;
    const auto spec = scenarios::single_trial(seed, Condition::kHfop);
    auto strong = [&](const scenarios::TrialSpec& s, int h, controllers::Role) -> std::unique_ptr<Agent> {
      HumanTraits t = scenarios::subject_traits(sc, s.replication, s.dyad, h);
      t.yield_force = h == 0 ? 3.0 : 0.3;
      t.yield_time = h == 0 ? 0.6 : 0.1;
      t.detect_force = 3.0;  // neither follows on touch: they meet in conflict
      t.detect_fraction = 0.9;
      return std::make_unique<Human>(t, HumanContext{.subject = h, .dt = sc.rig.control_dt, .x_max = sc.task.x_max},
                                     sim::Stream(s.key(sim::StreamPurpose::kAgent, h)));
    };
    const auto log = scenarios::run_trial(sc, spec, strong, {.keep_samples = true});
    ASSERT_TRUE(log.ok());
    for (const auto& c : log.task->choices()) {
      const auto& s = log.samples.at(static_cast<size_t>((c.merge_start - 0.1) / sc.rig.control_dt));
      const int side0 = c.highlight[0] == scenarios::Highlight::kRight ? 1 : -1;
      wins += s.cursor[0] * side0 > 0;
      ++choices;
    }
  }
  EXPECT_GE(wins, choices * 3 / 4) << wins << " of " << choices;
}

}  // namespace
}  // namespace dyadsim::agents
