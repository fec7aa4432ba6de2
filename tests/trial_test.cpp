#include "scenarios/trial.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/scenario_fixture.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <streambuf>

#include "scenarios/agent_factory.h"
#include "scenarios/samples_writer.h"
#include "scenarios/screen.h"
#include "scenarios/trial_io.h"

namespace dyadsim::scenarios {
namespace {

using controllers::Condition;

using test::short_scenario;

// A scripted finger (300 N/m) through the coupling ends within this of its branch.
constexpr double kBranchTol = 0.005;  // m, the paper's "green" band

std::string events_csv(const TrialLog& log) {
  std::ostringstream os;
  write_events_csv(log, os);
  return os.str();
}

std::string samples_csv(const TrialLog& log) {
  std::ostringstream os;
  write_samples_csv(log, os);
  return os.str();
}

TEST(Trial, AgentsAndAnalysisShareTheChoiceGeometryOfTheTask) {
  // The CHOICE's straight part is the task's (task.choice_straight): with 0.7 s instead of
  // 1 s, every human and the robot start their CHOICE at the task's CHOICE start, which is
  // where the analysis window starts (extract.cpp reads Choice::start), within one tick.
  Scenario sc = short_scenario();
  apply_override(sc, "task.choice_straight=0.7");
  sc.validate();
  const TrialLog log = run_trial(sc, single_trial(2, Condition::kHrp), make_agents(sc), {.keep_samples = true});
  ASSERT_TRUE(log.ok()) << log.diagnostics.what;
  ASSERT_FALSE(log.task->choices().empty());
  for (const Choice& c : log.task->choices()) {
    EXPECT_NEAR(c.fork - c.start, 0.7, 1e-9);
    for (int h = 0; h < log.topology.humans + log.topology.robots; ++h) {
      const auto e = std::find_if(log.events.begin(), log.events.end(), [&](const TrialEvent& ev) {
        return ev.kind == "mode" && ev.handle == h && ev.time > c.start - 0.5 && ev.detail().find("->waiting") != std::string::npos;
      });
      ASSERT_NE(e, log.events.end()) << "handle " << h << ", choice " << c.index;
      EXPECT_GE(e->time, c.start - 1e-9) << "handle " << h << ", choice " << c.index;
      EXPECT_LE(e->time, c.start + sc.rig.control_dt + 1e-9) << "handle " << h << ", choice " << c.index;
    }
  }
}

TEST(Trial, EveryConditionRunsToTheEndWithTheTasksEvents) {
  const Scenario sc = short_scenario();
  for (Condition c : controllers::kAllConditions) {
    const TrialLog log = run_trial(sc, single_trial(3, c), scripted_agents(), {.keep_samples = true});
    ASSERT_TRUE(log.ok()) << to_string(c) << ": " << log.diagnostics.what;
    EXPECT_DOUBLE_EQ(log.duration, sc.task.trial_duration);
    EXPECT_EQ(log.samples.size(), 25000u);
    const auto count = [&](const std::string& kind) {
      return std::count_if(log.events.begin(), log.events.end(), [&](const TrialEvent& e) { return e.kind == kind; });
    };
    EXPECT_EQ(count("choice_start"), 3);
    EXPECT_EQ(count("fork"), 3);
    EXPECT_EQ(count("choice_end"), 3);
    EXPECT_GT(count("mode"), 0);  // scripted agents switch to their fork mode and back
    EXPECT_TRUE(std::is_sorted(log.events.begin(), log.events.end(),
                               [](const TrialEvent& a, const TrialEvent& b) { return a.time < b.time; }));
  }
}

TEST(Trial, ScriptedAgentsTakeTheirHighlightedBranch) {
  const Scenario sc = short_scenario();
  const TrialSpec spec = single_trial(8, Condition::kAlone);
  const TrialLog log = run_trial(sc, spec, scripted_agents(), {.keep_samples = true});
  const Task task = Task::generate(sc.task, spec.key(sim::StreamPurpose::kTask));
  for (const Choice& c : task.choices()) {
    const double mid_hold = 0.5 * (c.hold_start + c.merge_start);
    const TrialSample& s = log.samples.at(static_cast<size_t>(mid_hold / sc.rig.control_dt));
    for (int h = 0; h < 2; ++h) {
      const Highlight hl = c.highlight[h] == Highlight::kNone ? Highlight::kRight : c.highlight[h];
      const double branch = hl == Highlight::kLeft ? -sc.task.x_max : sc.task.x_max;
      EXPECT_NEAR(s.cursor[h], branch, kBranchTol) << "choice " << c.index << " subject " << h;
    }
  }
}

TEST(Trial, HiddenRobotsGetTheInformationThePartnerWouldHaveHad) {
  EXPECT_EQ(info_slot(Condition::kHrp, 0), 0);
  EXPECT_EQ(info_slot(Condition::kHrp, 1), 1);
  EXPECT_EQ(info_slot(Condition::kHrp, 2), 1);  // robot of human 0
  EXPECT_EQ(info_slot(Condition::kHrp, 3), 0);  // robot of human 1
  EXPECT_EQ(info_slot(Condition::kHfop, 1), 1);
  EXPECT_EQ(info_slot(Condition::kRobotAlone, 0), 0);
}

TEST(Trial, SameSeedGivesByteIdenticalLogsAndAnotherSeedDoesNot) {
  const Scenario sc = short_scenario();
  const auto run = [&](std::uint64_t seed) {
    return run_trial(sc, single_trial(seed, Condition::kHrp), scripted_agents(), {.keep_samples = true});
  };
  const TrialLog a = run(4), b = run(4), c = run(5);
  EXPECT_EQ(events_csv(a), events_csv(b));
  EXPECT_EQ(samples_csv(a), samples_csv(b));
  EXPECT_NE(samples_csv(a), samples_csv(c));
}

// Every logged quantity of two stretches of samples, compared bit for bit.
void expect_identical(const std::vector<TrialSample>& a, const std::vector<TrialSample>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    const TrialSample &x = a[k], &y = b[k];
    const bool same = x.time == y.time && x.position == y.position && x.velocity == y.velocity &&
                      x.finger_force == y.finger_force && x.sensed_force == y.sensed_force &&
                      x.motor_torque == y.motor_torque && x.cursor == y.cursor && x.cursor_velocity == y.cursor_velocity;
    ASSERT_TRUE(same) << "sample " << k << " at " << x.time << " s";
  }
}

TEST(Trial, ASnapshotRestoresTheWholeTrialBitForBit) {
  // HRP holds every kind of model agent (two synthetic humans, two robots) and the
  // four-handle rig: run 60 s, snapshot, run 60 s; restore, run the same 60 s again. Both
  // continuations, and the trial run straight through, are the same to the last bit.
  const Scenario sc;
  const TrialSpec spec = single_trial(3, Condition::kHrp);
  const int half = static_cast<int>(std::lround(0.5 * sc.task.trial_duration / sc.rig.control_dt));
  TrialRunner runner(sc, spec, make_agents(sc), {.keep_samples = true});
  for (int k = 0; k < half; ++k) ASSERT_TRUE(runner.step());
  const auto snap = runner.snapshot();
  while (runner.step()) {
  }
  const std::vector<TrialSample> first(runner.log().samples.begin() + half, runner.log().samples.end());
  runner.restore(*snap);
  EXPECT_EQ(runner.log().samples.size(), static_cast<size_t>(half));
  while (runner.step()) {
  }
  const TrialLog restored = runner.finish();
  ASSERT_TRUE(restored.ok()) << restored.diagnostics.what;
  ASSERT_GT(first.size(), 50000u);
  expect_identical(first, {restored.samples.begin() + half, restored.samples.end()});
  const TrialLog straight = run_trial(sc, spec, make_agents(sc), {.keep_samples = true});
  expect_identical(straight.samples, restored.samples);
  EXPECT_EQ(events_csv(straight), events_csv(restored));
}

// The fields of one CSV line as RFC 4180 reads them (quoted fields, doubled quotes).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted && ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (ch == '"') {
      quoted = !quoted;
    } else if (ch == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += ch;
    }
  }
  return out;
}

