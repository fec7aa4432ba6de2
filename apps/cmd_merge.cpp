// dyadsim merge: the shards of a batch (dyadsim batch --shard i/N, e.g. a Slurm job array)
// gathered into one batch folder, identical to what a single process writes.
#include <iostream>
#include <map>

#include "apps/batch_dir.h"
#include "apps/commands.h"
#include "apps/json_file.h"
#include "apps/output_set.h"
#include "apps/provenance.h"

namespace dyadsim::apps {

namespace {

std::string read_or_throw(const std::filesystem::path& p, const std::string& what) {
  if (std::optional<std::string> text = read_text(p)) return *text;
  throw std::invalid_argument(p.parent_path().string() + " is not " + what + " (no " + p.filename().string() + ")");
}

struct ShardDir {
  std::filesystem::path dir;
  Shard shard;
};

}  // namespace

void add_merge_command(CLI::App& app) {
  struct Options {
    std::vector<std::filesystem::path> shards;
    std::filesystem::path out;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "merge",
      "Merge the folders of every shard of a batch (dyadsim batch --shard i/N) into one batch\n"
      "folder: its replications and aggregate, byte-identical to a single-process batch.");
  cmd->footer("Example: dyadsim batch -n 20 --shard 0/2 --out out/s0; dyadsim batch -n 20 --shard 1/2 --out out/s1;\n         dyadsim merge --out out/batch out/s0 out/s1");
  cmd->add_option("shards", o->shards, "The shards' folders")->required();
  cmd->add_option("--out", o->out, "The merged batch folder")->required();
  cmd->callback([o] {
    const std::string yaml = read_or_throw(o->shards.front() / "scenario.resolved.yaml", "a batch folder");
    // The shards' batch.json agree but for their own provenance (command lines differ).
    const auto batch_of = [](const std::filesystem::path& d) {
      return without_provenance(parse_json(read_or_throw(d / "batch.json", "a batch folder"), d / "batch.json"));
    };
    const nlohmann::ordered_json b = batch_of(o->shards.front());
    std::map<int, ShardDir> by_index;
    int of = 0;
    for (const auto& d : o->shards) {
      if (read_or_throw(d / "scenario.resolved.yaml", "a batch folder") != yaml)
        throw std::invalid_argument(d.string() + ": another scenario than " + o->shards.front().string() + "'s");
      if (batch_of(d) != b)
        throw std::invalid_argument(d.string() + ": batch.json differs from " + o->shards.front().string() + "'s");
      const auto s = parse_json(read_or_throw(d / "shard.json", "a shard's folder"), d / "shard.json");
      const ShardDir sd{d, {s["index"].get<int>(), s["of"].get<int>()}};
      if (of && sd.shard.of != of)
        throw std::invalid_argument(d.string() + ": shard of " + std::to_string(sd.shard.of) + ", others of " + std::to_string(of));
      of = sd.shard.of;
      if (!by_index.emplace(sd.shard.index, sd).second)
        throw std::invalid_argument(d.string() + ": shard " + std::to_string(sd.shard.index) + " given twice");
    }
    for (int i = 0; i < of; ++i)
      if (!by_index.count(i))
        throw std::invalid_argument("shard " + std::to_string(i) + "/" + std::to_string(of) + " is missing");

    const scenarios::Scenario sc = scenarios::load_scenario_string(yaml, (o->shards.front() / "scenario.resolved.yaml").string());
    const BatchSpec spec{b["replications"].get<int>(), b["agents"] == "scripted", b["robot_fit"].get<bool>()};
    // The merged folder is built aside and replaces --out whole: a failed or killed merge
    // leaves --out as it was, and a later merge keeps nothing of an earlier one.
    check_batch_folder(o->out);
    if (const auto old = read_text(o->out / "scenario.resolved.yaml"); old && *old != yaml)
      throw std::invalid_argument(o->out.string() + " holds a batch of another scenario (its scenario.resolved.yaml "
                                  "differs): use another --out");
    std::optional<BatchLock> out_lock;
    if (std::filesystem::exists(o->out)) out_lock.emplace(o->out, "merge");
    OutputSet merged(o->out, "merge", "", SetKind::kBatchFolder);
    const BatchLock lock(merged.dir(), "merge");  // its batch.lock, as a batch folder has
    prepare_batch_dir(merged.dir(), sc, spec, Shard{});
    std::vector<experiment::ReplicationResult> reps;
    for (int r = 0; r < spec.replications; ++r) {
      const ShardDir& sd = by_index.at(r % of);
      const std::string rerun = ": rerun its dyadsim batch --shard " + std::to_string(sd.shard.index) + "/" +
                                std::to_string(of) + " (it redoes what is not finished)";
      std::string problem;
      const std::optional<std::string> text = finished_replication(sd.dir, r, &problem);
      if (!problem.empty()) throw std::invalid_argument((sd.dir / problem).string() + rerun);
      if (!text)
        throw std::invalid_argument("replication " + std::to_string(r) + " is not finished in " + sd.dir.string() + rerun);
      std::filesystem::copy(replication_dir(sd.dir, r), replication_dir(merged.dir(), r),
                            std::filesystem::copy_options::recursive);
      reps.push_back(parse_replication(*text));
    }
    write_batch_aggregate(merged.dir(), sc, reps);
    merged.commit();
  });
}

}  // namespace dyadsim::apps
