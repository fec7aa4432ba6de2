// index.html from report.md: the page renders the report's own Markdown (headings, tables,
// paragraphs, `code`, **bold**), so every table of report.md is on the page by construction.
#include <ostream>
#include <sstream>
#include <string_view>

#include "analysis/report.h"

namespace dyadsim::analysis {

namespace {

// Text as HTML: &, < and > escaped, `code` and **bold** marked up.
std::string inline_html(std::string_view text) {
  std::string out;
  bool code = false, bold = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (ch == '\\' && i + 1 < text.size() && text[i + 1] == '|') continue;  // Markdown's escaped |
    if (ch == '`') {
      out += code ? "</code>" : "<code>";
      code = !code;
    } else if (!code && ch == '*' && i + 1 < text.size() && text[i + 1] == '*') {
      out += bold ? "</b>" : "<b>";
      bold = !bold;
      ++i;
    } else {
      out += ch == '&' ? "&amp;" : ch == '<' ? "&lt;" : ch == '>' ? "&gt;" : std::string(1, ch);
    }
  }
  return out;
}

// A Markdown table row's cells: split on | that are not escaped.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  for (size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '|' && line[i - 1] != '\\') {
      const size_t a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
      out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  return out;
}

void table_html(const std::vector<std::string>& rows, std::ostream& os) {
  os << "<table>\n";
  for (size_t r = 0; r < rows.size(); ++r) {
    if (r == 1) continue;  // the |---| line
    const char* tag = r == 0 ? "th" : "td";
    os << "<tr>";
    for (const std::string& c : cells(rows[r]))
      os << '<' << tag << (c == "**no**" ? " class=\"no\"" : "") << '>' << inline_html(c) << "</" << tag << '>';
    os << "</tr>\n";
  }
  os << "</table>\n";
}

void figures_html(const std::vector<Figure>& figures, std::ostream& os) {
  if (!figures.empty()) os << "<h2>Figures</h2>\n";
  for (size_t i = 0; i < figures.size(); ++i) {
    const Figure& f = figures[i];
    const std::string stem = f.image.substr(0, f.image.rfind('.'));
    os << "<figure><img src=\"" << f.image << "\" alt=\"" << inline_html(f.caption) << "\"><figcaption>Figure "
       << i + 1 << ". " << inline_html(f.caption) << " (<a href=\"" << stem << ".svg\">SVG</a>, <a href=\"" << stem
       << ".dat\">data</a>, <a href=\"" << stem << ".gp\">gnuplot script</a>)</figcaption></figure>\n";
  }
  os << "<h2>Data</h2>\n<ul>\n"
        "<li><a href=\"choices.csv\">choices.csv</a>: one row per analysed choice (columns: docs/data.md)</li>\n"
        "<li><a href=\"summary.json\">summary.json</a>: every number of this page</li>\n"
        "<li><a href=\"report.md\">report.md</a>: this page's tables as Markdown</li>\n"
        "<li><a href=\"scenario.resolved.yaml\">scenario.resolved.yaml</a>: the scenario as run (with the fitted "
        "robot); <code>dyadsim reproduce --scenario</code> it to run this again</li>\n</ul>\n";
}

}  // namespace

void write_report_html(const RunSummary& s, const std::vector<FindingCheck>& findings,
                       const std::vector<Figure>& figures, std::ostream& os, const RunLines& run) {
  std::ostringstream md;
  write_report_md(s, findings, md, run);
  os << "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>dyadsim reproduce</title>\n"
        "<style>body{font-family:sans-serif;max-width:64em;margin:2em auto}table{border-collapse:collapse}"
        "td,th{border:1px solid #999;padding:.2em .6em}.no{color:#b00}img{max-width:100%}"
        "figure{margin:1.5em 0}figcaption{font-size:90%}</style></head><body>\n";
  std::istringstream in(md.str());
  std::vector<std::string> table;
  std::string paragraph;
  bool figures_done = false;
  const auto flush = [&] {
    if (!table.empty()) table_html(table, os);
    if (!paragraph.empty()) os << "<p>" << inline_html(paragraph) << "</p>\n";
    table.clear();
    paragraph.clear();
  };
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with("|")) {
      if (!paragraph.empty()) flush();
      table.push_back(line);
      continue;
    }
    if (!table.empty()) flush();
    if (line.starts_with("## Run")) {  // the figures and data before the run's table
      flush();
      figures_html(figures, os);
      figures_done = true;
    }
    if (line.starts_with("# ") || line.starts_with("## ")) {
      flush();
      const bool top = line[1] == ' ';
      os << (top ? "<h1>" : "<h2>") << inline_html(line.substr(top ? 2 : 3)) << (top ? "</h1>\n" : "</h2>\n");
    } else if (line.empty()) {
      flush();
    } else {
      paragraph.append(paragraph.empty() ? "" : " ").append(line);
    }
  }
  flush();
  if (!figures_done) figures_html(figures, os);
  os << "</body></html>\n";
}

}  // namespace dyadsim::analysis