TEST(Trial, EventsCsvIsValidCsvWhateverTheCauseHolds) {
  // Mode changes carry causes with commas ("choice ahead, informed"): quoted, every line
  // has the header's nine fields, the cause reads back whole, and a field that does not
  // apply reads NA.
  const Scenario sc = short_scenario();
  const TrialLog log = run_trial(sc, single_trial(1, Condition::kHfop), make_agents(sc));
  std::istringstream in(events_csv(log));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "tick,time_s,kind,choice,handle,decision_type,from,to,cause");
  size_t row = 0, with_comma = 0, modes = 0;
  for (; std::getline(in, line); ++row) {
    const std::vector<std::string> f = csv_fields(line);
    ASSERT_EQ(f.size(), 9u) << line;
    const TrialEvent& e = log.events[row];
    EXPECT_EQ(f[0], std::to_string(e.tick));
    EXPECT_EQ(f[4], e.handle < 0 ? "NA" : std::to_string(e.handle)) << line;
    if (e.kind == "mode") {
      ++modes;
      EXPECT_EQ(f[3], "NA") << line;
      EXPECT_EQ(f[5], "NA") << line;
      EXPECT_EQ(f[6], e.from);
      EXPECT_EQ(f[7], e.to);
      EXPECT_EQ(f[8], e.cause.empty() ? "NA" : e.cause);
      with_comma += e.cause.find(',') != std::string::npos;
    } else {
      EXPECT_EQ(f[3], std::to_string(e.choice)) << line;
      EXPECT_EQ(f[5], e.decision_type) << line;
      EXPECT_EQ(f[6] + f[7] + f[8], "NANANA") << line;
    }
  }
  EXPECT_EQ(row, log.events.size());
  EXPECT_GT(modes, 0u);
  EXPECT_GT(with_comma, 0u);
}

