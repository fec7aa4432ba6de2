#include "scenarios/protocol.h"

#include <gtest/gtest.h>

#include <set>
#include <tuple>

namespace dyadsim::scenarios {
namespace {

using controllers::Condition;

constexpr int kPaperChoicesPerTrial = 16;
constexpr int kSeeds = 400;
constexpr double kOrderFrequencyTol = 0.05;  // ≈ 4 SE of a proportion over 7 × 400 dyads

TEST(Protocol, ReproducesThePapersCountsOfRecordedChoices) {
  const auto trials = expand_protocol(ProtocolParams{}, 1);
  const ChoiceCounts n = recorded_choices(trials, kPaperChoicesPerTrial);
  EXPECT_EQ(n.hfop, 224);
  EXPECT_EQ(n.alone, 448);
  EXPECT_EQ(n.hrp, 448);
  EXPECT_EQ(n.humans_total(), 1120);
  EXPECT_EQ(trials.size(), 7u * 6u + 7u);
}

TEST(Protocol, EachSessionIsOrderAOrBWithTrainingFirst) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto trials = expand_protocol(ProtocolParams{}, seed);
    for (int d = 0; d < 7; ++d) {
      std::vector<TrialSpec> session;
      for (const auto& t : trials)
        if (t.dyad == d && t.condition != Condition::kRobotAlone) session.push_back(t);
      ASSERT_EQ(session.size(), 6u);
      const bool a = session[0].order == 'a';
      const Condition first = a ? Condition::kHrp : Condition::kHfop;
      const Condition last = a ? Condition::kHfop : Condition::kHrp;
      const Condition expected[6] = {first, first, Condition::kAlone, Condition::kAlone, last, last};
      for (int i = 0; i < 6; ++i) {
        EXPECT_EQ(session[i].condition, expected[i]);
        EXPECT_EQ(session[i].session_index, i);
        EXPECT_EQ(session[i].training, i % 2 == 0);
        EXPECT_EQ(session[i].order, session[0].order);
      }
    }
  }
}

TEST(Protocol, OrderIsDrawnAtRandomPerDyad) {
  int a = 0, total = 0;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed)
    for (const auto& t : expand_protocol(ProtocolParams{}, seed))
      if (t.session_index == 0 && t.condition != Condition::kRobotAlone) {
        a += t.order == 'a';
        ++total;
      }
  EXPECT_NEAR(static_cast<double>(a) / total, 0.5, kOrderFrequencyTol);
}

TEST(Protocol, ExpansionIsDeterministicAndKeysAreUnique) {
  const auto x = expand_protocol(ProtocolParams{}, 5), y = expand_protocol(ProtocolParams{}, 5);
  ASSERT_EQ(x.size(), y.size());
  std::set<std::tuple<std::uint32_t, std::uint32_t>> keys;
  std::set<std::string> names;
  for (size_t i = 0; i < x.size(); ++i) {
    EXPECT_EQ(x[i].name(), y[i].name());
    EXPECT_EQ(x[i].order, y[i].order);
    const sim::StreamKey k = x[i].key(sim::StreamPurpose::kTask);
    keys.insert({k.a, k.b});
    names.insert(x[i].name());
  }
  EXPECT_EQ(keys.size(), x.size());
  EXPECT_EQ(names.size(), x.size());
  // Replications draw different orders.
  const auto r1 = expand_protocol(ProtocolParams{}, 5, 1);
  EXPECT_NE(r1[0].key(sim::StreamPurpose::kTask).a, x[0].key(sim::StreamPurpose::kTask).a);
}

TEST(Protocol, BadProtocolIsRejected) {
  ProtocolParams p;
  p.dyads = 0;
  EXPECT_THROW(expand_protocol(p, 1), std::invalid_argument);
}

}  // namespace
}  // namespace dyadsim::scenarios
