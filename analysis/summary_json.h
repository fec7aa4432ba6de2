// summary.json, the one serialisation of RunSummary: keys in the order the file has always
// had, undefined figures as null (NaN when read back), and an "id" in every t-test and
// starting-time test. to_summary(to_json(s)) == s and to_json(to_summary(j)) == j for a
// summary.json this program wrote (tested).
#pragma once

#include <nlohmann/json.hpp>

#include "analysis/summary.h"

namespace dyadsim::analysis {

nlohmann::ordered_json to_json(const RunSummary& s);
// Throws std::invalid_argument naming the first missing or mistyped key.
RunSummary to_summary(const nlohmann::ordered_json& j);

}  // namespace dyadsim::analysis
