#include "analysis/report.h"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace dyadsim::analysis {

namespace {

using nlohmann::ordered_json;

std::string fmt(const ordered_json& v, const char* f = "%.3f") {
  if (!v.is_number()) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v.get<double>());
  return buf;
}

std::string pct(const ordered_json& v) {
  if (!v.is_number()) return "n/a";
  return fmt(ordered_json(100.0 * v.get<double>()), "%.1f") + " %";
}

const ordered_json* find_test(const ordered_json& s, const std::string& a, const std::string& b) {
  for (const ordered_json& t : s.at("t_tests"))
    if (t.at("a") == a && t.at("b") == b) return &t;
  return nullptr;
}

// A relation of the paper's tables: a > b, a < b at the given level, or a ~ b.
FindingCheck relation(const ordered_json& s, const std::string& section, const std::string& a,
                      const std::string& b, char rel, double level, const std::string& paper) {
  FindingCheck f;
  f.section = section;
  f.id = section + ": " + a + " " + rel + " " + b;
  f.statement = a + (rel == '>' ? " better than " : rel == '<' ? " worse than " : " no different from ") + b;
  f.paper = paper;
  const ordered_json* t = find_test(s, a, b);
  if (!t || !t->at("p").is_number()) {
    f.simulated = "n/a";
    return f;
  }
  const double p = t->at("p").get<double>();
  const double d = t->at("mean_a").get<double>() - t->at("mean_b").get<double>();
  const char sim_rel = p >= 0.05 ? '~' : (d > 0 ? '>' : '<');
  f.simulated = std::string(1, sim_rel) + t->at("marks").get<std::string>() + " (p = " + fmt(t->at("p"), "%.2g") + ")";
  f.reproduced = rel == '~' ? p >= 0.05 : (sim_rel == rel && p < level);
  return f;
}

}  // namespace

