// Writers for a trial's log: events.csv, samples.csv and trial.json. Numbers use the
// shortest form that round-trips, so identical runs give byte-identical files.
#pragma once

#include <iosfwd>

#include "scenarios/trial.h"

namespace dyadsim::scenarios {

void write_events_csv(const TrialLog& log, std::ostream& os);   // time,kind,choice,handle,detail
void write_samples_csv(const TrialLog& log, std::ostream& os);  // one row per tick
void write_trial_json(const TrialLog& log, const Scenario& sc, std::ostream& os);

}  // namespace dyadsim::scenarios
