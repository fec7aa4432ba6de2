// dyadsim sweep: a batch per cell of a grid over any scenario keys, with the statistical
// power of each of the paper's comparisons at the protocol's sample size (the fraction of
// replications in which it is reproduced). The grid, the shared human trials and the best
// cells are experiment/sweep.h's; this file parses the options and writes the files.
#include <charconv>
#include <cmath>
#include <iostream>
#include <sstream>
#include <tuple>

#include "analysis/paper.h"
#include "analysis/plots.h"
#include "apps/atomic_file.h"
#include "apps/commands.h"
#include "apps/diverged.h"
#include "apps/output_set.h"
#include "apps/provenance.h"
#include "apps/scenario_options.h"
#include "experiment/sweep.h"

namespace dyadsim::apps {

namespace {

std::string num(double v) {
  if (std::isnan(v)) return "NA";
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

// Heatmaps of the main figures over a two-key grid (rows: first key, columns: second).
void write_heatmaps(const experiment::SweepPlan& plan,
                    const std::vector<std::vector<experiment::ReplicationResult>>& results,
                    const std::filesystem::path& plots) {
  using analysis::RunSummary;
  const std::vector<experiment::SweepAxis>& axes = plan.axes;
  std::filesystem::create_directories(plots);
  // Name, the summary.json figure (for the data file's header), and the figure.
  const std::vector<std::tuple<std::string, std::string, experiment::Figure>> figures = {
      {"hrp_performance", "/performance/HRP/ALL/mean",
       [](const RunSummary& s) { return s.performance_of(controllers::Condition::kHrp).all.mean; }},
      {"human_lead_fraction", "/dominance/human_lead_fraction",
       [](const RunSummary& s) { return s.dominance.human_lead_fraction; }},
      {"conflicts_won_by_robot", "/dominance/conflicts_won_by_robot_fraction",
       [](const RunSummary& s) { return s.dominance.conflicts_won_by_robot_fraction; }}};
  std::vector<std::pair<std::string, std::string>> scripts;
  for (const auto& [name, pointer, figure] : figures) {
    std::ostringstream d;
    d << "# " << axes[0].key << " index, " << axes[1].key << " index, " << pointer << "\n";
    for (size_t i = 0; i < axes[0].values.size(); ++i) {
      for (size_t k = 0; k < axes[1].values.size(); ++k)
        d << i << ' ' << k << ' ' << num(experiment::mean_of(results[i * axes[1].values.size() + k], figure)) << '\n';
      d << '\n';
    }
    analysis::save(plots / (name + ".dat"), d.str());
    std::string xt, yt;
    for (size_t i = 0; i < axes[0].values.size(); ++i) xt += (i ? ", " : "") + ("'" + axes[0].values[i] + "' ") + std::to_string(i);
    for (size_t k = 0; k < axes[1].values.size(); ++k) yt += (k ? ", " : "") + ("'" + axes[1].values[k] + "' ") + std::to_string(k);
    scripts.push_back({name, "set title '" + name + " (mean over replications)'\nset xlabel '" + axes[0].key +
                                 "'\nset ylabel '" + axes[1].key + "'\nset xtics (" + xt + ")\nset ytics (" + yt +
                                 ")\nset datafile missing 'NA'\nplot '" + name + ".dat' using 1:2:3 with image notitle\n"});
  }
  const analysis::PlotResult drawn = analysis::draw_with_gnuplot(plots, scripts);
  if (!drawn.warning.empty()) std::cerr << "dyadsim sweep: " << drawn.warning << '\n';
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  struct Options {
    ScenarioOptions scenario;
    std::vector<std::string> grid;
    int replications = 20;
    int jobs = default_jobs();
    std::filesystem::path out = "out/sweep";
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Run a batch of replications per cell of a grid (--grid key=v1,v2,... repeatable; any scenario\n"
      "key) and write DIR/sweep.csv (one row per cell: HRP performance per decision type, human-lead\n"
      "fraction, conflicts won by the robot, and the power of each of the paper's comparisons),\n"
      "DIR/sweep.md (the best cells) and DIR/cell_NNN/aggregate.json.");
  o->scenario.add_to(*cmd);
  cmd->add_option("--grid", o->grid, "key=v1,v2,... (repeatable)")->required();
  cmd->add_option("--replications,-n", o->replications, "Replications per cell")->check(CLI::Range(1, 100000))->capture_default_str();
  add_jobs_option(*cmd, o->jobs);
  cmd->add_option("--out", o->out, "Output folder")->capture_default_str();
  cmd->callback([o] {
    const scenarios::Scenario base = o->scenario.resolve();
    std::string identity = scenarios::to_yaml(base);
    for (const std::string& g : o->grid) identity += "\n--grid " + g;
    OutputSet out(o->out, "sweep", identity);
    std::vector<experiment::SweepAxis> axes;
    for (const std::string& g : o->grid) axes.push_back(experiment::parse_axis(g));
    const experiment::SweepPlan plan = experiment::plan_sweep(base, axes);

    const experiment::SweepOptions options{o->replications, o->jobs,
                                           [](const std::string& line) { std::cerr << "dyadsim sweep: " + line + "\n"; }};
    const auto results = exit_3_on_divergence("sweep", [&] { return experiment::run_sweep(base, plan, options); });

    write_resolved_scenario(base, out.dir());
    for (size_t c = 0; c < plan.cells.size(); ++c) {
      const std::string name = experiment::cell_name(c);
      std::filesystem::create_directories(out / name);
      nlohmann::ordered_json with_cell = experiment::aggregate(results[c]);
      with_cell["cell"] = plan.cells[c].sets;
      with_cell.update(provenance(plan.cells[c].scenario));  // the cell's scenario: the base with its sets
      write_file_atomic(out / name / "aggregate.json", [&](std::ostream& os) { os << with_cell.dump(2) << '\n'; });
    }
    write_file_atomic(out / "sweep.csv", [&](std::ostream& os) { os << experiment::sweep_csv(plan, results); });
    if (axes.size() == 2) write_heatmaps(plan, results, out / "plots");

    const experiment::BestCells best = experiment::best_cells(results);
    std::string md = "# dyadsim sweep: " + std::to_string(plan.cells.size()) + " cells × " +
                     std::to_string(o->replications) + " replications\n\n" +
                     "- Human-lead fraction closest to the paper's " + num(100 * analysis::paper::kHumanLeadFraction) +
                     " %: **" + experiment::describe(plan.cells[best.closest_lead]) + "**\n" +
                     "- Highest mean HRP performance: **" + experiment::describe(plan.cells[best.best_performance]) +
                     "**\n\n" +
                     "Per cell figures and the power of each comparison (fraction of replications in which it\n"
                     "is reproduced at the protocol's sample size) are in sweep.csv.\n";
    const nlohmann::ordered_json run = provenance(base);
    md += "\nRun: `" + run["command_line"].get<std::string>() + "`, " + version_line() +
          ", scenario.resolved.yaml CRC-32 " + run["scenario_crc32"].get<std::string>() + ", seed " +
          std::to_string(base.seed) + ".\n";
    write_file_atomic(out / "sweep.md", [&](std::ostream& os) { os << md; });
    out.commit();
    std::cout << md;
  });
}

}  // namespace dyadsim::apps
