// The paper's findings (analysis/paper.h), checked against a run's summary, and the report
// that shows them: every table of the paper with the simulated value beside the paper's,
// and a line that says how many findings this run reproduces. The report reads the summary
// only.
#pragma once

#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "analysis/summary.h"

namespace dyadsim::analysis {

struct FindingCheck {
  std::string id;         // paper::kFindings' id, e.g. "tableII.HFOP.SAME-OPPO"
  std::string section;    // "Table I", "Table II", ...
  std::string statement;  // what the paper found, in words
  std::string paper;      // the paper's value or relation
  std::string simulated;  // ours
  bool reproduced = false;
};

// One check per paper::kFindings entry, in its order.
std::vector<FindingCheck> check_findings(const RunSummary& summary);

// What produced the run (label, value), for the reports' closing "Run" table; empty: no
// table (the Python module's report).
using RunLines = std::vector<std::pair<std::string, std::string>>;

void write_report_md(const RunSummary& summary, const std::vector<FindingCheck>& findings, std::ostream& os,
                     const RunLines& run = {});
// A figure of the page: its image (relative to the page) and its caption.
struct Figure {
  std::string image, caption;
};
// index.html: every table and paragraph of report.md (rendered from it), then each figure
// with its caption, links to the data files beside the page, and the run's table.
void write_report_html(const RunSummary& summary, const std::vector<FindingCheck>& findings,
                       const std::vector<Figure>& figures, std::ostream& os, const RunLines& run = {});

}  // namespace dyadsim::analysis
