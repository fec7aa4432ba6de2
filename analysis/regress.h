// Regression of summary figures against a committed baseline (`dyadsim regress`).
//
// A baseline holds, for a fixed seeded batch, every figure of every replication's
// summary.json (numbers, booleans as 0/1, and null for a figure that was not finite) and
// each of the paper's findings (1 reproduced, 0 not), by JSON pointer, plus the scenario
// it was run with. Two comparisons:
//   exact:     identical seeds give identical figures, so any difference is a change.
//   tolerance: a figure changed only if its distribution over the replications moved
//              beyond their seed-to-seed spread: Welch's test, with the Benjamini–Hochberg
//              cut at level alpha over the figures tested; for a figure with no spread on
//              either side, any difference beyond 1e-9 relative. The mode for another machine,
//              whose libm may round differently (then trajectories diverge, distributions
//              do not).
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace dyadsim::analysis {

// Figure (JSON pointer) → one value per replication.
using FigureTable = std::map<std::string, std::vector<nlohmann::json>>;

// The figures of a batch of summaries, in replication order.
FigureTable figure_table(const std::vector<nlohmann::ordered_json>& summaries);

// A baseline file's content. `scenario_yaml` is scenario.resolved.yaml of the run.
nlohmann::ordered_json make_baseline(const std::string& scenario_yaml, const nlohmann::ordered_json& batch,
                                     const FigureTable& figures);
FigureTable baseline_figures(const nlohmann::ordered_json& baseline);  // throws naming a malformed entry
// JSON with one figure per line, so that a change to a baseline reads as a diff.
void write_baseline(const nlohmann::ordered_json& baseline, std::ostream& os);

struct FigureChange {
  std::string figure;
  std::string old_value, new_value;  // the values (exact), or mean ± sd (n) (tolerance)
  double p = std::numeric_limits<double>::quiet_NaN();  // Welch (tolerance mode)
};
struct Comparison {
  std::string mode;       // "exact" or "tolerance"
  int figures = 0;        // compared
  double alpha = 0;       // tolerance: the false-alarm rate when nothing changed
  double threshold = 0;   // tolerance: the Benjamini–Hochberg cut on the per-figure p
  std::vector<FigureChange> changes;
  bool same() const { return changes.empty(); }
};

Comparison compare_exact(const FigureTable& baseline, const FigureTable& now);
Comparison compare_tolerance(const FigureTable& baseline, const FigureTable& now, double alpha);

// Figure by figure, with old and new values.
void write_comparison(const Comparison& c, std::ostream& os, size_t max_rows = 50);

// The keys whose values differ between two resolved scenarios (to_yaml text: nested maps,
// two-space indents), as "key: a → b", for a note.
std::vector<std::string> differing_keys(const std::string& yaml_a, const std::string& yaml_b);

}  // namespace dyadsim::analysis
