// A command's output folder, written as one set: every file goes into a staging folder
// beside it (DIR.partial-<pid>), a manifest (DIR/manifest.json: the command, its
// scenario, and every file's size and CRC-32) is written last, and the staged folder then
// replaces DIR whole in one rename. Whatever stops a run (kill -9, a full disk, an error,
// Ctrl-C), DIR holds either the previous complete set or the new one, never a mix; what a
// killed run left (DIR.partial-<pid> of a process that is gone) is removed by the next run.
//
// A DIR that holds another command's run, a run of another scenario, a batch, or files
// that dyadsim did not write is refused with the reason (std::invalid_argument). A rerun
// of the same command and scenario replaces the folder whole.
//
// The same mechanism records each replication of a batch (rep_NNNN/), whose manifest
// resume and merge verify (verify_output_set).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "scenarios/scenario.h"
#include "scenarios/trial.h"

namespace dyadsim::apps {

inline constexpr const char* kManifest = "manifest.json";

enum class SetKind {
  kCommand,      // a command's folder: an existing DIR is checked (above) and replaced whole
  kReplication,  // a batch's rep_NNNN/: the batch removed any unfinished one and cleans stale staging
  kBatchFolder,  // a whole batch folder (merge): the caller checked DIR; no top-level manifest
};

class OutputSet {
 public:
  // `identity`: what makes two runs the same run (e.g. the resolved scenario's YAML); a
  // DIR holding a run of the same command with another identity is refused.
  OutputSet(std::filesystem::path dir, std::string command, std::string_view identity,
            SetKind kind = SetKind::kCommand);
  ~OutputSet();  // not committed: the staging folder is removed
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // The staging folder: where every file of the set is written.
  const std::filesystem::path& dir() const { return staging_; }
  std::filesystem::path operator/(const std::string& name) const { return staging_ / name; }
  // The folder the set is renamed to.
  const std::filesystem::path& final_dir() const { return final_; }

  // Writes the manifest over every file in the staging folder, then puts the set in place
  // of DIR (an atomic exchange where the file system has one).
  void commit();

 private:
  void write_manifest() const;
  void swap_into_place();
  std::filesystem::path final_, staging_;
  std::string command_, identity_hash_;
  SetKind kind_;
  bool committed_ = false;
};

// write_trial_head (scenario_options.h) into the set: a diverged run's set, its scenario
// and trial.json, is committed before the exit code 3.
void write_trial_head_set(const scenarios::TrialLog& log, const scenarios::Scenario& s, OutputSet& set,
                          std::string_view command);

// Checks DIR's manifest against its files. nullopt: complete; otherwise what is wrong,
// naming the file relative to DIR's parent ("rep_0001/summary.json: truncated (12 of 3456
// bytes)", "... checksum mismatch", "... missing", "rep_0001: no manifest.json").
std::optional<std::string> verify_output_set(const std::filesystem::path& dir);

// Removes what killed runs left beside `dir`: DIR.partial-<pid> and DIR.old-<pid> folders
// of processes that no longer exist.
void remove_stale_staging(const std::filesystem::path& dir);

// CRC-32 (zlib) of a file's content, and its size; nullopt if it cannot be read.
struct FileSum {
  std::uintmax_t bytes = 0;
  std::uint32_t crc32 = 0;
};
std::optional<FileSum> file_sum(const std::filesystem::path& p);

// A test hook that costs one comparison: when the environment variable DYADSIM_FAULT_AT
// equals "<command>.<phase>", the process kills itself with SIGKILL there, as a power cut
// or `kill -9` would (tests/cli/faults.sh); "<command>.<phase>:stop" stops it with SIGSTOP
// instead (until SIGCONT), to hold it at that phase. The phases are listed in the README.
void fault_point(std::string_view command, std::string_view phase);

}  // namespace dyadsim::apps
