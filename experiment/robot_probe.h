// The robot's BODY-stiffness probe: the robot alone tracking BODY, the runs the robot fit
// (analysis/robot_fit.h) searches over. Here, not in analysis/, because it runs trials.
#pragma once

#include "analysis/robot_fit.h"
#include "scenarios/scenario.h"

namespace dyadsim::experiment {

// The robot alone's BODY error at a BODY stiffness (N/m): a 30 s ROBOT_ALONE run without
// choices, of this replication. Throws if it diverges.
double robot_body_rms(const scenarios::Scenario& sc, double body_stiffness, int replication);

// That probe for one scenario and replication, as analysis::fit_robot takes it.
analysis::BodyProbe body_probe(const scenarios::Scenario& sc, int replication);

}  // namespace dyadsim::experiment