std::vector<FindingCheck> check_findings(const ordered_json& s) {
  std::vector<FindingCheck> out;
  const ordered_json& pr = s.at("predictors");

  // Table I.
  {
    FindingCheck f{"table1.1C-best", "Table I", "1C is the most accurate predictor", "94.23 % (best)", "", false};
    const double c = pr.at("1C").at("accuracy").is_number() ? pr.at("1C").at("accuracy").get<double>() : NAN;
    bool best = std::isfinite(c);
    for (const char* k : {"XT", "XM", "VT", "VM", "FM", "SRMS"})
      best = best && !(pr.at(k).at("accuracy").is_number() && pr.at(k).at("accuracy").get<double>() >= c);
    f.simulated = pct(pr.at("1C").at("accuracy"));
    f.reproduced = best;
    out.push_back(f);
    FindingCheck g{"table1.1C-90", "Table I", "1C reaches over 90 % accuracy", "94.23 %", pct(pr.at("1C").at("accuracy")),
                   std::isfinite(c) && c > 0.9};
    out.push_back(g);
    const ordered_json& mt = pr.at("1C").at("mean_time_s");
    out.push_back({"table1.1C-time", "Table I", "1C's mean crossing time is at most 0.9 s", "0.899 s",
                   fmt(mt) + " s", mt.is_number() && mt.get<double>() <= 0.9});
    const ordered_json& done = s.at("motions_completed_at_0_9s_fraction");
    out.push_back({"motions-0.9", "Predictors", "few motions (about 5 %) are complete at 0.9 s", "5 %", pct(done),
                   done.is_number() && done.get<double>() <= 0.10});
    const ordered_json& margin = s.at("crossing_to_completion_s").at("min");
    out.push_back({"crossing-margin", "Predictors", "the first crossing comes at least 0.1 s before the motion ends",
                   ">= 0.1 s (0.20 s on average)",
                   fmt(margin) + " s min, " + fmt(s.at("crossing_to_completion_s").at("mean")) + " s mean",
                   margin.is_number() && margin.get<double>() >= 0.1});
  }

  // Table II: decision types within each condition.
  const std::string t2 = "Table II";
  out.push_back(relation(s, t2, "HFOP/SAME", "HFOP/ONE", '~', 0.05, "SAME ~ ONE"));
  out.push_back(relation(s, t2, "HFOP/SAME", "HFOP/OPPO", '>', 0.005, "SAME > OPPO **"));
  out.push_back(relation(s, t2, "HFOP/ONE", "HFOP/OPPO", '>', 0.005, "ONE > OPPO **"));
  out.push_back(relation(s, t2, "HRP/SAME", "HRP/ONE", '<', 0.05, "SAME < ONE *"));
  out.push_back(relation(s, t2, "HRP/SAME", "HRP/OPPO", '~', 0.05, "SAME ~ OPPO"));
  out.push_back(relation(s, t2, "HRP/ONE", "HRP/OPPO", '>', 0.005, "ONE > OPPO **"));
  out.push_back(relation(s, t2, "ALONE/SAME", "ALONE/ONE", '~', 0.05, "SAME ~ ONE"));
  out.push_back(relation(s, t2, "ALONE/SAME", "ALONE/OPPO", '~', 0.05, "SAME ~ OPPO"));
  out.push_back(relation(s, t2, "ALONE/ONE", "ALONE/OPPO", '~', 0.05, "ONE ~ OPPO"));

  // Table III: conditions within each decision type.
  const std::string t3 = "Table III";
  for (const char* type : {"SAME", "ONE", "OPPO"}) {
    const std::string ty = type;
    out.push_back(relation(s, t3, "ALONE/" + ty, "HFOP/" + ty, '>', 0.005, "ALN > HFOP **"));
    out.push_back(relation(s, t3, "HRP/" + ty, "HFOP/" + ty, '>', 0.005, "HRP > HFOP **"));
  }
  out.push_back(relation(s, t3, "ALONE/SAME", "HRP/SAME", '~', 0.05, "ALN ~ HRP"));
  out.push_back(relation(s, t3, "ALONE/ONE", "HRP/ONE", '<', 0.005, "ALN < HRP **"));
  out.push_back(relation(s, t3, "ALONE/OPPO", "HRP/OPPO", '>', 0.05, "ALN > HRP *"));

  // Starting times, dominance, robot alone.
  for (const char* c : {"HFOP", "HRP"}) {
    const ordered_json& st = s.at("start_times").at(c);
    const bool ok = st.at("p").is_number() && st.at("p").get<double>() < 0.001 &&
                    st.at("leader_mean_s").get<double>() < st.at("follower_mean_s").get<double>();
    out.push_back({std::string("start.") + c, "Starting times", std::string("leaders start earlier than followers in ") + c,
                   "leader < follower, p < 0.001",
                   fmt(st.at("leader_mean_s")) + " s vs " + fmt(st.at("follower_mean_s")) + " s, p = " + fmt(st.at("p"), "%.2g"), ok});
  }
  const ordered_json& d = s.at("dominance");
  out.push_back({"dominance", "Dominance", "in HRP the human leads most choices", "66 % human, p < 0.005",
                 pct(d.at("human_lead_fraction")) + " human, p = " + fmt(d.at("p"), "%.2g"),
                 d.at("p").is_number() && d.at("p").get<double>() < 0.005 && d.at("human_lead_fraction").get<double>() > 0.5});
  out.push_back(relation(s, "Robot alone", "ROBOT_ALONE", "HFOP", '>', 0.001, "robot > HFOP, p < 0.001"));
  out.push_back(relation(s, "Robot alone", "ROBOT_ALONE", "ALONE", '<', 0.001, "robot < ALONE, p < 0.001"));
  return out;
}

