#include "analysis/experiment.h"

#include "analysis/extract.h"
#include "scenarios/experiment.h"
#include "scenarios/protocol.h"

namespace dyadsim::analysis {

Experiment run_experiment(const scenarios::Scenario& sc, const scenarios::AgentFactory& agents, int jobs,
                          int replication) {
  struct Scored {
    std::vector<ChoiceRecord> records;
    std::optional<DivergedTrial> diverged;
  };
  const auto trials = scenarios::expand_protocol(sc.protocol, sc.seed, replication);
  const auto scored = scenarios::run_trials<Scored>(
      sc, trials, agents, {.keep_samples = true}, jobs, [&sc](const scenarios::TrialLog& log) {
        Scored s;
        if (log.ok()) s.records = extract_choices(log, sc);
        else s.diverged = DivergedTrial{log.spec.name(), log.diagnostics.time, log.diagnostics.what};
        return s;
      });
  Experiment e;
  e.trials = static_cast<int>(trials.size());
  for (const Scored& s : scored) {
    e.records.insert(e.records.end(), s.records.begin(), s.records.end());
    if (s.diverged) e.diverged.push_back(*s.diverged);
  }
  return e;
}

}  // namespace dyadsim::analysis
