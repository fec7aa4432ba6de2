#include "scenarios/protocol.h"

#include <array>
#include <cstdio>

namespace dyadsim::scenarios {

using controllers::Condition;

sim::StreamKey TrialSpec::key(sim::StreamPurpose purpose, std::uint32_t index) const {
  // b packs the trial's place: robot runs live above every dyad's session.
  const bool robot = condition == Condition::kRobotAlone;
  const auto slot = static_cast<std::uint32_t>((robot ? 0x8000 : 0) + dyad) << 8 |
                    static_cast<std::uint32_t>(session_index);
  return {.seed = seed, .a = static_cast<std::uint32_t>(replication), .b = slot, .c = index, .purpose = purpose};
}

std::string TrialSpec::name() const {
  char buf[48];
  if (condition == Condition::kRobotAlone)
    std::snprintf(buf, sizeof buf, "robot%02d", dyad);
  else
    std::snprintf(buf, sizeof buf, "d%02d-t%d-%s", dyad, session_index,
                  std::string(controllers::to_string(condition)).c_str());
  return buf;
}

std::vector<TrialSpec> expand_protocol(const ProtocolParams& p, std::uint64_t seed, int replication) {
  p.validate();
  std::vector<TrialSpec> out;
  constexpr std::array<Condition, 3> kOrderA = {Condition::kHrp, Condition::kAlone, Condition::kHfop};
  constexpr std::array<Condition, 3> kOrderB = {Condition::kHfop, Condition::kAlone, Condition::kHrp};
  for (int d = 0; d < p.dyads; ++d) {
    // One draw per dyad, from the dyad's own protocol stream.
    sim::Stream s({.seed = seed, .a = static_cast<std::uint32_t>(replication),
                   .b = static_cast<std::uint32_t>(d), .purpose = sim::StreamPurpose::kProtocol});
    const bool order_a = s.bernoulli(p.order_a_probability);
    const auto& order = order_a ? kOrderA : kOrderB;
    int session = 0;
    for (Condition c : order)
      for (int r = 0; r < p.trials_per_condition; ++r)
        out.push_back({.seed = seed, .replication = replication, .dyad = d, .session_index = session++,
                       .condition = c, .repetition = r, .training = r == 0, .order = order_a ? 'a' : 'b'});
  }
  for (int k = 0; k < p.robot_alone_trials; ++k)
    out.push_back({.seed = seed, .replication = replication, .dyad = k, .session_index = 0,
                   .condition = Condition::kRobotAlone, .repetition = 0, .training = false, .order = '-'});
  return out;
}

TrialSpec single_trial(std::uint64_t seed, Condition c) {
  return {.seed = seed, .dyad = 0, .session_index = 0, .condition = c, .repetition = 1,
          .training = false, .order = '-'};
}

int units_per_trial(Condition c) {
  switch (c) {
    case Condition::kHfop: return 1;
    case Condition::kHrp: return 2;
    case Condition::kAlone: return 2;
    case Condition::kRobotAlone: return 1;
  }
  return 0;
}

ChoiceCounts recorded_choices(const std::vector<TrialSpec>& trials, int choices_per_trial) {
  ChoiceCounts n;
  for (const TrialSpec& t : trials) {
    const int k = units_per_trial(t.condition) * choices_per_trial;
    switch (t.condition) {
      case Condition::kHfop: n.hfop += k; break;
      case Condition::kHrp: n.hrp += k; break;
      case Condition::kAlone: n.alone += k; break;
      case Condition::kRobotAlone: n.robot_alone += k; break;
    }
  }
  return n;
}

}  // namespace dyadsim::scenarios
