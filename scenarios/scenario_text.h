// Numbers as scenario text, shared by the scenario's loader and its validation.
#pragma once

#include <string>

namespace dyadsim::scenarios {

// Shortest decimal form that reads back to the same double; YAML's .inf, -.inf, .nan.
std::string format_number(double v);

}  // namespace dyadsim::scenarios
