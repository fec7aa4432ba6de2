#include "apps/batch_dir.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "analysis/experiment.h"
#include "apps/atomic_file.h"
#include "apps/json_file.h"
#include "apps/scenario_options.h"
#include "sim/parallel.h"

namespace dyadsim::apps {

namespace {

using nlohmann::ordered_json;

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// An error names its replication: the others are recorded, and a rerun retries this one.
analysis::Reproduction reproduce_replication(const scenarios::Scenario& sc, const BatchSpec& spec, int r, int jobs) {
  try {
    return analysis::reproduce(sc, spec.scripted, jobs, spec.robot_fit, r);
  } catch (const std::exception& e) {
    throw std::runtime_error("replication " + std::to_string(r) + ": " + e.what());
  }
}

}  // namespace

std::optional<std::string> read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

ordered_json batch_manifest(const BatchSpec& spec) {
  return {{"replications", spec.replications}, {"agents", spec.scripted ? "scripted" : "model"},
          {"robot_fit", spec.robot_fit}};
}

Shard parse_shard(const std::string& text) {
  Shard s;
  char slash = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d %c %d %c", &s.index, &slash, &s.of, &extra) != 3 || slash != '/' || s.of < 1 ||
      s.index < 0 || s.index >= s.of)
    throw std::invalid_argument("--shard " + text + ": expected i/N with 0 <= i < N (e.g. 0/3, 1/3, 2/3)");
  return s;
}

std::filesystem::path replication_dir(const std::filesystem::path& dir, int r) {
  char name[32];
  std::snprintf(name, sizeof name, "rep_%04d", r);
  return dir / name;
}

void prepare_batch_dir(const std::filesystem::path& dir, const scenarios::Scenario& sc, const BatchSpec& spec,
                       const Shard& shard) {
  std::filesystem::create_directories(dir);
  const std::string yaml = scenarios::to_yaml(sc);
  // A resumed run must be the same batch: mixing two scenarios' replications in one
  // aggregate would be silently wrong. A larger --replications extends the batch.
  if (const auto old = read_text(dir / "scenario.resolved.yaml"); old && *old != yaml)
    throw std::invalid_argument(dir.string() + " holds a batch of another scenario (its scenario.resolved.yaml "
                                "differs): use another --out, or the scenario it was run with");
  if (const auto old = read_text(dir / "batch.json")) {
    ordered_json was = parse_json(*old, dir / "batch.json"), now = batch_manifest(spec);
    was.erase("replications"), now.erase("replications");
    if (was != now)
      throw std::invalid_argument(dir.string() + " holds a batch run with " + was.dump() + ", not " + now.dump());
  }
  const ordered_json shard_json = {{"index", shard.index}, {"of", shard.of}};
  const auto old_shard = read_text(dir / "shard.json");
  const bool started = std::filesystem::exists(dir / "batch.json");
  const std::string was = old_shard ? "shard " + parse_json(*old_shard, dir / "shard.json").dump() : "an unsharded batch";
  const std::string is = shard.of > 1 ? "shard " + shard_json.dump() : "an unsharded batch";
  if (started && was != is) throw std::invalid_argument(dir.string() + " holds " + was + ", not " + is);
  write_resolved_scenario(sc, dir);
  write_file_atomic(dir / "batch.json", [&](std::ostream& os) { os << batch_manifest(spec).dump(2) << '\n'; });
  if (shard.of > 1)
    write_file_atomic(dir / "shard.json", [&](std::ostream& os) { os << shard_json.dump(2) << '\n'; });
}

std::optional<std::string> finished_replication(const std::filesystem::path& dir, int r) {
  return read_text(replication_dir(dir, r) / "summary.json");
}

std::string replication_summary(const scenarios::Scenario& sc, const BatchSpec& spec, int r, int jobs) {
  return reproduce_replication(sc, spec, r, jobs).analysis.summary.dump(2) + '\n';
}

std::string run_replication(const std::filesystem::path& dir, const scenarios::Scenario& sc, const BatchSpec& spec,
                            int r, int jobs) {
  const auto final_dir = replication_dir(dir, r);
  const auto partial = std::filesystem::path(final_dir.string() + ".partial");
  std::filesystem::remove_all(partial);  // what an interrupted run left: redone
  std::filesystem::create_directories(partial);
  const analysis::Reproduction run = reproduce_replication(sc, spec, r, jobs);
  if (!run.experiment.diverged.empty())
    std::cerr << "dyadsim batch: replication " << r << ": " << run.experiment.diverged.size()
              << " trial(s) diverged and were not scored (listed in its summary.json)\n";
  const std::string summary = run.analysis.summary.dump(2) + '\n';
  write_file_atomic(partial / "choices.csv",
                    [&](std::ostream& os) { analysis::write_choices_csv(run.experiment.records, run.analysis, os); });
  write_file_atomic(partial / "summary.json", [&](std::ostream& os) { os << summary; });
  std::filesystem::rename(partial, final_dir);
  return summary;
}

analysis::ReplicationResult parse_replication(const std::string& summary_text) {
  analysis::ReplicationResult rep;
  rep.summary = parse_json(summary_text, "a replication's summary.json");
  rep.findings = analysis::check_findings(rep.summary);
  return rep;
}

void write_batch_aggregate(const std::filesystem::path& dir, const std::vector<analysis::ReplicationResult>& reps) {
  const ordered_json agg = analysis::aggregate(reps);
  write_file_atomic(dir / "aggregate.json", [&](std::ostream& os) { os << agg.dump(2) << '\n'; });
  write_file_atomic(dir / "aggregate.md", [&](std::ostream& os) { analysis::write_aggregate_md(agg, os); });
  analysis::write_aggregate_md(agg, std::cout);
}

Progress::Progress(std::string what, int total)
    : what_(std::move(what)), total_(total), tty_(isatty(STDERR_FILENO) != 0), t0_(now_s()) {}

void Progress::done(int r, bool ran) {
  const std::lock_guard lock(mutex_);
  ++finished_;
  ran_ += ran;
  const double elapsed = now_s() - t0_;
  char line[160];
  int n = std::snprintf(line, sizeof line, "%s: %d/%d done", what_.c_str(), finished_, total_);
  if (ran_ > 0)
    n += std::snprintf(line + n, sizeof line - n, ", %.2f replications/min, ETA %.0f s", 60.0 * ran_ / elapsed,
                       elapsed / ran_ * (total_ - finished_));
  if (tty_) std::cerr << '\r' << line << "\033[K" << std::flush;
  else std::cerr << line << " (replication " << r << (ran ? "" : ", found finished") << ")\n";
}

std::vector<std::string> run_replications(const std::vector<int>& rs, int jobs, Progress& progress,
                                          const std::function<std::string(int r, int trial_jobs)>& run) {
  std::vector<std::string> out(rs.size());
  const int at_once = std::max(1, std::min(jobs, static_cast<int>(rs.size())));
  sim::parallel_for(rs.size(), at_once, [&](size_t i) {
    out[i] = run(rs[i], std::max(1, jobs / at_once));
    progress.done(rs[i], true);
  });
  return out;
}

Progress::~Progress() {
  if (tty_ && finished_ > 0) std::cerr << '\n';
}

}  // namespace dyadsim::apps