TEST(Trial, EventTimesAreTheirTicksAndJoinTheSamples) {
  // time_s is the tick's time as a decimal reads it (2.725, not 2.7249999999999996), and
  // a mode event's tick is the sample row whose state the agent saw.
  const Scenario sc = short_scenario();
  const TrialLog log = run_trial(sc, single_trial(1, Condition::kHfop), make_agents(sc), {.keep_samples = true});
  EXPECT_EQ(tick_time(2725, 0.001), 2.725);
  EXPECT_EQ(tick_time(3, 0.25), 0.75);
  EXPECT_EQ(tick_time(7, 0.3), 7 * 0.3);  // no whole number of ticks per second: the product
  for (const TrialEvent& e : log.events) {
    EXPECT_NEAR(tick_time(e.tick, log.dt), e.time, 0.5 * log.dt + 1e-12) << e.detail();
    if (e.kind == "mode" && e.tick > 0) {
      ASSERT_LE(e.tick, static_cast<std::int64_t>(log.samples.size()));
      EXPECT_EQ(log.samples[static_cast<size_t>(e.tick - 1)].tick, e.tick);
    }
  }
  for (size_t r = 0; r < log.samples.size(); ++r) ASSERT_EQ(log.samples[r].tick, static_cast<std::int64_t>(r + 1));
}

TEST(Trial, ColumnIdsArePlainIdentifiers) {
  // sweep.csv's and calibration.csv's headers: no `.`, `:`, `/`, `-`, space, `~` or `>`.
  EXPECT_EQ(column_id("humans.start_mean.mean"), "humans_start_mean_mean");
  EXPECT_EQ(column_id("sim_/predictors/1C/accuracy"), "sim_predictors_1C_accuracy");
  EXPECT_EQ(column_id("power_tableII.HFOP.SAME-OPPO"), "power_tableII_HFOP_SAME_OPPO");
  EXPECT_EQ(column_id(" a ~ b > c: "), "a_b_c");
  EXPECT_EQ(column_id("h0_position_m"), "h0_position_m");
}

