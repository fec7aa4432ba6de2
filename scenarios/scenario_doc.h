// The schema as text: `dyadsim scenario --keys` (one line per key) and the generated
// docs/scenario.md (`dyadsim scenario --markdown`), both from visit_fields (scenario.h).
#pragma once

#include <string>
#include <vector>

#include "scenarios/scenario.h"

namespace dyadsim::scenarios {

struct KeyInfo {
  std::string key;     // "rig.handle.sector_radius"
  std::string value;   // as to_yaml writes it, "0.074"
  std::string unit;    // "m", "-" for none
  std::string range;   // "[0.001, 0.5]", with any rule across fields after "; "
  std::string source;  // "paper: ...", a citation, "fitted: ...", "ours: ..."
};
// Every key of `scenario`, in schema order.
std::vector<KeyInfo> key_table(const Scenario& scenario);

// One line per key: key, value, unit, range, source, in aligned columns.
std::string keys_text(const Scenario& scenario);

// docs/scenario.md: every section's keys as a table, with `scenario`'s values as defaults.
std::string markdown(const Scenario& scenario);

}  // namespace dyadsim::scenarios
