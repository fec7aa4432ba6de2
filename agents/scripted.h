// A scripted agent: a finger that holds an impedance (stiffness, damping) around a target
// position taken from its own screen, with no delays, noise or decisions of its own. It
// follows the path; at a fork it takes its highlighted branch, or `default_side` when it
// has none. It serves as a test and probe tool, and as the reference a synthetic human
// is compared with.
#pragma once

#include "agents/agent.h"

namespace dyadsim::agents {

struct ScriptedParams {
  double stiffness = 300.0;  // N/m, > 0: the finger's impedance around its target
  double damping = 3.0;      // N·s/m, >= 0
  double lead = 0.1;         // s, >= 0: aims at the path this far ahead (preview)
  Side default_side = Side::kRight;  // branch taken with no highlight
  void validate() const;
};

class ScriptedAgent : public Agent {
 public:
  explicit ScriptedAgent(const ScriptedParams& p);
  double act(const Observation& obs) override;
  std::string_view mode() const override { return mode_; }
  std::unique_ptr<Agent> clone() const override { return std::make_unique<ScriptedAgent>(*this); }
  // The position it aims at, given its screen.
  double target(const Screen& screen, double t) const;

 private:
  ScriptedParams p_;
  std::string_view mode_ = "track";
};

}  // namespace dyadsim::agents