void write_report_md(const ordered_json& s, const std::vector<FindingCheck>& findings, std::ostream& os) {
  int reproduced = 0;
  for (const FindingCheck& f : findings) reproduced += f.reproduced;
  os << "# dyadsim reproduce: the paper's results, simulated\n\n"
     << "**This run reproduces " << reproduced << " of the paper's " << findings.size() << " findings.**\n\n"
     << "Choices recorded: HFOP " << s["choices_recorded"]["HFOP"] << ", ALONE " << s["choices_recorded"]["ALONE"]
     << ", HRP " << s["choices_recorded"]["HRP"] << ", ROBOT_ALONE " << s["choices_recorded"]["ROBOT_ALONE"]
     << " (paper: 224, 448, 448); analysed: " << s["choices_analysed"] << ".\n\n";

  os << "## Table I: predictor accuracy at 0.9 s (HFOP)\n\n"
     << "| predictor | paper | simulated | cross-validated | window (s) |\n|---|---|---|---|---|\n";
  const std::vector<std::pair<std::string, std::string>> t1 = {
      {"XT", "87.05 %"}, {"VM", "86.81 %"}, {"VT", "86.36 %"}, {"FM", "82.72 %"}, {"XM", "74.09 %"}, {"SRMS", "53.43 %"}};
  for (const auto& [k, paper] : t1) {
    const ordered_json& p = s["predictors"][k];
    os << "| " << k << " | " << paper << " | " << pct(p["accuracy"]) << " | " << pct(p["cv_accuracy"]) << " | "
       << fmt(p["t_start_s"], "%.2f") << "–" << fmt(p["t_stop_s"], "%.2f") << " |\n";
  }
  const ordered_json& c = s["predictors"]["1C"];
  os << "| 1C | 94.23 % (mean time 0.899 s) | " << pct(c["accuracy"]) << " (mean time " << fmt(c["mean_time_s"])
     << " s) | — | X_TH = " << fmt(c["threshold_fraction"], "%.2f") << " X_MAX |\n\n";

  os << "## Performance (mean ± SD, n)\n\n| condition | SAME | ONE | OPPO |\n|---|---|---|---|\n";
  for (const char* cond : {"HFOP", "HRP", "ALONE", "ROBOT_ALONE"}) {
    os << "| " << cond;
    for (const char* t : {"SAME", "ONE", "OPPO"}) {
      const ordered_json& p = s["performance"][cond][t];
      os << " | " << fmt(p["mean"]) << " ± " << fmt(p["sd"]) << " (" << p["n"] << ")";
    }
    os << " |\n";
  }
  os << "\n## Findings\n\n| section | finding | paper | simulated | reproduced |\n|---|---|---|---|---|\n";
  for (const FindingCheck& f : findings)
    os << "| " << f.section << " | " << f.statement << " | " << f.paper << " | " << f.simulated << " | "
       << (f.reproduced ? "yes" : "**no**") << " |\n";
  os << "\nMarks: * p < 0.05, ** p < 0.005 (Student's t-test, two-sided, equal variance; Welch's p is in "
        "summary.json).\n";
}

void write_report_html(const ordered_json& s, const std::vector<FindingCheck>& findings,
                       const std::vector<std::string>& plots, std::ostream& os) {
  int reproduced = 0;
  for (const FindingCheck& f : findings) reproduced += f.reproduced;
  os << "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>dyadsim reproduce</title>\n"
        "<style>body{font-family:sans-serif;max-width:60em;margin:2em auto}table{border-collapse:collapse}"
        "td,th{border:1px solid #999;padding:.2em .6em}.no{color:#b00}img{max-width:100%}</style></head><body>\n"
     << "<h1>dyadsim reproduce</h1>\n<p><b>This run reproduces " << reproduced << " of the paper's "
     << findings.size() << " findings.</b> Choices analysed: " << s["choices_analysed"] << ".</p>\n"
     << "<table><tr><th>section</th><th>finding</th><th>paper</th><th>simulated</th><th>reproduced</th></tr>\n";
  for (const FindingCheck& f : findings)
    os << "<tr><td>" << f.section << "</td><td>" << f.statement << "</td><td>" << f.paper << "</td><td>"
       << f.simulated << "</td><td" << (f.reproduced ? ">yes" : " class=\"no\">no") << "</td></tr>\n";
  os << "</table>\n";
  for (const std::string& p : plots) os << "<p><img src=\"" << p << "\" alt=\"" << p << "\"></p>\n";
  os << "<p>Every number comes from summary.json; every choice is a row of choices.csv.</p>\n</body></html>\n";
}

}  // namespace dyadsim::analysis
