// The paper's findings, checked against a run's summary, and the report that shows them:
// every table of the paper with the simulated value beside the paper's, and a line that
// says how many findings this run reproduces. The report reads summary.json only.
#pragma once

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <string>
#include <vector>

namespace dyadsim::analysis {

struct FindingCheck {
  std::string id;         // e.g. "table2.HFOP.SAME>OPPO"
  std::string section;    // "Table I", "Table II", ...
  std::string statement;  // what the paper found, in words
  std::string paper;      // the paper's value or relation
  std::string simulated;  // ours
  bool reproduced = false;
};

std::vector<FindingCheck> check_findings(const nlohmann::ordered_json& summary);

void write_report_md(const nlohmann::ordered_json& summary, const std::vector<FindingCheck>& findings,
                     std::ostream& os);
void write_report_html(const nlohmann::ordered_json& summary, const std::vector<FindingCheck>& findings,
                       const std::vector<std::string>& plots, std::ostream& os);

}  // namespace dyadsim::analysis
