// Text helpers shared by the scenario's loader and its validation.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "sim/field.h"

namespace dyadsim::scenarios {

// Shortest decimal form that reads back to the same double; YAML's .inf, -.inf, .nan.
using sim::format_number;

// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace dyadsim::scenarios