TEST(Trial, ASampleSinkWritesTheSameFileInChunks) {
  // dyadsim trial --samples streams the samples: the file is byte for byte the one the
  // whole log writes, whatever the chunk size, and no chunk outlives its call.
  const Scenario sc = short_scenario();
  const TrialSpec spec = single_trial(4, Condition::kHrp);
  const TrialLog whole = run_trial(sc, spec, make_agents(sc), {.keep_samples = true});
  for (std::size_t rows : {1000u, 4096u, 30000u}) {
    std::ostringstream os;
    std::size_t calls = 0, largest = 0;
    TrialOptions options{.keep_samples = true, .sink_rows = rows};
    const SampleRowsWriter write = csv_rows(os);
    options.sample_sink = [&](const TrialLog& chunk) {
      write(samples_table(chunk), calls++ == 0);
      largest = std::max(largest, chunk.samples.size());
    };
    TrialRunner runner(sc, spec, make_agents(sc), options);
    while (runner.step()) {
    }
    EXPECT_THROW(runner.snapshot(), std::logic_error);
    const TrialLog streamed = runner.finish();
    EXPECT_EQ(os.str(), samples_csv(whole)) << rows;
    EXPECT_LE(largest, rows);
    EXPECT_TRUE(streamed.samples.empty());
    EXPECT_EQ(streamed.samples_kept, whole.samples.size());
    EXPECT_EQ(events_csv(streamed), events_csv(whole));
  }
}

// dyadsim trial --samples formats on a thread of its own: the same bytes, and a write that
// fails on that thread fails the trial's writer where the trial can see it.
TEST(Trial, TheSamplesWriterThreadWritesTheSameFileAndReportsAFailedWrite) {
  const Scenario sc = short_scenario();
  const TrialSpec spec = single_trial(4, Condition::kHrp);
  const TrialLog whole = run_trial(sc, spec, make_agents(sc), {.keep_samples = true});
  std::ostringstream os;
  {
    SamplesWriter writer(csv_rows(os));
    TrialOptions options{.keep_samples = true, .sink_rows = 1000};
    options.sample_sink = [&writer](const TrialLog& chunk) { writer.push(chunk); };
    run_trial(sc, spec, make_agents(sc), options);
    writer.finish();
  }
  EXPECT_EQ(os.str(), samples_csv(whole));

  struct Full : std::streambuf {  // a disk that is full from the first byte
    int_type overflow(int_type) override { return traits_type::eof(); }
    std::streamsize xsputn(const char*, std::streamsize) override { return 0; }
  } full;
  std::ostream bad(&full);
  bad.exceptions(std::ios::badbit);
  SamplesWriter writer(csv_rows(bad));
  TrialOptions options{.keep_samples = true, .sink_rows = 1000};
  options.sample_sink = [&writer](const TrialLog& chunk) { writer.push(chunk); };
  EXPECT_THROW(
      {
        run_trial(sc, spec, make_agents(sc), options);
        writer.finish();
      },
      std::ios_base::failure);
  // And a writer dropped without finish() stops without waiting for its queue.
  SamplesWriter dropped(csv_rows(os));
  dropped.push(whole);
}

// samples.h5 lays its fixed-width text datasets out before the rows come, from each text
// column's width: every text a trial writes fits it, in every condition.
TEST(Trial, EveryTextOfTheSamplesFitsItsColumnsWidth) {
  const Scenario sc = short_scenario();
  for (const Condition c : {Condition::kHfop, Condition::kHrp, Condition::kAlone, Condition::kRobotAlone}) {
    const TrialLog log = run_trial(sc, single_trial(2, c), make_agents(sc), {.keep_samples = true});
    const Table t = samples_table(log);
    int texts = 0;
    for (const Column& col : t.columns) {
      if (col.type != Column::Type::kText) continue;
      ++texts;
      ASSERT_GT(col.width, 0u) << col.name;
      std::size_t widest = 0;
      for (std::size_t r = 0; r < t.rows; ++r) widest = std::max(widest, col.text(r).size());
      EXPECT_LE(widest, col.width) << col.name << " in " << to_string(c);
    }
    EXPECT_GE(texts, 3) << to_string(c);  // segment, and each handle's role and highlight
  }
}

TEST(Trial, SamplesAreKeptOnlyWhenAsked) {
  const TrialLog log = run_trial(short_scenario(), single_trial(1, Condition::kHfop), scripted_agents());
  EXPECT_TRUE(log.samples.empty());
  EXPECT_FALSE(log.events.empty());
}

