#include "scenarios/agent_factory.h"

#include "agents/human.h"
#include "agents/robot.h"
#include "agents/scripted.h"

namespace dyadsim::scenarios {

agents::HumanTraits subject_traits(const Scenario& sc, int replication, int dyad, int subject) {
  sim::Stream rng({.seed = sc.seed, .a = static_cast<std::uint32_t>(replication),
                   .b = static_cast<std::uint32_t>(dyad), .c = static_cast<std::uint32_t>(subject),
                   .purpose = sim::StreamPurpose::kTraits});
  return agents::draw_traits(sc.humans, rng);
}

std::unique_ptr<agents::Human> make_human(const Scenario& sc, const TrialSpec& spec, int handle, bool told_alone) {
  const agents::HumanContext ctx{.subject = handle, .told_alone = told_alone, .dt = sc.rig.control_dt, .x_max = sc.task.x_max};
  return std::make_unique<agents::Human>(subject_traits(sc, spec.replication, spec.dyad, handle), ctx,
                                         sim::Stream(spec.key(sim::StreamPurpose::kAgent, static_cast<std::uint32_t>(handle))));
}

namespace {

// The synthetic humans and the paper's robot.
AgentFactory model_agents(const Scenario& sc) {
  return [sc](const TrialSpec& spec, int handle, controllers::Role role) -> std::unique_ptr<agents::Agent> {
    if (role == controllers::Role::kRobot)
      return std::make_unique<agents::Robot>(sc.robot, sim::Stream(spec.key(sim::StreamPurpose::kRobot, static_cast<std::uint32_t>(handle))));
    return make_human(sc, spec, handle, spec.condition == controllers::Condition::kAlone);
  };
}

}  // namespace

AgentFactory make_agents(const Scenario& sc, AgentKind kind, PartnerFactory partner) {
  AgentFactory agents = kind == AgentKind::kScripted ? scripted_agents() : model_agents(sc);
  if (!partner) return agents;
  return [agents = std::move(agents), partner = std::move(partner)](const TrialSpec& spec, int handle,
                                                                     controllers::Role role) {
    return role == controllers::Role::kRobot ? partner(spec, handle) : agents(spec, handle, role);
  };
}

}  // namespace dyadsim::scenarios
