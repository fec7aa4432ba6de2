// dyadsim sweep: a batch per cell of a grid over any scenario keys, with the statistical
// power of each of the paper's comparisons at the protocol's sample size (the fraction of
// replications in which it is reproduced). A grid over robot.* keys only runs the human
// trials (HFOP, ALONE) once per replication and reuses them in every cell.
#include <atomic>
#include <charconv>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <tuple>

#include "analysis/batch.h"
#include "analysis/experiment.h"
#include "analysis/paper.h"
#include "analysis/plots.h"
#include "analysis/stats.h"
#include "apps/atomic_file.h"
#include "apps/commands.h"
#include "apps/diverged.h"
#include "apps/output_set.h"
#include "apps/scenario_options.h"
#include "sim/parallel.h"

namespace dyadsim::apps {

namespace {

struct Axis {
  std::string key;
  std::vector<std::string> values;
};

Axis parse_axis(const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
    throw std::invalid_argument("--grid " + spec + ": expected key=v1,v2,...");
  Axis a{spec.substr(0, eq), {}};
  for (size_t from = eq + 1; from <= spec.size();) {
    const size_t comma = std::min(spec.find(',', from), spec.size());
    if (comma == from) throw std::invalid_argument("--grid " + spec + ": empty value");
    a.values.push_back(spec.substr(from, comma - from));
    from = comma + 1;
  }
  return a;
}

using Figure = double (*)(const analysis::RunSummary&);

// A figure's mean over a cell's replications, undefined ones skipped (aggregate.json's mean).
double mean_of(const std::vector<analysis::ReplicationResult>& reps, Figure figure) {
  std::vector<double> v;
  for (const analysis::ReplicationResult& r : reps) v.push_back(figure(r.summary));
  return analysis::summarize(v).mean;
}

double hrp(const analysis::RunSummary& s, scenarios::DecisionType t) {
  return s.performance_of(controllers::Condition::kHrp).of(t).mean;
}

std::string num(double v) {
  if (std::isnan(v)) return "NA";
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

std::string cell_name(size_t c) {
  char name[32];
  std::snprintf(name, sizeof name, "cell_%03zu", c);
  return name;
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
    std::vector<Axis> axes;
    for (const std::string& g : o->grid) axes.push_back(parse_axis(g));
    // Every cell fits the robot from its humans: a fitted key would be overwritten.
    for (const Axis& a : axes)
      for (std::string_view fitted : analysis::kRobotFittedKeys)
        if (a.key == fitted)
          throw std::invalid_argument("--grid " + a.key + ": this key is fitted from the simulated HFOP leaders in every "
                                      "cell (docs/robot.md), so a grid over it would not change the robot");
    // The cells: the cartesian product, the last axis fastest.
    std::vector<std::vector<std::string>> cells{{}};
    for (const Axis& a : axes) {
      std::vector<std::vector<std::string>> next;
      for (const auto& c : cells)
        for (const std::string& v : a.values) {
          next.push_back(c);
          next.back().push_back(a.key + "=" + v);
        }
      cells = std::move(next);
    }
    std::vector<scenarios::Scenario> scenarios;
    for (const auto& c : cells) {
      scenarios::Scenario s = base;
      for (const std::string& set : c) scenarios::apply_override(s, set);
      s.validate();  // a bad cell fails before anything runs
      scenarios.push_back(s);
    }
    bool robot_only = true;
    for (const Axis& a : axes) robot_only = robot_only && a.key.rfind("robot.", 0) == 0;

    // Replications are the unit of parallel work (as in dyadsim batch); each fills its
    // own slot in every cell, so the result is the same for any --jobs.
    std::vector<std::vector<analysis::ReplicationResult>> results(cells.size(),
                                                                  std::vector<analysis::ReplicationResult>(o->replications));
    const int at_once = std::min(o->jobs, o->replications), trial_jobs = std::max(1, o->jobs / at_once);
    std::atomic<int> finished{0};
    auto describe = [&](size_t c) {
      std::string s;
      for (const std::string& set : cells[c]) s += (s.empty() ? "" : ", ") + set;
      return s;
    };
    exit_3_on_divergence("sweep", [&] { sim::parallel_for(o->replications, at_once, [&](size_t r) {
      const int rep = static_cast<int>(r);
      std::optional<analysis::HumanPhase> shared;
      if (robot_only) shared = analysis::human_phase(base, false, trial_jobs, true, rep);
      for (size_t c = 0; c < cells.size(); ++c) {
        const std::string where = cell_name(c) + " (" + describe(c) + "), replication " + std::to_string(r);
        try {
          const analysis::Reproduction run = shared ? analysis::complete(*shared, scenarios[c], trial_jobs)
                                                    : analysis::reproduce(scenarios[c], false, trial_jobs, true, rep);
          if (!run.experiment.diverged.empty())
            std::cerr << "dyadsim sweep: " + where + ": " + analysis::describe_diverged(run.experiment.diverged) + "\n";
          results[c][r] = {run.analysis.summary, run.findings};
        } catch (const analysis::DivergedError& e) {
          throw analysis::DivergedError(where + ": " + e.what(), e.trials);
        }
      }
      std::cerr << "dyadsim sweep: replication " + std::to_string(r) + " of all " + std::to_string(cells.size()) +
                       " cells done (" + std::to_string(++finished) + "/" + std::to_string(o->replications) + ")" +
                       (robot_only ? ", human trials shared across cells\n" : "\n");
    }); });

    write_resolved_scenario(base, out.dir());
    std::string csv;
    for (const Axis& a : axes) csv += a.key + ",";
    csv += "hrp_same,hrp_one,hrp_oppo,human_lead_fraction,conflicts_won_by_robot_fraction";
    const auto first = analysis::aggregate(results[0]);
    for (const auto& f : first["findings"]) csv += ",power:" + f["id"].get<std::string>();
    csv += '\n';
    size_t best_lead = 0, best_perf = 0;
    double best_lead_err = INFINITY, best_perf_v = -INFINITY;
    for (size_t c = 0; c < cells.size(); ++c) {
      const auto agg = analysis::aggregate(results[c]);
      const std::string name = cell_name(c);
      std::filesystem::create_directories(out / name);
      nlohmann::ordered_json with_cell = agg;
      with_cell["cell"] = cells[c];
      write_file_atomic(out / name / "aggregate.json", [&](std::ostream& os) { os << with_cell.dump(2) << '\n'; });
      for (const std::string& set : cells[c]) csv += set.substr(set.find('=') + 1) + ",";
      using scenarios::DecisionType;
      const auto& reps = results[c];
      const double same = mean_of(reps, [](const analysis::RunSummary& s) { return hrp(s, DecisionType::kSame); }),
                   one = mean_of(reps, [](const analysis::RunSummary& s) { return hrp(s, DecisionType::kOne); }),
                   oppo = mean_of(reps, [](const analysis::RunSummary& s) { return hrp(s, DecisionType::kOppo); }),
                   lead = mean_of(reps, [](const analysis::RunSummary& s) { return s.dominance.human_lead_fraction; }),
                   won = mean_of(reps, [](const analysis::RunSummary& s) { return s.dominance.conflicts_won_by_robot_fraction; });
      csv += num(same) + "," + num(one) + "," + num(oppo) + "," + num(lead) + "," + num(won);
      for (const auto& f : agg["findings"]) csv += "," + num(f["fraction_reproduced"].get<double>());
      csv += '\n';
      const double err = std::abs(lead - analysis::paper::kHumanLeadFraction);
      if (err < best_lead_err) best_lead_err = err, best_lead = c;
      const double perf = (same + one + oppo) / 3.0;
      if (perf > best_perf_v) best_perf_v = perf, best_perf = c;
    }
    write_file_atomic(out / "sweep.csv", [&](std::ostream& os) { os << csv; });

    // Heatmaps of the main figures over a two-key grid (rows: first key, columns: second).
    if (axes.size() == 2) {
      const auto plots = out / "plots";
      std::filesystem::create_directories(plots);
      // Name, the summary.json figure (for the data file's header), and the figure.
      const std::vector<std::tuple<std::string, std::string, Figure>> figures = {
          {"hrp_performance", "/performance/HRP/ALL/mean",
           [](const analysis::RunSummary& s) { return s.performance_of(controllers::Condition::kHrp).all.mean; }},
          {"human_lead_fraction", "/dominance/human_lead_fraction",
           [](const analysis::RunSummary& s) { return s.dominance.human_lead_fraction; }},
          {"conflicts_won_by_robot", "/dominance/conflicts_won_by_robot_fraction",
           [](const analysis::RunSummary& s) { return s.dominance.conflicts_won_by_robot_fraction; }}};
      std::vector<std::pair<std::string, std::string>> scripts;
      for (const auto& [name, pointer, figure] : figures) {
        std::ostringstream d;
        d << "# " << axes[0].key << " index, " << axes[1].key << " index, " << pointer << "\n";
        for (size_t i = 0; i < axes[0].values.size(); ++i) {
          for (size_t k = 0; k < axes[1].values.size(); ++k)
            d << i << ' ' << k << ' ' << num(mean_of(results[i * axes[1].values.size() + k], figure)) << '\n';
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
    std::string md = "# dyadsim sweep: " + std::to_string(cells.size()) + " cells × " +
                     std::to_string(o->replications) + " replications\n\n" +
                     "- Human-lead fraction closest to the paper's " + num(100 * analysis::paper::kHumanLeadFraction) + " %: **" + describe(best_lead) + "**\n" +
                     "- Highest mean HRP performance: **" + describe(best_perf) + "**\n\n" +
                     "Per cell figures and the power of each comparison (fraction of replications in which it\n"
                     "is reproduced at the protocol's sample size) are in sweep.csv.\n";
    write_file_atomic(out / "sweep.md", [&](std::ostream& os) { os << md; });
    out.commit();
    std::cout << md;
  });
}

}  // namespace dyadsim::apps