TEST(Trial, DivergenceIsReportedAsAnEvent) {
  Scenario sc = short_scenario();
  sc.rig.divergence_speed = 1e-3;  // m/s: any tracking movement counts as runaway
  const TrialLog log = run_trial(sc, single_trial(1, Condition::kAlone), scripted_agents());
  EXPECT_FALSE(log.ok());
  EXPECT_LT(log.duration, sc.task.trial_duration);
  EXPECT_EQ(log.events.back().kind, "diverged");
}

TEST(Trial, AMotorAtItsLimitIsReportedAsUnstable) {
  Scenario sc = short_scenario();
  sc.control.coupling.pid.kd = 1e6;  // N·s/m: the coupling rings at its force limit
  const TrialLog bad = run_trial(sc, single_trial(1, Condition::kHfop), scripted_agents(), {.max_duration = 1.0});
  EXPECT_FALSE(bad.ok());
  EXPECT_TRUE(bad.diagnostics.saturated);
  EXPECT_FALSE(bad.diagnostics.diverged);
  EXPECT_GT(bad.diagnostics.saturated_ticks, 900);
  EXPECT_EQ(bad.events.back().kind, "saturated");
  EXPECT_THAT(bad.events.back().detail(), testing::HasSubstr("rig.saturation_limit"));

  const TrialLog good = run_trial(short_scenario(), single_trial(1, Condition::kHfop), scripted_agents(),
                                  {.max_duration = 1.0});
  EXPECT_TRUE(good.ok());
  EXPECT_EQ(good.diagnostics.saturated_ticks, 0);
}

TEST(Trial, EveryShippedScenarioLoadsAndRunsBrieflyInEveryCondition) {
  int shipped = 0;
  for (const auto& entry : std::filesystem::directory_iterator(DYADSIM_SOURCE_DIR "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    ++shipped;
    const Scenario sc = load_scenario_file(entry.path());
    for (Condition c : controllers::kAllConditions) {
      const TrialLog log = run_trial(sc, single_trial(sc.seed, c), scripted_agents(), {.max_duration = 2.0});
      EXPECT_TRUE(log.ok()) << entry.path() << " " << to_string(c) << ": " << log.diagnostics.what;
      EXPECT_DOUBLE_EQ(log.duration, 2.0);
    }
  }
  EXPECT_GE(shipped, 2);  // paper.yaml and smoke.yaml at least
}

}  // namespace
}  // namespace dyadsim::scenarios

namespace dyadsim::scenarios {
namespace {

// A partner of one's own (scenarios::PartnerFactory): a constant finger force.
class ConstantPartner : public agents::Agent {
 public:
  explicit ConstantPartner(double f) : f_(f) {}
  double act(const agents::Observation&) override { return f_; }

 private:
  double f_;
};

TEST(Trial, APartnerFactoryHoldsEveryRobotHandleAndNoOther) {
  const Scenario sc = test::short_scenario();
  std::vector<int> made;
  const PartnerFactory partner = [&](const TrialSpec&, int handle) {
    made.push_back(handle);
    return std::make_unique<ConstantPartner>(0.25 * handle);
  };
  const TrialLog log = run_trial(sc, single_trial(2, Condition::kHrp), make_agents(sc, AgentKind::kModel, partner),
                                 {.keep_samples = true, .max_duration = 1.0});
  EXPECT_THAT(made, ::testing::ElementsAre(2, 3));
  ASSERT_FALSE(log.samples.empty());
  for (const TrialSample& s : log.samples) {
    EXPECT_EQ(s.finger_force[2], 0.5);
    EXPECT_EQ(s.finger_force[3], 0.75);
  }
  // The humans are the model's: the same as without the partner until the robots differ.
  const TrialLog model = run_trial(sc, single_trial(2, Condition::kHrp), make_agents(sc), {.keep_samples = true, .max_duration = 1.0});
  EXPECT_EQ(log.samples[0].finger_force[0], model.samples[0].finger_force[0]);
  EXPECT_NE(log.samples.back().finger_force[2], model.samples.back().finger_force[2]);
  made.clear();
  run_trial(sc, single_trial(2, Condition::kHfop), make_agents(sc, AgentKind::kModel, partner), {.max_duration = 0.1});
  EXPECT_TRUE(made.empty());
}

}  // namespace
}  // namespace dyadsim::scenarios
